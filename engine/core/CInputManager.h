#pragma once
// Keyboard and mouse state (thesis 4.2.2: "hides functions needed for handling mouse and
// keyboard").
//
// Events come from a window (the GLFW surface feeds them through onKey/onMouse*) or from
// a script, so tests and benchmarks replay exactly the same input:
//
//     CInputManager input;
//     surface.attachInput(input);           // real window
//     input.onKey(Key::W, true);            // or injected by a test
//     input.beginFrame();                   // once per frame, before reading
//     if (input.down(Key::W)) camera.moveForward(dt);
//     if (input.pressed(Key::F1)) showHelp = !showHelp;   // true only on the first frame
#include <array>
#include <cstdint>
#include <string_view>

namespace rtgi {

enum class Key : std::uint16_t {
    Unknown = 0,
    A, B, C, D, E, F, G, H, I, J, K, L, M, N, O, P, Q, R, S, T, U, V, W, X, Y, Z,
    Num0, Num1, Num2, Num3, Num4, Num5, Num6, Num7, Num8, Num9,
    F1, F2, F3, F4, F5, F6, F7, F8, F9, F10, F11, F12,
    Escape, Space, Enter, Tab, Backspace,
    Left, Right, Up, Down, PageUp, PageDown, Home, End,
    LeftShift, RightShift, LeftControl, RightControl, LeftAlt, RightAlt,
    Plus, Minus, LeftBracket, RightBracket, Comma, Period,
    Count
};

enum class MouseButton : std::uint8_t { Left = 0, Right, Middle, Count };

Key keyFromName(std::string_view name);     // "W", "F1", "Escape", "LeftShift"; Unknown if none
std::string_view keyName(Key key);

class CInputManager {
public:
    // Event entry points (window callbacks or scripts).
    void onKey(Key key, bool down);
    void onMouseMove(double x, double y);
    void onMouseButton(MouseButton button, bool down);
    void onScroll(double dy) { scroll_ += dy; }

    // Latches this frame's view of the events since the last call.
    void beginFrame();

    bool down(Key key) const { return current_[index(key)]; }
    bool pressed(Key key) const { return current_[index(key)] && !previous_[index(key)]; }
    bool released(Key key) const { return !current_[index(key)] && previous_[index(key)]; }
    bool down(MouseButton b) const { return buttons_[std::size_t(b)]; }
    double mouseX() const { return mouseX_; }
    double mouseY() const { return mouseY_; }
    double mouseDeltaX() const { return frameDx_; }
    double mouseDeltaY() const { return frameDy_; }
    double scrollDelta() const { return frameScroll_; }

private:
    static std::size_t index(Key k) { return std::size_t(k) < std::size_t(Key::Count) ? std::size_t(k) : 0; }
    std::array<bool, std::size_t(Key::Count)> live_{}, current_{}, previous_{};
    // A key pressed and released between two frames must still count as pressed once.
    std::array<bool, std::size_t(Key::Count)> tapped_{};
    std::array<bool, std::size_t(MouseButton::Count)> buttons_{};
    double mouseX_ = 0, mouseY_ = 0, dx_ = 0, dy_ = 0, scroll_ = 0;
    double frameDx_ = 0, frameDy_ = 0, frameScroll_ = 0;
    bool haveMouse_ = false;
};

} // namespace rtgi
