// The include check itself (LayerCheck.h), on small trees made here: every spelling of a
// wrong-way include is found, a right-way one passes through any number of links, and a
// folder that no library owns is an error.
#include <gtest/gtest.h>

#include <fstream>

#include "LayerCheck.h"
#include "TestData.h"

namespace rtgi::test {
namespace {
namespace fs = std::filesystem;

// engine/low, engine/mid (links low), engine/top (links mid): top may include low.
class LayerTree : public ::testing::Test {
protected:
    void SetUp() override {
        root_ = outputDir("layers");
        fs::remove_all(root_ / "engine");
        fs::remove_all(root_ / "backends");
        for (const char* f : {"engine/low/Low.h", "engine/mid/Mid.h", "engine/top/Top.h", "backends/Backend.h"}) write(f, "");
        map_.add("rtgi_low", root_ / "engine/low", {"glm::glm"}, {root_ / "engine", "/usr/include"});
        map_.add("rtgi_mid", root_ / "engine/mid", {"rtgi_low"}, {root_ / "engine"});
        map_.add("rtgi_top", root_ / "engine/top", {"rtgi_mid"}, {root_ / "engine"});
        map_.add("rtgi_backends", root_ / "backends", {"rtgi_low"}, {root_ / "engine", root_ / "backends"});
    }
    void write(const std::string& rel, const std::string& text) {
        fs::create_directories((root_ / rel).parent_path());
        std::ofstream(root_ / rel) << text;
    }
    std::vector<std::string> violations() { return checkLayers(map_, root_).violations; }

    fs::path root_;
    LayerMap map_;
};

TEST_F(LayerTree, IncludesDownAnyNumberOfLinksPass) {
    write("engine/top/Top.cpp", "#include \"top/Top.h\"\n#include \"low/Low.h\"\n#include <mid/Mid.h>\n#include <vector>\n");
    write("engine/mid/Mid.cpp", "#include \"Mid.h\"\n#include \"../low/Low.h\"\n");
    write("backends/Backend.cpp", "#include \"low/Low.h\"\n#include \"Backend.h\"\n");
    EXPECT_TRUE(violations().empty()) << ::testing::PrintToString(violations());
    EXPECT_EQ(checkLayers(map_, root_).projectIncludes, 7u);
}

TEST_F(LayerTree, EverySpellingOfAnUpwardIncludeIsFound) {
    const std::vector<std::string> spellings{
        "#include \"top/Top.h\"", "#include <top/Top.h>", "#include \"../top/Top.h\"", "   #include \"top/Top.h\"",
        "\t#\tinclude\t\"mid/Mid.h\"", "#  include <mid/Mid.h>", "#include \"../mid/../top/Top.h\"",
    };
    for (const std::string& s : spellings) {
        write("engine/low/Low.cpp", "// a comment\n" + s + "\n");
        const auto v = violations();
        ASSERT_EQ(v.size(), 1u) << s << ": " << ::testing::PrintToString(v);
        EXPECT_NE(v[0].find("engine/low/Low.cpp:2:"), std::string::npos) << v[0];
        EXPECT_NE(v[0].find("does not link"), std::string::npos) << v[0];
    }
}

TEST_F(LayerTree, ABackendIncludingTheEngineAboveTheInterfaceIsFound) {
    write("backends/Backend.cpp", "#include \"top/Top.h\"\n");
    ASSERT_EQ(violations().size(), 1u);
    EXPECT_NE(violations()[0].find("backends/Backend.cpp:1: includes \"top/Top.h\" (engine/top/Top.h)"), std::string::npos)
        << violations()[0];
}

TEST_F(LayerTree, CommentsAndOtherDirectivesAreNotIncludes) {
    write("engine/low/Low.cpp", "// #include \"top/Top.h\"\n *  #include <top/Top.h>\n#define X \"top/Top.h\"\n"
                                "#include_next <top/Top.h>\n#include \"no/Such.h\"\n");
    EXPECT_TRUE(violations().empty()) << ::testing::PrintToString(violations());
}

TEST_F(LayerTree, AFolderNoLibraryOwnsIsAnError) {
    write("engine/orphan/Orphan.h", "#include \"low/Low.h\"\n");
    write("engine/Loose.cpp", "");
    const auto v = violations();
    ASSERT_EQ(v.size(), 2u) << ::testing::PrintToString(v);
    EXPECT_NE(v[0].find("engine/Loose.cpp: in no layer"), std::string::npos) << v[0];
    EXPECT_NE(v[1].find("engine/orphan/Orphan.h: in no layer"), std::string::npos) << v[1];
}

TEST_F(LayerTree, ANestedFolderWithoutItsOwnLibraryBelongsToTheLayerAbove) {
    write("engine/low/detail/Detail.h", "#include \"top/Top.h\"\n");
    const auto v = violations();
    ASSERT_EQ(v.size(), 1u) << ::testing::PrintToString(v);
    EXPECT_NE(v[0].find("engine/low (rtgi_low) does not link engine/top (rtgi_top)"), std::string::npos) << v[0];
}

TEST(LayerManifest, ABadLineNamesTheFileAndLine) {
    const fs::path file = outputDir("layers") / "bad.tsv";
    std::ofstream(file) << "rtgi_core\t/x\t\t\nonly-a-name\n";
    try {
        LayerMap::read(file);
        FAIL() << "a line without a folder was accepted";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("bad.tsv:2"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace rtgi::test
