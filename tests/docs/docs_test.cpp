// The pages as a reader follows them: every relative link and picture of README.md and
// docs/*.md leads somewhere (a heading, where the link names one), every file of the tree a
// code span names is there, README.md stays a front page of at most 150 lines, and
// docs/demo.md names every option `rtgi-demo --help` prints.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <optional>
#include <regex>
#include <set>
#include <sstream>

#include "RunProgram.h"
#include "TextFile.h"
#include "TestPaths.h"

namespace rtgi::test {
namespace {

namespace fs = std::filesystem;

// README.md and the pages directly under docs/ (the generated reports' subfolders are theirs).
std::vector<fs::path> pages() {
    std::vector<fs::path> out{sourceDir() / "README.md"};
    for (const auto& e : fs::directory_iterator(sourceDir() / "docs"))
        if (e.is_regular_file() && e.path().extension() == ".md") out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

// The text with code blocks and code spans blanked: `[&](int x)` in C++ is not a link.
std::string withoutCode(const std::string& text) {
    std::string out;
    std::istringstream lines(text);
    bool fenced = false;
    for (std::string line; std::getline(lines, line);) {
        const auto first = line.find_first_not_of(' ');
        if (first != std::string::npos && line.compare(first, 3, "```") == 0) {
            fenced = !fenced;
            out += '\n';
            continue;
        }
        if (!fenced) {
            bool span = false;
            for (char& c : line) {
                if (c == '`') span = !span;
                if (span || c == '`') c = ' ';
            }
            out += line;
        }
        out += '\n';
    }
    return out;
}

// A heading's anchor as GitHub makes it: lower case, punctuation dropped, spaces to hyphens.
std::set<std::string> anchors(const std::string& text) {
    std::set<std::string> out;
    std::istringstream lines(withoutCode(text));
    for (std::string line; std::getline(lines, line);) {
        if (line.empty() || line[0] != '#') continue;
        const auto start = line.find_first_not_of('#');
        if (start == std::string::npos || line[start] != ' ') continue;
        std::string slug;
        for (char c : line.substr(start + 1)) {
            const auto u = static_cast<unsigned char>(c);
            if (std::isalnum(u) && u < 0x80) slug += char(std::tolower(u));
            else if (c == ' ' || c == '-') slug += '-';
            else if (c == '_') slug += '_';
        }
        out.insert(slug);
    }
    return out;
}

// Link and picture targets: [text](target), ![alt](target "title"), <img src="target">, [ref]: target.
std::vector<std::string> targets(const std::string& text) {
    static const std::regex inlineLink(R"re(\]\(\s*<?([^)\s>]+)>?(?:\s+"[^"]*")?\s*\))re");
    static const std::regex image(R"re(<img\s[^>]*src\s*=\s*"([^"]+)")re");
    static const std::regex reference(R"((?:^|\n)\s*\[[^\]]+\]:\s*(\S+))");
    const std::string t = withoutCode(text);
    std::vector<std::string> out;
    for (const std::regex* re : {&inlineLink, &image, &reference})
        for (std::sregex_iterator i(t.begin(), t.end(), *re), end; i != end; ++i) out.push_back((*i)[1]);
    return out;
}

bool external(const std::string& target) {
    static const std::regex scheme("^[A-Za-z][A-Za-z0-9+.-]*:");
    return std::regex_search(target, scheme);
}

TEST(Docs, EveryRelativeLinkAndPictureExists) {
    std::size_t checked = 0;
    for (const fs::path& page : pages()) {
        const std::string text = readTextFile(page);
        for (const std::string& target : targets(text)) {
            if (external(target)) continue;
            ++checked;
            const auto hash = target.find('#');
            const std::string file = target.substr(0, hash), anchor = hash == std::string::npos ? "" : target.substr(hash + 1);
            const fs::path resolved = file.empty() ? page : (page.parent_path() / file).lexically_normal();
            const std::string where = page.lexically_relative(sourceDir()).string() + " links to " + target;
            if (!fs::exists(resolved)) {
                ADD_FAILURE() << where << ": there is no " << resolved;
                continue;
            }
            if (!anchor.empty() && resolved.extension() == ".md") {
                EXPECT_TRUE(anchors(readTextFile(resolved)).count(anchor)) << where << ": no heading of " << resolved << " has that anchor";
            }
        }
    }
    EXPECT_GT(checked, 10u) << "hardly any links found: is the link parser broken?";
}

// The code spans outside code blocks: `engine/app/CFont.h` is a file the page names.
std::vector<std::string> codeSpans(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream lines(text);
    bool fenced = false;
    for (std::string line; std::getline(lines, line);) {
        const auto first = line.find_first_not_of(' ');
        if (first != std::string::npos && line.compare(first, 3, "```") == 0) fenced = !fenced;
        if (fenced) continue;
        for (std::size_t open = line.find('`'); open != std::string::npos;) {
            const std::size_t close = line.find('`', open + 1);
            if (close == std::string::npos) break;
            out.push_back(line.substr(open + 1, close - open - 1));
            open = line.find('`', close + 1);
        }
    }
    return out;
}

// A path in the tree, as a page writes it in a code span: one word under a top-level folder
// of the checkout, no wildcard or placeholder (`tests/mutations/*.txt`, `<prefix>/lib`); a
// ":line" or ":symbol" after it is dropped.
std::optional<std::string> treePath(std::string span) {
    static const std::regex path(R"(^(engine|apps|backends|tests|shaders|scripts|docs|benchmarks|scenes|cmake|examples|fuzz|\.ci)/[A-Za-z0-9_./+-]*$)");
    span = span.substr(0, span.find(':'));
    if (!std::regex_match(span, path)) return std::nullopt;
    return span;
}

TEST(Docs, EveryFileACodeSpanNamesExists) {
    std::size_t checked = 0;
    for (const fs::path& page : pages())
        for (const std::string& span : codeSpans(readTextFile(page)))
            if (const auto file = treePath(span)) {
                ++checked;
                EXPECT_TRUE(fs::exists(sourceDir() / *file))
                    << page.lexically_relative(sourceDir()).string() << " names `" << span << "`, which is not in the tree";
            }
    EXPECT_GT(checked, 20u) << "hardly any file names found: is the span parser broken?";
}

TEST(Docs, ReadmeIsAFrontPageOfAtMost150Lines) {
    const std::string text = readTextFile(sourceDir() / "README.md");
    const auto lines = std::count(text.begin(), text.end(), '\n') + (!text.empty() && text.back() != '\n');
    EXPECT_LE(lines, 150) << "README.md is the front page: move the details to a page under docs/";
}

// The options of --help: a line that starts "  -" names one or more, comma-separated, each
// possibly followed by "{default}", ":{choices}" or a value name after a blank.
std::vector<std::string> helpOptions(const std::string& help) {
    std::vector<std::string> out;
    std::istringstream lines(help);
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("  -", 0) != 0) continue;
        std::string names = line.substr(2, line.find(' ', 2) - 2);
        std::istringstream parts(names);
        for (std::string name; std::getline(parts, name, ',');) {
            name = name.substr(0, name.find_first_of("{:"));
            if (!name.empty() && name[0] == '!') name.erase(0, 1);
            if (name.size() > 1) out.push_back(name);
        }
    }
    return out;
}

TEST(Docs, DemoPageNamesEveryOptionOfTheHelp) {
    const ProgramResult help = runProgram(demoPath(), {"--help"});
    ASSERT_EQ(help.exitCode, 0) << help.output;
    const std::vector<std::string> options = helpOptions(help.output);
    ASSERT_GT(options.size(), 40u) << "too few options parsed from --help:\n" << help.output;
    const std::string page = readTextFile(sourceDir() / "docs/demo.md");
    for (const std::string& option : options) {
        const std::regex named("(^|[^A-Za-z0-9-])" + option + "($|[^A-Za-z0-9-])");
        EXPECT_TRUE(std::regex_search(page, named)) << "docs/demo.md does not name " << option << ", which rtgi-demo --help prints";
    }
}

} // namespace
} // namespace rtgi::test
