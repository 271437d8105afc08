#pragma once
// Loading a model by file name or from memory, in any format of the registry
// (ModelFormat.h: 3DS, OBJ, MD2, OFF, PLY, STL, OM).
//
//     rtgi::C3DModel m = rtgi::loadModel("scenes/sibenik-3ds/sibenik.3DS");
//     rtgi::C3DModel p = rtgi::loadModel("out/bunny.ply");
//     rtgi::C3DModel n = rtgi::loadModelFromMemory(bytes, "test.obj");   // fuzzers, tests
//
// The format comes from the first bytes (0x4D4D for 3DS, "IDP2" for MD2) and otherwise
// from the extension; anything else is an rtgi::Error "unsupported format". From a file,
// companion files (MTL) and textures resolve relative to the model's folder,
// case-insensitively where the exact case is absent (TexturePaths.h). Formats whose
// library reads only files (OFF, PLY, STL, OM through OpenMesh) cannot be loaded from
// memory. Every model returned has passed C3DModel::validate().
#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "model/C3DModel.h"
#include "model/LoadOptions.h"
#include "model/ModelFormat.h"

namespace rtgi {

C3DModel loadModel(const std::filesystem::path& path, LoadOptions options = {});
C3DModel loadModelFromMemory(std::span<const std::byte> data, const std::string& name,
                             const LoadOptions& options = {});

// The whole file in one read; rtgi::Error when it cannot be read.
std::vector<std::byte> readFileBytes(const std::filesystem::path& path);

} // namespace rtgi
