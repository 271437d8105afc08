#include "core/CTimer.h"

#include <thread>

namespace rtgi {

CTimer::CTimer() : last_(Clock::now()), windowStart_(last_) {}

void CTimer::setFixedStep(double seconds) { fixedStep_ = seconds > 0 ? seconds : 0; }
void CTimer::setFrameCap(double fps) { cap_ = fps > 0 ? fps : 0; }

void CTimer::tick() {
    auto now = Clock::now();
    if (cap_ > 0) {
        auto minFrame = std::chrono::duration<double>(1.0 / cap_);
        if (now - last_ < minFrame) {
            std::this_thread::sleep_for(minFrame - (now - last_));
            now = Clock::now();
        }
    }
    realDelta_ = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    // The first tick has no previous frame: it starts the clock at zero time.
    delta_ = frame_ == 0 ? 0.0 : (fixedStep_ > 0 ? fixedStep_ : realDelta_);
    time_ += delta_;
    ++frame_;
    ++windowFrames_;
    double window = std::chrono::duration<double>(now - windowStart_).count();
    if (window >= 0.5) {
        fps_ = double(windowFrames_) / window;
        windowFrames_ = 0;
        windowStart_ = now;
    } else if (fps_ == 0 && realDelta_ > 0 && frame_ > 1) {
        fps_ = 1.0 / realDelta_;
    }
}

} // namespace rtgi
