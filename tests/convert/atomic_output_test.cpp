// AtomicOutput (engine/model/export/AtomicOutput.h), the converter's all-or-nothing output,
// on its own: temporaries beside the final names under the documented name, nothing under a
// final name before commit(), and without a commit the temporaries go and old files stay.
#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <sstream>

#include "TestData.h"
#include "model/export/AtomicOutput.h"

namespace rtgi::test {
namespace {
namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

void writeFile(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

std::size_t filesIn(const fs::path& dir) {
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
    return n;
}

fs::path freshDir() {
    const fs::path d = outputDir("atomic-output");
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

TEST(AtomicOutput, TemporariesAreHiddenBesideTheirFinalNames) {
    const fs::path dir = freshDir();
    AtomicOutput out;
    const fs::path tmp = out.add(dir / "scene.obj");
    EXPECT_EQ(tmp, dir / (".scene.tmp-" + std::to_string(::getpid()) + ".obj"));
    EXPECT_FALSE(fs::exists(tmp)) << "add() reserves a name, it creates nothing";
    EXPECT_THROW(out.add(dir / "scene.obj"), std::exception) << "the same output named twice";
}

TEST(AtomicOutput, NothingReachesAFinalNameBeforeTheCommit) {
    const fs::path dir = freshDir();
    writeFile(dir / "out.obj", "old obj\n");
    {
        AtomicOutput out;
        const fs::path mtl = out.add(dir / "out.mtl"), obj = out.add(dir / "out.obj");
        writeFile(mtl, "new mtl\n");
        writeFile(obj, "new obj\n");
        EXPECT_EQ(slurp(dir / "out.obj"), "old obj\n");
        EXPECT_FALSE(fs::exists(dir / "out.mtl"));
        out.commit();
        EXPECT_FALSE(fs::exists(mtl));
        EXPECT_FALSE(fs::exists(obj));
    }
    EXPECT_EQ(slurp(dir / "out.obj"), "new obj\n");
    EXPECT_EQ(slurp(dir / "out.mtl"), "new mtl\n");
    EXPECT_EQ(filesIn(dir), 2u) << "a committed output leaves only its final files";
}

TEST(AtomicOutput, WithoutACommitTheTemporariesGoAndTheOldFilesStay) {
    const fs::path dir = freshDir();
    writeFile(dir / "out.obj", "old obj\n");
    {
        AtomicOutput out;
        writeFile(out.add(dir / "out.mtl"), "half an mtl");
        writeFile(out.add(dir / "out.obj"), "half an obj");
        EXPECT_EQ(filesIn(dir), 3u);
        // A writer that throws here leaves the scope without commit().
    }
    EXPECT_EQ(slurp(dir / "out.obj"), "old obj\n");
    EXPECT_FALSE(fs::exists(dir / "out.mtl"));
    EXPECT_EQ(filesIn(dir), 1u) << "the temporaries of an output never committed stayed behind";
}

TEST(AtomicOutput, ACommitWithAMissingTemporaryNamesIt) {
    const fs::path dir = freshDir();
    AtomicOutput out;
    const fs::path tmp = out.add(dir / "never.obj");
    try {
        out.commit(true);
        FAIL() << "a commit of a file never written succeeded";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find(tmp.filename().string()), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(dir / "never.obj"));
}

} // namespace
} // namespace rtgi::test
