#pragma once
// What `rtgi-convert --info` prints: a human summary or one JSON object.
#include <string>

#include "model/C3DModel.h"

namespace rtgi::convert {

std::string infoText(const C3DModel& m);
// {"format", "meshes", "triangles", "vertices", "materials", "frames", "animations":
//  [{"name","first","count"}], "bounds": {"min":[x,y,z], "max":[x,y,z]}}
std::string infoJson(const C3DModel& m);

} // namespace rtgi::convert
