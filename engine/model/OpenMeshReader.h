#pragma once
// OFF, PLY, STL and OM through OpenMesh IO: the rows of those formats in ModelFormat.cpp.
// Load them through loadModel (ModelFactory.h) like any other model.
//
// One mesh, no material, vertex normals from the file or computed (angle-weighted,
// smooth), texture coordinates when the file has them. The header's counts are checked
// against the file size before OpenMesh sees the file (OpenMesh reserves whatever a
// header asks for). rtgi::Error names the file and, where OpenMesh said why, its reason.
// An empty mesh is an error. OpenMesh reads files only, so these formats have no
// from-memory reader.
#include <filesystem>

#include "model/C3DModel.h"
#include "model/LoadOptions.h"

namespace rtgi {

// The format comes from the extension (.off .ply .stl .om, any case).
C3DModel readOpenMeshFile(const std::filesystem::path& path, const LoadOptions& options = {});

} // namespace rtgi
