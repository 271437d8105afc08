// CInputScript::parse on its own (the demo runs scripts in interactive_test.cpp): events
// sorted by frame, and bad lines named by file and line, motions beyond the bound included.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "app/CInputScript.h"
#include "core/Error.h"

namespace rtgi {
namespace {

std::string errorOf(const std::string& text) {
    try {
        CInputScript::parse(text, "s.txt");
    } catch (const Error& e) {
        return e.what();
    }
    return {};
}

TEST(InputScript, EventsSortedByFrameInFileOrderWithin) {
    const auto s = CInputScript::parse("5 key W down\n1 mouse 3 -4 # look\n5 key W up\n\n1 screenshot a.png\n", "s.txt");
    ASSERT_EQ(s.events().size(), 4u);
    EXPECT_EQ(s.events()[0].type, InputEvent::Type::Mouse);
    EXPECT_EQ(s.events()[1].type, InputEvent::Type::Screenshot);
    EXPECT_TRUE(s.events()[2].down);
    EXPECT_FALSE(s.events()[3].down);
    EXPECT_EQ(s.events()[3].line, 3u);
    EXPECT_EQ(s.lastFrame(), 5u);
}

// Motions beyond the bound are refused: two of 1e308 pixels each would drive the replayed
// cursor to infinity (and the camera with it); fuzz/fuzz_script.cpp reaches them.
TEST(InputScript, MotionBeyondTheBoundIsRefused) {
    EXPECT_EQ(errorOf("0 mouse 1e6 -1e6\n"), "");
    EXPECT_EQ(errorOf("0 mouse 1 2\n1 mouse 1e308 0\n"), "s.txt: line 2: motion of 1e308 pixels is beyond +-1e6");
    EXPECT_EQ(errorOf("0 mouse 0 -1000001\n"), "s.txt: line 1: motion of -1000001 pixels is beyond +-1e6");

    auto s = CInputScript::parse("0 mouse 1e6 0\n1 mouse 1e6 0\n2 mouse 1e6 0\n", "s.txt");
    CInputManager input;
    for (std::uint64_t frame = 0; frame <= 2; ++frame) {
        s.apply(frame, input);
        input.beginFrame();
    }
    EXPECT_DOUBLE_EQ(input.mouseX(), 3e6);
}

TEST(InputScript, BadLinesNameFileAndLine) {
    EXPECT_EQ(errorOf("0 key W down\nx key W down\n").rfind("s.txt: line 2: 'x' is not a frame number", 0), 0u);
    EXPECT_EQ(errorOf("0 mouse 1 nan\n"), "s.txt: line 1: 'nan' is not a number of pixels");
    EXPECT_EQ(errorOf("0 key Wubble down\n").rfind("s.txt: line 1: unknown key name 'Wubble'", 0), 0u);
}

} // namespace
} // namespace rtgi
