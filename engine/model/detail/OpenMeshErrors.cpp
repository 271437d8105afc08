#include "model/detail/OpenMeshErrors.h"

#include <OpenMesh/Core/System/omstream.hh>

#include <iostream>
#include <mutex>

namespace rtgi::detail {
namespace {

// Where omerr() writes: std::cerr, or the text of the CaptureOpenMeshErrors in force.
// OpenMesh's multiplexer allocates a target on every connect() and drops it without freeing
// on disconnect() (OpenMesh 9.0, mostream.hh), so this stream is connected once, for the
// life of the process, in place of std::cerr, and only the destination it forwards to changes.
class OmerrRouter : public std::streambuf {
public:
    static OmerrRouter& instance() {
        static OmerrRouter* router = [] {
            auto* r = new OmerrRouter;   // lives as long as omerr(), which holds it
            omerr().disconnect(std::cerr);
            omerr().connect(r->stream_);
            return r;
        }();
        return *router;
    }
    // Sends what OpenMesh says to `capture` (nullptr: std::cerr again); returns the previous one.
    std::ostringstream* route(std::ostringstream* capture) {
        std::lock_guard lock(mutex_);
        std::swap(capture, capture_);
        return capture;
    }

private:
    OmerrRouter() : stream_(this) {}
    int overflow(int c) override {
        if (c == traits_type::eof()) return traits_type::not_eof(c);
        const char ch = traits_type::to_char_type(c);
        return xsputn(&ch, 1) == 1 ? c : traits_type::eof();
    }
    std::streamsize xsputn(const char* s, std::streamsize n) override {
        std::lock_guard lock(mutex_);
        if (capture_) capture_->write(s, n);
        else std::cerr.write(s, n);
        return n;
    }

    std::mutex mutex_;
    std::ostringstream* capture_ = nullptr;
    std::ostream stream_;
};

} // namespace

CaptureOpenMeshErrors::CaptureOpenMeshErrors() : previous_(OmerrRouter::instance().route(&text_)) {
    omlog().disable();
    omout().disable();
}

CaptureOpenMeshErrors::~CaptureOpenMeshErrors() {
    omerr().flush();
    OmerrRouter::instance().route(previous_);
    omlog().enable();
    omout().enable();
}

std::string CaptureOpenMeshErrors::said() {
    omerr().flush();
    std::string s = text_.str();
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    for (auto& c : s) if (c == '\n') c = ';';
    return s;
}

} // namespace rtgi::detail
