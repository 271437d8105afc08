#pragma once
// The model formats the engine reads: one enum, one table row per format (ModelFormat.cpp).
// Everything that names, detects or reads a format asks this table, so a new format is its
// reader plus one row.
//
//     const rtgi::ModelFormatInfo& f = rtgi::formatInfo(rtgi::ModelFormat::Ply);
//     f.name;                                        // "ply", as --info and summary() print it
//     f.holds & rtgi::kHoldsMaterials;               // 0: a PLY keeps no materials
//     auto g = rtgi::formatForExtension("a.STL");    // ModelFormat::Stl (case-insensitive)
//     std::string all = rtgi::formatLabels();        // "3DS, OBJ, MD2, OFF, PLY, STL, OM"
//
// Loading goes through ModelFactory.h (loadModel, loadModelFromMemory), which picks the row
// by content and extension; the writers of rtgi-convert (model/export/ModelExport.h) are
// keyed by the same enum.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>

namespace rtgi {

class C3DModel;
struct LoadOptions;

// One value per row of the table; Count is the table's size, not a format.
enum class ModelFormat : std::uint8_t { ThreeDS, Obj, Md2, Off, Ply, Stl, Om, Count };
constexpr std::size_t kModelFormatCount = static_cast<std::size_t>(ModelFormat::Count);

// What a format's files can hold besides triangles (bits of ModelFormatInfo::holds).
enum : unsigned {
    kHoldsNormals = 1u << 0,     // per-vertex normals
    kHoldsTexCoords = 1u << 1,   // per-vertex texture coordinates
    kHoldsMaterials = 1u << 2,   // named materials with colours
    kHoldsTextures = 1u << 3,    // texture references from materials
    kHoldsMeshes = 1u << 4,      // several named meshes (else everything is one mesh)
    kHoldsCameras = 1u << 5,
    kHoldsLights = 1u << 6,
    kHoldsFrames = 1u << 7,      // animation keyframes
};

// Readers. A format reads from memory (companions through LoadOptions::readFile) or, where
// its library reads only files, from a path; a row fills one of the two.
using ReadFromMemory = C3DModel (*)(std::span<const std::byte> data, const std::string& name, const LoadOptions&);
using ReadFromFile = C3DModel (*)(const std::filesystem::path& path, const LoadOptions&);

struct ModelFormatInfo {
    ModelFormat format;
    const char* name;       // lower case: C3DModel::summary, rtgi-convert --info
    const char* label;      // upper case, for help text and messages
    const char* extension;  // with the dot, lower case; matched case-insensitively
    unsigned holds;         // kHolds* bits
    bool zUp;               // authored Z-up (3DS, Quake's MD2, STL), else Y-up
    // True when the first bytes identify the format whatever the file's name; nullptr:
    // by extension only.
    bool (*sniff)(std::span<const std::byte> head);
    ReadFromMemory fromMemory;
    ReadFromFile fromFile;
};

// The table, in enum order.
std::span<const ModelFormatInfo> modelFormats();
const ModelFormatInfo& formatInfo(ModelFormat f);
const char* toString(ModelFormat f);
// By the extension of `path`, case-insensitively; nothing for an extension no row has.
std::optional<ModelFormat> formatForExtension(const std::filesystem::path& path);
// By the extension of `name` for a format read from files (fromFile: its reader checks its
// own header), else by content first (a row's sniff), then by the extension.
std::optional<ModelFormat> detectFormat(std::span<const std::byte> head, const std::string& name);
// The labels of every row, joined: "3DS, OBJ, MD2, OFF, PLY, STL, OM".
std::string formatLabels(const char* separator = ", ");

} // namespace rtgi
