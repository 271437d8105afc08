#pragma once
// The clean-up and transformation steps rtgi-convert offers, on a whole C3DModel.
//
//     rtgi::scaleModel(m, 0.01f);
//     rtgi::changeUpAxis(m, rtgi::Axis::Z, rtgi::Axis::Y);  // 3DS (Z-up) to Y-up
//     rtgi::recomputeNormals(m);
//     rtgi::weldVerticesWithin(m, 1e-5f);
//     rtgi::mergeMeshesByMaterial(m);
//     rtgi::C3DModel f = rtgi::md2Frame(m, 10);             // frame 10 decoded on the CPU
#include <cstddef>
#include <optional>

#include "model/C3DModel.h"

namespace rtgi {

enum class Axis { Y, Z };
// The up axis a format's files are authored in (its registry row, ModelFormat.h): Z for
// 3DS, MD2 (Quake) and STL, Y for OBJ, OFF, PLY, OM and a model built in code.
Axis conventionalUp(std::optional<ModelFormat> format);

// Positions times s (s > 0: a negative factor would mirror the model). Keyframes too.
void scaleModel(C3DModel& m, float s);
// A rotation of +-90 degrees about X (never a mirror, so handedness and winding stay):
// Y-up to Z-up maps (x, y, z) -> (x, -z, y); Z-up to Y-up maps (x, y, z) -> (x, z, -y).
// Positions, normals, cameras and lights. A model with keyframes must be decoded to one
// frame first (md2Frame): the packed bytes cannot be rotated.
void changeUpAxis(C3DModel& m, Axis from, Axis to);
// Smooth angle-weighted normals (Normals.h) over all faces that share a position.
void recomputeNormals(C3DModel& m);
// Vertices whose positions, normals and texture coordinates all lie within eps of an
// earlier vertex (per component) take that vertex's values, then bit-identical ones are
// merged by weldVertices (MeshProcessing.h). eps = 0 merges exact duplicates only.
// Returns how many vertices were removed.
std::size_t weldVerticesWithin(C3DModel& m, float eps);
// One mesh per material, named after the first mesh of that material, in order of first
// appearance. Returns how many meshes went away.
std::size_t mergeMeshesByMaterial(C3DModel& m);
// A copy of a keyframed model with positions and normals of frame `frame` decoded
// (interpolateMd2 with t = 0) and no keyframes or animations left. rtgi::Error when the
// frame does not exist.
C3DModel md2Frame(const C3DModel& m, std::size_t frame);

} // namespace rtgi
