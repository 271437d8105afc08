#pragma once
// C3dsModel: 3D Studio .3ds files (thesis 4.2.2), parsed from memory.
//
//     rtgi::C3dsModel m(bytes, "sibenik.3DS");     // a C3DModel; 80,479 triangles
//
// Read: objects (0x4000) with their triangle meshes (vertices, faces, face materials,
// UVs, smoothing groups), materials (0xAFFF: name, ambient/diffuse/specular colours,
// shininess, transparency, two-sided, diffuse/specular/opacity/bump maps), cameras and
// lights. One C3DModel mesh per (object, material). Normals come from the smoothing
// groups (Normals.h); faces without one are flat.
// Vertices in a 3DS file are already in world space, so the local matrix (0x4160) is
// validated but not applied; the keyframer (0xB000) is skipped, which also keeps its
// unchecked key counts and parent links (cycles) out of reach.
//
// Parsing is iterative with a depth cap of 16. Every chunk must fit its parent, every
// count must fit the bytes left in its chunk, face indices must be below the vertex
// count, strings must end inside their chunk, coordinates must be finite (NaN and Inf are
// rejected). Any violation throws rtgi::Error("file: byte N: what").
#include <cstddef>
#include <span>
#include <string>

#include "model/C3DModel.h"
#include "model/LoadOptions.h"

namespace rtgi {

class C3dsModel : public C3DModel {
public:
    C3dsModel(std::span<const std::byte> data, const std::string& name,
              const LoadOptions& options = {});
};

} // namespace rtgi
