#pragma once
// Loading a model by file name or from memory, choosing the parser by content.
//
//     rtgi::C3DModel m = rtgi::loadModel("scenes/sibenik-3ds/sibenik.3DS");
//     rtgi::C3DModel n = rtgi::loadModelFromMemory(bytes, "test.obj");   // fuzzers, tests
//
// The format comes from the first bytes (0x4D4D for 3DS, "IDP2" for MD2) and otherwise
// from the extension (.obj); anything else is an rtgi::Error "unsupported format". From a
// file, companion files (MTL) and textures resolve relative to the model's folder,
// case-insensitively where the exact case is absent (TexturePaths.h). Every model returned
// has passed C3DModel::validate().
#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "model/C3DModel.h"
#include "model/LoadOptions.h"

namespace rtgi {

enum class ModelFormat { Unknown, ThreeDS, Obj, Md2 };
ModelFormat detectFormat(std::span<const std::byte> head, const std::string& name);
const char* toString(ModelFormat f);

C3DModel loadModel(const std::filesystem::path& path, LoadOptions options = {});
C3DModel loadModelFromMemory(std::span<const std::byte> data, const std::string& name,
                             const LoadOptions& options = {});

// The whole file in one read; rtgi::Error when it cannot be read.
std::vector<std::byte> readFileBytes(const std::filesystem::path& path);

} // namespace rtgi
