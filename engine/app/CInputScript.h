#pragma once
// Recorded input, replayed frame by frame (tests, benchmarks, demos without hands).
//
// A text file, one event per line; '#' starts a comment. Frames count from 0 (the first
// frame drawn). Events of frame N are fed to the CInputManager at the start of frame N,
// before CInputManager::beginFrame(), so frame N's update() sees them:
//
//     # frame  event
//     0   key W down              # key names as keyName(): W, F1, LeftShift, PageUp, Plus ...
//     30  key W up
//     31  mouse 120 -40           # relative motion in pixels (x right, y down), at most 1e6
//     31  button right down       # left | right | middle, down | up
//     40  screenshot shot.png     # saves frame 40 as drawn (overlay included), after it is drawn
//
// A bad line is an error naming file:line and what is wrong.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/CInputManager.h"

namespace rtgi {

struct InputEvent {
    enum class Type { Key, Mouse, Button, Screenshot } type = Type::Key;
    std::uint64_t frame = 0;
    Key key = Key::Unknown;
    MouseButton button = MouseButton::Left;
    bool down = false;
    double dx = 0, dy = 0;
    std::string file;          // screenshot
    std::uint64_t line = 0;    // in the script, for messages
};

class CInputScript {
public:
    // Throws rtgi::Error("file: line N", ...) on a bad line.
    static CInputScript load(const std::filesystem::path& file);
    static CInputScript parse(const std::string& text, const std::string& fileName);

    // Feeds frame's input events to `input`; returns the screenshots asked for that frame.
    std::vector<std::string> apply(std::uint64_t frame, CInputManager& input);
    const std::vector<InputEvent>& events() const { return events_; }
    std::uint64_t lastFrame() const { return events_.empty() ? 0 : events_.back().frame; }

private:
    std::vector<InputEvent> events_;   // sorted by frame, file order within a frame
    std::size_t next_ = 0;
    double cursorX_ = 0, cursorY_ = 0;
    bool primed_ = false;
};

} // namespace rtgi
