#include "reference/ReferenceCache.h"

#include <atomic>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <system_error>

#include <unistd.h>

#include "core/Error.h"
#include "core/Log.h"

namespace rtgi::reference {
namespace {

// Bump when the integrator's output for the same inputs changes (sampler, offsets,
// stopping rule): old cache files then simply stop matching.
constexpr std::uint32_t kAlgorithmVersion = 1;
constexpr std::uint32_t kFormatVersion = 1;
constexpr char kMagic[8] = {'R', 'T', 'G', 'I', 'R', 'E', 'F', '1'};
constexpr std::size_t kHeaderBytes = 8 + 4 * 4 + 16 + 8 + 8 + 8;

constexpr std::size_t kBytesPerPixel = 4 + 4 + 2;

// The size of a cache file of width x height pixels; nothing when it would not fit in a
// size_t (a caller's width and height, or a corrupt header's, must not wrap it around).
std::optional<std::size_t> fileBytes(std::size_t width, std::size_t height) {
    const std::size_t room = (std::numeric_limits<std::size_t>::max() - kHeaderBytes - 16) / kBytesPerPixel;
    if (width && height > room / width) return std::nullopt;
    return kHeaderBytes + width * height * kBytesPerPixel + 16;
}

// Why `size` bytes cannot be a cache file of width x height pixels; empty when they can.
std::string sizeMismatch(std::uintmax_t size, std::size_t width, std::size_t height) {
    const std::optional<std::size_t> expected = fileBytes(width, height);
    if (expected && size == *expected) return {};
    return "size " + std::to_string(size) + " bytes, expected " +
           (expected ? std::to_string(*expected) : "more than fits in memory");
}

bool rejectCache(const std::string& name, const std::string& why) {
    logWarning("reference cache: ignoring " + name + ": " + why + " (recomputing)");
    return false;
}

// Appends by resize + memcpy (GCC 12 warns falsely on vector::insert of raw ranges).
void putBytes(std::vector<unsigned char>& b, const void* data, std::size_t size) {
    const std::size_t at = b.size();
    b.resize(at + size);
    if (size) std::memcpy(b.data() + at, data, size);
}
template <typename T>
void put(std::vector<unsigned char>& b, const T& v) {
    putBytes(b, &v, sizeof v);
}
template <typename T>
T get(const unsigned char*& p) {
    T v;
    std::memcpy(&v, p, sizeof v);
    p += sizeof v;
    return v;
}

// Fills `v` from p on; an empty array (a 0 x 0 image) copies nothing: its data() may be
// null, which memcpy must not be given even for 0 bytes.
template <typename T>
void getArray(const unsigned char*& p, std::vector<T>& v) {
    if (!v.empty()) std::memcpy(v.data(), p, v.size() * sizeof(T));
    p += v.size() * sizeof(T);
}

Hash128 checksum(const unsigned char* data, std::size_t size) {
    Hasher h;
    h.bytes(data, size);
    return h.finish();
}

} // namespace

Hash128 referenceCacheKey(const ReferenceScene& scene, const GBufferSamples& g, const ReferenceOptions& o) {
    Hasher h;
    h.value(kAlgorithmVersion);
    const Hash128 geometry = scene.geometryHash();
    h.value(geometry.lo);
    h.value(geometry.hi);
    h.value(std::int32_t(g.width));
    h.value(std::int32_t(g.height));
    h.bytes(g.position.data(), g.position.size() * sizeof(glm::vec3));
    h.bytes(g.normal.data(), g.normal.size() * sizeof(glm::vec3));
    h.bytes(g.covered.data(), g.covered.size());
    h.value(o.radius);
    h.value(std::int32_t(o.minRays));
    h.value(std::int32_t(o.maxRays));
    h.value(o.targetStdError);
    h.value(o.originOffset);
    h.value(o.seed);
    return h.finish();
}

std::filesystem::path referenceCachePath(const std::filesystem::path& cacheDir, const Hash128& key) {
    return cacheDir / ("ao-" + key.hex() + ".rtgiref");
}

bool loadReferenceCache(const std::filesystem::path& file, const Hash128& key, int width, int height, ReferenceResult& out) {
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) return false;
    if (width < 0 || height < 0) return false;
    const auto reject = [&](const std::string& why) { return rejectCache(file.string(), why); };
    const std::uintmax_t size = std::filesystem::file_size(file, ec);
    if (ec) return reject("cannot stat: " + ec.message());
    // The size is known from width x height: a file of any other size is not read at all.
    if (auto why = sizeMismatch(size, std::size_t(width), std::size_t(height)); !why.empty()) return reject(why);
    std::ifstream in(file, std::ios::binary);
    std::vector<unsigned char> bytes(static_cast<std::size_t>(size));
    if (!in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(size))) return reject("read failed");
    return parseReferenceCache(bytes, file.string(), key, width, height, out);
}

