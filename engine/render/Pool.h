#pragma once
// A fixed-capacity pool of records addressed by generation-counted handles (Handles.h).
// A full pool returns an invalid handle instead of growing without bound; a lookup with a
// stale or out-of-range handle returns null instead of touching another resource.
#include <cstdint>
#include <vector>

#include "render/Handles.h"

namespace rtgi::render {

template <class HandleT, class Record>
class Pool {
public:
    explicit Pool(std::uint16_t capacity = 4096) : slots_(std::size_t(capacity) + 1) {
        for (std::uint16_t s = capacity; s >= 1; --s) free_.push_back(s);
    }

    HandleT add(Record record) {
        if (free_.empty()) return {};
        std::uint16_t slot = free_.back();
        free_.pop_back();
        Slot& s = slots_[slot];
        s.alive = true;
        s.record = std::move(record);
        ++live_;
        return HandleT::make(slot, s.generation);
    }

    Record* get(HandleT h) {
        if (!h.valid() || h.slot() >= slots_.size()) return nullptr;
        Slot& s = slots_[h.slot()];
        return s.alive && s.generation == h.generation() ? &s.record : nullptr;
    }
    const Record* get(HandleT h) const { return const_cast<Pool*>(this)->get(h); }

    bool remove(HandleT h) {
        if (!get(h)) return false;
        Slot& s = slots_[h.slot()];
        s.alive = false;
        s.record = Record{};
        // Generation 0 is skipped so that make(slot, 0) of a fresh pool is never reused.
        s.generation = std::uint16_t(s.generation + 1 == 0 ? 1 : s.generation + 1);
        free_.push_back(h.slot());
        --live_;
        return true;
    }

    std::size_t live() const { return live_; }

    template <class F>
    void forEach(F&& f) const {
        for (std::size_t i = 1; i < slots_.size(); ++i)
            if (slots_[i].alive) f(HandleT::make(std::uint16_t(i), slots_[i].generation), slots_[i].record);
    }

private:
    struct Slot {
        std::uint16_t generation = 1;
        bool alive = false;
        Record record{};
    };
    std::vector<Slot> slots_;
    std::vector<std::uint16_t> free_;
    std::size_t live_ = 0;
};

} // namespace rtgi::render
