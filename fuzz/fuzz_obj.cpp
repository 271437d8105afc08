// libFuzzer harness for the OBJ parser (CObjModel through its format row), serial and
// chunked (detail/ObjChunks.h).
// The input is an OBJ, optionally followed by a NUL and the MTL library every mtllib line
// reads, so both parsers are reached. Each input is parsed twice: serially, and on the
// chunked parallel path forced by LoadOptions::objChunkBytes with chunks of 1 to 64 bytes
// (taken from the input's size, so a replay cuts the same chunks). Chunks end at line ends,
// so even the smallest seed has joins between most of its lines: polygons whose corners lie
// in earlier chunks, groups, materials and smoothing runs that carry across a join. Both
// parses must agree: the same rtgi::Error message, or the same vertices and mesh indices,
// bit for bit, with the same meshes, materials and summary.
#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <optional>

#include "FuzzSupport.h"
#include "model/C3DModel.h"
#include "model/LoadOptions.h"
#include "model/ModelFormat.h"

namespace {

struct Parse {
    std::optional<rtgi::C3DModel> model;
    std::string error;
};

Parse parse(std::span<const std::byte> obj, std::span<const std::byte> mtl, std::size_t chunkBytes) {
    rtgi::LoadOptions opt;
    opt.objChunkBytes = chunkBytes;
    opt.readFile = [mtl](const std::string&) -> std::optional<std::vector<std::byte>> {
        return std::vector<std::byte>(mtl.begin(), mtl.end());
    };
    Parse p;
    try {
        p.model.emplace(rtgi::formatInfo(rtgi::ModelFormat::Obj).fromMemory(obj, "fuzz.obj", opt));
    } catch (const rtgi::Error& e) {
        p.error = e.what();
    }
    return p;
}

template <class T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void checkSame(const rtgi::C3DModel& s, const rtgi::C3DModel& c) {
    using rtgi::fuzz::check;
    check(sameBytes(s.vertices, c.vertices), "chunked parse: vertices differ from the serial parse");
    check(s.meshes.size() == c.meshes.size(), "chunked parse: mesh count differs from the serial parse");
    for (std::size_t i = 0; i < s.meshes.size(); ++i) {
        check(s.meshes[i].name == c.meshes[i].name && s.meshes[i].material == c.meshes[i].material,
              "chunked parse: mesh " + std::to_string(i) + " name or material differs");
        check(s.meshes[i].indices == c.meshes[i].indices, "chunked parse: mesh " + std::to_string(i) + " indices differ");
    }
    check(s.materials.size() == c.materials.size() && s.textures.size() == c.textures.size(),
          "chunked parse: materials or textures differ");
    check(s.summary() == c.summary(), "chunked parse: summary differs: " + s.summary() + " / " + c.summary());
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    // One thread: the chunked path runs its passes serially, so a finding does not depend
    // on scheduling and one core fuzzes (ThreadSanitizer covers the threads).
    setenv("RTGI_THREADS", "1", 0);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    rtgi::fuzz::quietLog();
    const auto bytes = rtgi::fuzz::bytes(data, size);
    const std::byte* nul = std::find(bytes.data(), bytes.data() + size, std::byte{0});
    const std::size_t cut = std::size_t(nul - bytes.data());
    const auto obj = bytes.first(cut);
    const auto mtl = cut < size ? bytes.subspan(cut + 1) : std::span<const std::byte>{};

    const Parse serial = parse(obj, mtl, 0);
    const Parse chunked = parse(obj, mtl, 1 + size % 64);
    if (!serial.model) {
        rtgi::fuzz::check(!chunked.model, "the chunked parse accepts what the serial parse rejects: " + serial.error);
        rtgi::fuzz::check(serial.error == chunked.error,
                          "errors differ: serial '" + serial.error + "', chunked '" + chunked.error + "'");
        return 0;
    }
    rtgi::fuzz::check(chunked.model.has_value(), "the chunked parse rejects what the serial parse accepts: " + chunked.error);
    rtgi::fuzz::validated(*serial.model);
    checkSame(*serial.model, *chunked.model);
    return 0;
}