bool parseReferenceCache(std::span<const unsigned char> bytes, const std::string& name, const Hash128& key, int width,
                         int height, ReferenceResult& out) {
    const auto reject = [&](const std::string& why) { return rejectCache(name, why); };
    if (width < 0 || height < 0) return reject("negative image size " + std::to_string(width) + "x" + std::to_string(height));
    if (auto why = sizeMismatch(bytes.size(), std::size_t(width), std::size_t(height)); !why.empty()) return reject(why);
    const std::size_t n = std::size_t(width) * std::size_t(height);

    const unsigned char* p = bytes.data();
    if (std::memcmp(p, kMagic, 8) != 0) return reject("not a reference cache file");
    p += 8;
    if (get<std::uint32_t>(p) != kFormatVersion) return reject("other format version");
    const auto w = get<std::uint32_t>(p), h = get<std::uint32_t>(p);
    get<std::uint32_t>(p);
    if (w != std::uint32_t(width) || h != std::uint32_t(height)) return reject("other image size");
    Hash128 stored;
    stored.lo = get<std::uint64_t>(p);
    stored.hi = get<std::uint64_t>(p);
    if (!(stored == key)) return reject("key mismatch");
    const std::size_t payload = bytes.size() - 16;
    const unsigned char* tail = bytes.data() + payload;
    Hash128 sum;
    sum.lo = get<std::uint64_t>(tail);
    sum.hi = get<std::uint64_t>(tail);
    if (!(sum == checksum(bytes.data(), payload))) return reject("checksum mismatch (truncated or corrupt)");

    ReferenceResult r;
    r.width = width;
    r.height = height;
    r.key = key;
    r.totalRays = get<std::uint64_t>(p);
    r.seconds = get<double>(p);
    r.invalidPixels = std::size_t(get<std::uint64_t>(p));
    r.ao.resize(n);
    r.stdError.resize(n);
    r.rays.resize(n);
    getArray(p, r.ao);
    getArray(p, r.stdError);
    getArray(p, r.rays);
    for (std::size_t i = 0; i < n; ++i)
        if (!(r.ao[i] >= 0.0f && r.ao[i] <= 1.0f) || !(r.stdError[i] >= 0.0f && r.stdError[i] <= 1.0f))
            return reject("value out of range at pixel " + std::to_string(i));
    r.status = ReferenceStatus::Complete;
    r.fromCache = true;
    out = std::move(r);
    return true;
}

void storeReferenceCache(const std::filesystem::path& file, const ReferenceResult& r) {
    const std::size_t n = std::size_t(r.width) * std::size_t(r.height);
    if (r.ao.size() != n || r.stdError.size() != n || r.rays.size() != n) throw Error(file.string(), "result arrays do not match its size");
    if (r.status != ReferenceStatus::Complete) throw Error(file.string(), "refusing to cache an incomplete result");
    std::vector<unsigned char> b;
    b.reserve(kHeaderBytes + n * kBytesPerPixel + 16);
    putBytes(b, kMagic, 8);
    put(b, kFormatVersion);
    put(b, std::uint32_t(r.width));
    put(b, std::uint32_t(r.height));
    put(b, std::uint32_t(0));
    put(b, r.key.lo);
    put(b, r.key.hi);
    put(b, r.totalRays);
    put(b, r.seconds);
    put(b, std::uint64_t(r.invalidPixels));
    putBytes(b, r.ao.data(), 4 * n);
    putBytes(b, r.stdError.data(), 4 * n);
    putBytes(b, r.rays.data(), 2 * n);
    const Hash128 sum = checksum(b.data(), b.size());
    put(b, sum.lo);
    put(b, sum.hi);

    std::error_code ec;
    if (file.has_parent_path()) {
        std::filesystem::create_directories(file.parent_path(), ec);
        if (ec) throw Error(file.parent_path().string(), "cannot create cache directory: " + ec.message());
    }
    // A unique temporary name in the same directory (rename is atomic only within one
    // filesystem); pid + counter keep concurrent writers, in or across processes, apart.
    static std::atomic<unsigned> counter{0};
    std::filesystem::path tmp = file;
    tmp += ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter.fetch_add(1));
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
        out.close();
        if (!out) {
            std::filesystem::remove(tmp, ec);
            throw Error(tmp.string(), "cannot write cache file");
        }
    }
    std::filesystem::rename(tmp, file, ec);
    if (ec) {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw Error(file.string(), "cannot rename cache file into place: " + ec.message());
    }
}

} // namespace rtgi::reference
