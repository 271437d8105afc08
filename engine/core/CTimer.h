#pragma once
// Frame timing (thesis 4.2.2): frame time, frames per second, and an optional cap.
//
// Movement is scaled by deltaSeconds() so it is frame-rate independent. Headless runs use
// a fixed step (setFixedStep(1/60.0)): frame N then shows the same time, and so the same
// picture, on every machine.
//
//     CTimer timer;
//     timer.setFrameCap(60);                 // optional: sleep to at most 60 fps
//     while (running) { timer.tick(); camera.move(speed * timer.deltaSeconds()); ... }
#include <chrono>
#include <cstdint>

namespace rtgi {

class CTimer {
public:
    using Clock = std::chrono::steady_clock;

    CTimer();
    // Starts a new frame: measures (or, with a fixed step, assigns) the last frame's time.
    void tick();
    void setFixedStep(double seconds);      // 0: measure real time
    void setFrameCap(double fps);           // 0: no cap
    double deltaSeconds() const { return delta_; }
    double timeSeconds() const { return time_; }   // scene time since start
    std::uint64_t frame() const { return frame_; }
    // Averaged over the last half second of real time (stable enough to print).
    double fps() const { return fps_; }
    double frameMilliseconds() const { return realDelta_ * 1000.0; }

private:
    Clock::time_point last_;
    Clock::time_point windowStart_;
    std::uint64_t windowFrames_ = 0;
    double fixedStep_ = 0, cap_ = 0;
    double delta_ = 0, realDelta_ = 0, time_ = 0, fps_ = 0;
    std::uint64_t frame_ = 0;
};

} // namespace rtgi
