#pragma once
// What every loader takes besides the bytes: how to read companion files (an OBJ's MTL
// libraries), where to report progress, and when to stop.
//
//     rtgi::LoadOptions opt;
//     opt.progress = &myAtomicFloat;    // 0..1, written from the loading thread
//     opt.cancel = &myAtomicBool;       // set it and the loader throws LoadCancelled
//     opt.readFile = [](const std::string& rel) { return myArchive.read(rel); };
#include <atomic>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/Error.h"

namespace rtgi {

// Thrown when LoadOptions::cancel is set during a load; nothing is half-built.
class LoadCancelled : public Error {
public:
    explicit LoadCancelled(const std::string& name) : Error(name, "loading cancelled") {}
};

// Reads a file named relative to the model (as the model writes it); nothing when it is
// not there. The file-based factory resolves names case-insensitively.
using CompanionReader = std::function<std::optional<std::vector<std::byte>>(const std::string& name)>;

struct LoadOptions {
    std::atomic<float>* progress = nullptr;
    const std::atomic<bool>* cancel = nullptr;
    CompanionReader readFile;  // empty: companions are reported missing
    // For tests of the OBJ loader's parallel parse (detail/ObjChunks.h): cut the text into
    // chunks of about this many bytes and take the chunked path whatever the file's size
    // and the thread count. 0: the loader decides (chunks for files above 1 MiB when
    // parallelThreads() > 1, else the serial parse). The result is the same either way.
    std::size_t objChunkBytes = 0;

    void report(float fraction) const {
        if (progress) progress->store(fraction, std::memory_order_relaxed);
    }
    void checkCancel(const std::string& name) const {
        if (cancel && cancel->load(std::memory_order_relaxed)) throw LoadCancelled(name);
    }
};

} // namespace rtgi
