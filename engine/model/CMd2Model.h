#pragma once
// CMd2Model: Quake II keyframed models (thesis 4.2.2), parsed from memory.
//
//     rtgi::CMd2Model m(bytes, "faerie.md2");      // a C3DModel; vertices = frame 0
//     m.keyframes->frames.size();                  // every frame, compressed as in the file
//     m.animations;                                // {"stand", 0, 40}, {"run", 40, 6}, ...
//     std::vector<glm::vec3> p, n;
//     rtgi::interpolateMd2(*m.keyframes, 0, 1, 0.25f, p, n);   // CPU reference of the shader
//
// The header is checked against the file: ident "IDP2", version 8, counts within the
// format's limits (4096 triangles, 2048 vertices, 1024 frames, 32 skins), framesize >=
// 40 + 4 * num_xyz, every section inside the file (64-bit sums), skin size > 0. Triangle
// indices must be below num_xyz and num_st, normal indices below 162, GL commands must stay
// inside their section. Skin names are read with strnlen (64 bytes, maybe unterminated).
// Frame scale and translate must be finite. Any violation throws rtgi::Error("file: byte N:
// what"). Texture coordinates are s / skinwidth, t / skinheight (t grows downwards in the
// skin, as image rows do). Triangles are emitted counter-clockwise (MD2 stores them
// clockwise), so the usual GL front face applies.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "model/C3DModel.h"
#include "model/LoadOptions.h"

namespace rtgi {

class CMd2Model : public C3DModel {
public:
    CMd2Model(std::span<const std::byte> data, const std::string& name,
              const LoadOptions& options = {});
};

// Positions and normals of every C3DModel vertex between frames a and b at blend t in
// [0, 1]: p = mix(pa, pb, t), n = normalize(mix(na, nb, t)). Throws rtgi::Error on a frame
// out of range.
void interpolateMd2(const Md2Frames& frames, std::size_t a, std::size_t b, float t,
                    std::vector<glm::vec3>& positions, std::vector<glm::vec3>& normals);

// "stand01" -> "stand": the name of the animation a frame belongs to.
std::string md2AnimationName(const std::string& frameName);

} // namespace rtgi
