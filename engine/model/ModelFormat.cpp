#include "model/ModelFormat.h"

#include <algorithm>
#include <array>
#include <cctype>

#include "model/C3dsModel.h"
#include "model/CMd2Model.h"
#include "model/CObjModel.h"
#include "model/OpenMeshReader.h"

namespace rtgi {
namespace {

template <class Reader>
C3DModel readAs(std::span<const std::byte> data, const std::string& name, const LoadOptions& options) {
    return Reader(data, name, options);
}

bool startsWith(std::span<const std::byte> head, std::initializer_list<std::uint8_t> magic) {
    if (head.size() < magic.size()) return false;
    std::size_t i = 0;
    for (std::uint8_t b : magic)
        if (std::uint8_t(head[i++]) != b) return false;
    return true;
}
bool is3ds(std::span<const std::byte> head) { return startsWith(head, {0x4D, 0x4D}); }  // main chunk id
bool isMd2(std::span<const std::byte> head) { return startsWith(head, {'I', 'D', 'P', '2'}); }

constexpr unsigned kSurface = kHoldsNormals | kHoldsTexCoords;

// One row per ModelFormat value, in its order.
constexpr std::array<ModelFormatInfo, kModelFormatCount> kFormats{{
    {ModelFormat::ThreeDS, "3ds", "3DS", ".3ds",
     kHoldsTexCoords | kHoldsMaterials | kHoldsTextures | kHoldsMeshes | kHoldsCameras | kHoldsLights, true, &is3ds,
     &readAs<C3dsModel>, nullptr},
    {ModelFormat::Obj, "obj", "OBJ", ".obj", kSurface | kHoldsMaterials | kHoldsTextures | kHoldsMeshes, false, nullptr,
     &readAs<CObjModel>, nullptr},
    {ModelFormat::Md2, "md2", "MD2", ".md2", kSurface | kHoldsTextures | kHoldsFrames, true, &isMd2, &readAs<CMd2Model>,
     nullptr},
    {ModelFormat::Off, "off", "OFF", ".off", kSurface, false, nullptr, nullptr, &readOpenMeshFile},
    {ModelFormat::Ply, "ply", "PLY", ".ply", kSurface, false, nullptr, nullptr, &readOpenMeshFile},
    {ModelFormat::Stl, "stl", "STL", ".stl", 0, true, nullptr, nullptr, &readOpenMeshFile},
    {ModelFormat::Om, "om", "OM", ".om", kSurface, false, nullptr, nullptr, &readOpenMeshFile},
}};

constexpr bool rowsInEnumOrder() {
    for (std::size_t i = 0; i < kFormats.size(); ++i)
        if (static_cast<std::size_t>(kFormats[i].format) != i) return false;
    return true;
}
static_assert(rowsInEnumOrder(), "kFormats needs one row per ModelFormat, in enum order");

// Every row has exactly one reader, from memory or from a file: a test checks it
// (ModelFormats.EveryRowHasExactlyOneReader), since a static_assert comparing function
// addresses is not a constant expression under GCC's sanitizers.

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

} // namespace

std::span<const ModelFormatInfo> modelFormats() { return kFormats; }

const ModelFormatInfo& formatInfo(ModelFormat f) { return kFormats.at(static_cast<std::size_t>(f)); }

const char* toString(ModelFormat f) { return f < ModelFormat::Count ? formatInfo(f).name : "unknown"; }

std::optional<ModelFormat> formatForExtension(const std::filesystem::path& path) {
    const std::string e = lower(path.extension().string());
    for (const auto& f : kFormats)
        if (e == f.extension) return f.format;
    return std::nullopt;
}

std::optional<ModelFormat> detectFormat(std::span<const std::byte> head, const std::string& name) {
    const std::optional<ModelFormat> byName = formatForExtension(name);
    // A file-read format's reader checks its own header, and its files may begin with any
    // bytes (a binary STL's 80-byte header is free text, so it can look like a 3DS chunk).
    if (byName && formatInfo(*byName).fromFile) return byName;
    for (const auto& f : kFormats)
        if (f.sniff && f.sniff(head)) return f.format;
    return byName;
}

std::string formatLabels(const char* separator) {
    std::string s;
    for (const auto& f : kFormats) s += (s.empty() ? "" : separator) + std::string(f.label);
    return s;
}

} // namespace rtgi
