#pragma once
// The MTL material library of OBJ files.
//
//     auto mats = rtgi::parseMtl(text, "scene.mtl");
//     mats[0].material.diffuse;                          // Kd
//     mats[0].textureNames[int(rtgi::TextureRole::Bump)];   // map_bump / bump, as written
//
// Understood: newmtl, Ka, Kd, Ks, Ns, d, Tr (transparency = 1 - d; d wins when both are
// given, since exporters disagree on Tr), illum, map_Kd, map_Ka, map_Ks, map_bump, bump,
// map_d. Texture options (-bm 0.5, -s 1 1 1, -clamp on, ...) are skipped; the rest of the
// line is the file name, spaces included. Unknown statements are ignored; a malformed
// number is an error naming the line.
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "model/C3DModel.h"

namespace rtgi {

struct MtlMaterial {
    Material material;  // textures[] left at -1; see textureNames
    std::array<std::string, kTextureRoleCount> textureNames;
};

std::vector<MtlMaterial> parseMtl(std::string_view text, const std::string& name);

} // namespace rtgi
