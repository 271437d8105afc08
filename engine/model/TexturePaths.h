#pragma once
// Finding a file a model names (texture, MTL library) next to the model.
//
//     auto p = rtgi::resolveRelative(modelDir, "TEXTURES\\Wall.JPG");   // empty if absent
//
// Names are relative to the model's folder; backslashes count as separators (Windows
// exporters). When the exact name is not there, each path part is matched ignoring ASCII
// case (Sponza's MTL writes SP_LUK.JPG for sp_luk.JPG); then the bare file name is tried
// in the model's folder, since exporters often keep a path from the author's disk.
#include <filesystem>
#include <string>

namespace rtgi {

std::filesystem::path resolveRelative(const std::filesystem::path& baseDir, const std::string& name);

class C3DModel;
// Fills textures[i].path for every texture found; logs a warning for each that is not.
void resolveTexturePaths(C3DModel& model, const std::filesystem::path& baseDir);

} // namespace rtgi
