#pragma once
// Per-thread scratch arrays that loaders reuse from one load to the next.
//
// A loader's temporaries (parsed positions, per-corner indices, dedupe chains, normals)
// are big and short-lived. Fresh ones cost a page fault per 4 KiB on first touch, which on
// virtual machines is a large part of a load; a thread that loads several models (the
// background loader, a converter, a benchmark) reuses the same pages instead. Arrays that
// grew beyond kKeepBytes are released after the load, so a huge scene does not pin its
// temporaries for the rest of the program.
//
//     detail::ScratchLease<MyScratch> s;     // a thread's MyScratch, or a private one if
//     s->positions.clear();                  // this thread already holds it (re-entrance)
#include <cstddef>
#include <memory>
#include <vector>

namespace rtgi::detail {

constexpr std::size_t kKeepBytes = std::size_t(48) << 20;

template <class T>
void releaseIfHuge(std::vector<T>& v) {
    if (v.capacity() * sizeof(T) > kKeepBytes) std::vector<T>().swap(v);
}

// S must have a member function trim() that calls releaseIfHuge on its arrays.
template <class S>
class ScratchLease {
public:
    ScratchLease() {
        State& st = state();
        if (!st.busy) {
            st.busy = true;
            s_ = &st.shared;
            shared_ = true;
        } else {
            own_ = std::make_unique<S>();
            s_ = own_.get();
        }
    }
    ~ScratchLease() {
        if (shared_) {
            s_->trim();
            state().busy = false;
        }
    }
    ScratchLease(const ScratchLease&) = delete;
    ScratchLease& operator=(const ScratchLease&) = delete;
    S* operator->() { return s_; }
    S& operator*() { return *s_; }

private:
    struct State {
        S shared;
        bool busy = false;
    };
    static State& state() {
        thread_local State st;
        return st;
    }
    S* s_ = nullptr;
    std::unique_ptr<S> own_;
    bool shared_ = false;
};

// Makes v hold at least n elements without shrinking or re-initialising what it holds;
// returns its data. For arrays whose every used element is written before it is read.
template <class T>
T* atLeast(std::vector<T>& v, std::size_t n) {
    if (v.size() < n) v.resize(n);
    return v.data();
}

} // namespace rtgi::detail
