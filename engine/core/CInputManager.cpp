#include "core/CInputManager.h"

#include <string>

namespace rtgi {
namespace {

constexpr std::string_view kNames[] = {
    "Unknown",
    "A", "B", "C", "D", "E", "F", "G", "H", "I", "J", "K", "L", "M", "N", "O", "P", "Q", "R", "S", "T", "U",
    "V", "W", "X", "Y", "Z",
    "0", "1", "2", "3", "4", "5", "6", "7", "8", "9",
    "F1", "F2", "F3", "F4", "F5", "F6", "F7", "F8", "F9", "F10", "F11", "F12",
    "Escape", "Space", "Enter", "Tab", "Backspace",
    "Left", "Right", "Up", "Down", "PageUp", "PageDown", "Home", "End",
    "LeftShift", "RightShift", "LeftControl", "RightControl", "LeftAlt", "RightAlt",
    "Plus", "Minus", "LeftBracket", "RightBracket", "Comma", "Period",
};
static_assert(std::size(kNames) == std::size_t(Key::Count), "every Key has a name");

} // namespace

Key keyFromName(std::string_view name) {
    for (std::size_t i = 1; i < std::size(kNames); ++i)
        if (kNames[i] == name) return Key(i);
    return Key::Unknown;
}

std::string_view keyName(Key key) {
    return std::size_t(key) < std::size(kNames) ? kNames[std::size_t(key)] : kNames[0];
}

void CInputManager::onKey(Key key, bool isDown) {
    auto i = index(key);
    if (isDown) tapped_[i] = true;
    live_[i] = isDown;
}

void CInputManager::onMouseMove(double x, double y) {
    if (haveMouse_) {
        dx_ += x - mouseX_;
        dy_ += y - mouseY_;
    }
    haveMouse_ = true;
    mouseX_ = x;
    mouseY_ = y;
}

void CInputManager::onMouseButton(MouseButton button, bool isDown) {
    if (std::size_t(button) < buttons_.size()) buttons_[std::size_t(button)] = isDown;
}

void CInputManager::beginFrame() {
    previous_ = current_;
    for (std::size_t i = 0; i < live_.size(); ++i) {
        current_[i] = live_[i] || tapped_[i];
        tapped_[i] = false;
    }
    // A tap (down and up within one frame) shows as down this frame and up the next.
    frameDx_ = dx_;
    frameDy_ = dy_;
    frameScroll_ = scroll_;
    dx_ = dy_ = scroll_ = 0;
}

} // namespace rtgi
