// libFuzzer harness for the reference AO cache reader (parseReferenceCache, what
// loadReferenceCache does with a file's bytes): any bytes are accepted as a complete,
// in-range result or rejected with a warning, never a crash or an allocation the bytes
// do not pay for. The reader is asked for the width, height and key the bytes' own
// header states, so mutations reach past those checks; each input is read as it is and
// again with its trailing checksum made right, which lets the fuzzer reach the value
// checks behind it.
#include <cstring>
#include <vector>

#include "FuzzSupport.h"
#include "reference/Hash.h"
#include "reference/ReferenceCache.h"

namespace {

using rtgi::reference::Hash128;

// The layout in ReferenceCache.h: magic, version, width, height, reserved, key, then
// total rays, seconds and invalid pixels before the arrays; a 16-byte checksum ends it.
constexpr std::size_t kWidthAt = 12, kHeightAt = 16, kKeyAt = 24, kHeaderBytes = 64, kChecksumBytes = 16;

template <class T>
T field(const std::vector<unsigned char>& b, std::size_t at) {
    T v{};
    if (at + sizeof v <= b.size()) std::memcpy(&v, b.data() + at, sizeof v);
    return v;
}

void read(const std::vector<unsigned char>& b) {
    const int width = int(field<std::uint32_t>(b, kWidthAt));
    const int height = int(field<std::uint32_t>(b, kHeightAt));
    Hash128 key;
    key.lo = field<std::uint64_t>(b, kKeyAt);
    key.hi = field<std::uint64_t>(b, kKeyAt + 8);
    rtgi::reference::ReferenceResult r;
    if (!rtgi::reference::parseReferenceCache(b, "fuzz.rtgiref", key, width, height, r)) return;
    using rtgi::fuzz::check;
    const std::size_t n = std::size_t(width) * std::size_t(height);
    check(r.width == width && r.height == height && r.key == key, "accepted a result of another size or key");
    check(r.ao.size() == n && r.stdError.size() == n && r.rays.size() == n, "accepted arrays of the wrong size");
    check(r.fromCache && r.status == rtgi::reference::ReferenceStatus::Complete, "a cached result not marked complete");
    for (std::size_t i = 0; i < n; ++i)
        check(r.ao[i] >= 0.0f && r.ao[i] <= 1.0f && r.stdError[i] >= 0.0f && r.stdError[i] <= 1.0f,
              "accepted a value out of range at pixel " + std::to_string(i));
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    rtgi::fuzz::quietLog();
    std::vector<unsigned char> b(data, data + size);
    read(b);
    if (b.size() < kHeaderBytes + kChecksumBytes) return 0;
    rtgi::reference::Hasher h;
    const std::size_t payload = b.size() - kChecksumBytes;
    h.bytes(b.data(), payload);
    const Hash128 sum = h.finish();
    std::memcpy(b.data() + payload, &sum.lo, 8);
    std::memcpy(b.data() + payload + 8, &sum.hi, 8);
    read(b);
    return 0;
}
