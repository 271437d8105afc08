#pragma once
// The largest inputs the loaders accept, in one place. A file is bytes someone else wrote:
// a header may declare billions of elements or a texture of 65,536 x 65,536 pixels in a
// few bytes. Each loader checks what a file declares against these limits, and against
// what the file's own size can hold, before it allocates, so a hostile or broken file
// costs an rtgi::Error naming the file and the place (a texture: the fallback checker and
// a warning naming the file and the size), never gigabytes of memory or minutes of work.
//
//     if (count > limits::kMd2MaxTriangles) fail(at, "triangle count ...");
//
// Where a format stores elements at a fixed or minimum size, the file size is the real
// bound and these limits only catch what is absurd even for a big file.
#include <cstddef>
#include <cstdint>

namespace rtgi::limits {

// MD2: Quake II's own limits (qfiles.h: MAX_TRIANGLES, MAX_VERTS, MAX_MD2SKINS) with room
// for the frame count, which community tools raised from 512. A model beyond them was
// never written by an MD2 exporter; refusing keeps a header's counts from sizing buffers.
inline constexpr std::int32_t kMd2MaxTriangles = 4096;
inline constexpr std::int32_t kMd2MaxVertices = 2048;
inline constexpr std::int32_t kMd2MaxFrames = 1024;
inline constexpr std::int32_t kMd2MaxSkins = 32;
// Texture coordinates are indexed per triangle corner, so more than 8 per vertex is room
// enough; GL commands are checked against their section, this only bounds the count.
inline constexpr std::int32_t kMd2MaxTexcoords = 8 * kMd2MaxVertices;
inline constexpr std::int32_t kMd2MaxGlCommands = 1 << 24;

// 3DS: counts are 16-bit and every chunk must fit its parent, so the file size bounds
// all arrays; only the nesting depth needs a limit (a chain of empty chunks).
inline constexpr int k3dsMaxChunkDepth = 16;

// OBJ declares no counts: its arrays grow with the text it has, so memory follows the
// file size. Element counts stay below 2^31 so an index always fits a 32-bit index buffer.
inline constexpr std::size_t kObjMaxElements = std::size_t(1) << 31;

// Polygons (OBJ faces) are ear-clipped, which is quadratic or worse in the corner count;
// above this many corners a face is fanned from its first corner (linear), so a face of a
// million corners loads in well under a second. No exporter writes such faces.
inline constexpr std::size_t kEarClipMaxCorners = 4096;

// Textures: 16,384 is the largest texture side of every device we target (llvmpipe
// included); a larger side cannot be uploaded anyway. At most 4 channels are read (RGBA), so the
// decode buffers stay below 16,384^2 x 8 bytes whatever channel count a header declares.
inline constexpr int kMaxTextureSide = 16384;
inline constexpr int kMaxTextureChannels = 64;

} // namespace rtgi::limits
