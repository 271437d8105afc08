#include "app/CInputScript.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/Error.h"

namespace rtgi {

namespace {
// The largest mouse motion one script event may give, in pixels: far beyond any screen.
constexpr double kMaxMotion = 1e6;
} // namespace

CInputScript CInputScript::load(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw Error(file.string(), "cannot open input script");
    std::ostringstream text;
    text << in.rdbuf();
    return parse(text.str(), file.string());
}

CInputScript CInputScript::parse(const std::string& text, const std::string& fileName) {
    CInputScript script;
    std::istringstream in(text);
    std::string line;
    for (std::uint64_t n = 1; std::getline(in, line); ++n) {
        line = line.substr(0, line.find('#'));
        std::istringstream words(line);
        std::vector<std::string> w;
        for (std::string s; words >> s;) w.push_back(s);
        if (w.empty()) continue;
        const std::string where = whereLine(fileName, n);
        auto bad = [&](const std::string& what) { throw Error(where, what); };
        InputEvent e;
        e.line = n;
        {
            auto [end, ec] = std::from_chars(w[0].data(), w[0].data() + w[0].size(), e.frame);
            if (ec != std::errc() || end != w[0].data() + w[0].size())
                bad("'" + w[0] + "' is not a frame number (expected '<frame> key|mouse|button|screenshot ...')");
        }
        if (w.size() < 2) bad("missing event after the frame number (key, mouse, button or screenshot)");
        const std::string& kind = w[1];
        auto upDown = [&](const std::string& s) {
            if (s != "down" && s != "up") bad("expected 'down' or 'up', got '" + s + "'");
            return s == "down";
        };
        if (kind == "key") {
            if (w.size() != 4) bad("expected '<frame> key <Name> down|up'");
            e.type = InputEvent::Type::Key;
            e.key = keyFromName(w[2]);
            if (e.key == Key::Unknown) bad("unknown key name '" + w[2] + "' (names as W, F1, Space, LeftShift, PageUp, Plus)");
            e.down = upDown(w[3]);
        } else if (kind == "mouse") {
            if (w.size() != 4) bad("expected '<frame> mouse <dx> <dy>'");
            e.type = InputEvent::Type::Mouse;
            double* out[2] = {&e.dx, &e.dy};
            for (int k = 0; k < 2; ++k) {
                const std::string& s = w[2 + std::size_t(k)];
                auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), *out[k]);
                if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(*out[k]))
                    bad("'" + s + "' is not a number of pixels");
                // Motions add up into the cursor position: bounded, no script can drive it to
                // infinity (two motions of 1e308 would), whatever its length.
                if (std::fabs(*out[k]) > kMaxMotion) bad("motion of " + s + " pixels is beyond +-1e6");
            }
        } else if (kind == "button") {
            if (w.size() != 4) bad("expected '<frame> button left|right|middle down|up'");
            e.type = InputEvent::Type::Button;
            if (w[2] == "left") e.button = MouseButton::Left;
            else if (w[2] == "right") e.button = MouseButton::Right;
            else if (w[2] == "middle") e.button = MouseButton::Middle;
            else bad("unknown mouse button '" + w[2] + "' (left, right, middle)");
            e.down = upDown(w[3]);
        } else if (kind == "screenshot") {
            if (w.size() != 3) bad("expected '<frame> screenshot FILE' (no spaces in FILE)");
            e.type = InputEvent::Type::Screenshot;
            e.file = w[2];
        } else {
            bad("unknown event '" + kind + "' (key, mouse, button, screenshot)");
        }
        script.events_.push_back(std::move(e));
    }
    std::stable_sort(script.events_.begin(), script.events_.end(),
                     [](const InputEvent& a, const InputEvent& b) { return a.frame < b.frame; });
    return script;
}

std::vector<std::string> CInputScript::apply(std::uint64_t frame, CInputManager& input) {
    std::vector<std::string> shots;
    if (!primed_) {
        // The first motion event only sets the cursor; start from where the input thinks it is.
        cursorX_ = input.mouseX();
        cursorY_ = input.mouseY();
        input.onMouseMove(cursorX_, cursorY_);
        primed_ = true;
    }
    while (next_ < events_.size() && events_[next_].frame <= frame) {
        const InputEvent& e = events_[next_++];
        switch (e.type) {
        case InputEvent::Type::Key: input.onKey(e.key, e.down); break;
        case InputEvent::Type::Button: input.onMouseButton(e.button, e.down); break;
        case InputEvent::Type::Mouse:
            cursorX_ = input.mouseX() + e.dx;
            cursorY_ = input.mouseY() + e.dy;
            input.onMouseMove(cursorX_, cursorY_);
            break;
        case InputEvent::Type::Screenshot: shots.push_back(e.file); break;
        }
    }
    return shots;
}

} // namespace rtgi
