#pragma once
// Writing a C3DModel to other formats (reading is ModelFactory.h's loadModel).
//
//     rtgi::C3DModel m = rtgi::loadModel("in.ply");
//     auto target = rtgi::outputTargetFor("out/a.stl");             // {ModelFormat::Stl}
//     for (auto& what : rtgi::droppedBy(m, *target)) warn(what);
//     rtgi::AtomicOutput out;                                        // AtomicOutput.h
//     rtgi::ObjTextures tex = rtgi::planObjTextures(m, "out/", false);
//     rtgi::writeMtl(m, tex, out.add("out/a.mtl"));
//     rtgi::writeObj(m, "a.mtl", out.add("out/a.obj"));
//     out.commit();
//
// OBJ + MTL is our own writer: one v/vt/vn per model vertex (vt omitted when no vertex has
// a texture coordinate), each mesh an `o NAME` + `usemtl MATERIAL` group, floats in the
// shortest form that reads back bit-identical (std::to_chars). Materials keep Ka, Kd, Ks,
// Ns, d, illum and their map_Kd, map_Ka, map_Ks, map_bump, map_d references.
// PLY, OFF and STL are our own writers too (MeshWriters.cpp), straight from the arrays:
// all meshes as one, vertex normals and texture coordinates where the format holds them.
// OM goes through OpenMesh IO (one TriMesh). What each format can hold is its row's
// `holds` in the format registry (ModelFormat.h); droppedBy reads it.
// JSON is a scene for rtgi-demo (SceneWriter.h): the geometry as OBJ + MTL beside it,
// the first camera as the start pose and the lights as point lights.
#include <atomic>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "model/C3DModel.h"
#include "model/ModelFormat.h"

namespace rtgi {

// What rtgi-convert writes, chosen by the output's extension: a model file in a format
// written here, or (.json) a scene for rtgi-demo whose geometry goes beside it as OBJ + MTL.
struct OutputTarget {
    ModelFormat format = ModelFormat::Obj;  // the file's format; OBJ for a scene's geometry
    bool scene = false;
    bool operator==(const OutputTarget&) const = default;
};
// By extension, case-insensitively; nothing for an extension we cannot write.
std::optional<OutputTarget> outputTargetFor(const std::filesystem::path& path);
// "json" for a scene, else the format's name.
std::string toString(const OutputTarget& t);
// Whether a writer here writes `f`: OBJ (writeObj), and each format writeMeshFile knows.
bool writes(ModelFormat f);
// The labels of the formats written, joined: "OBJ, OFF, PLY, STL, OM" (registry order).
std::string writtenLabels(const char* separator = ", ");

// What `target` cannot hold of `m`, one human line each ("3 materials (brick, glass,
// wood)", "texture coordinates", ...). Empty: nothing is lost.
std::vector<std::string> droppedBy(const C3DModel& m, const OutputTarget& target);

// How each texture of a model is named in the MTL, and which files to copy where.
struct ObjTextures {
    std::vector<std::string> reference;  // per C3DModel::textures entry, as the MTL names it
    struct Copy { std::filesystem::path from, to; };
    std::vector<Copy> copies;            // with copyTextures: files to place beside the output
    std::vector<std::string> notFound;   // textures never found on disk: kept as named
};
// Found textures are referenced relative to outputDir (or, with copyTextures, by file name
// after being copied into outputDir; two different files with one name get _2, _3...).
ObjTextures planObjTextures(const C3DModel& m, const std::filesystem::path& outputDir, bool copyTextures);

// The writers write `path` as given (callers pass AtomicOutput temporaries). Progress is
// stored as 0..1 while writing. Throws rtgi::Error on an I/O error.
void writeMtl(const C3DModel& m, const ObjTextures& textures, const std::filesystem::path& path);
// `mtlName` is the mtllib line's file name; empty writes no mtllib.
void writeObj(const C3DModel& m, const std::string& mtlName, const std::filesystem::path& path,
              std::atomic<float>* progress = nullptr);
// PLY, OFF, STL ourselves, OM through writeOpenMesh (one table row each, MeshWriters.cpp). `binary`: PLY and STL binary (PLY
// binary_little_endian; STL with facet normals); OFF is always text, OM always binary.
//   PLY  vertex x y z nx ny nz [s t] (float; s t when any vertex has a texture
//        coordinate), face list uchar int vertex_indices
//   OFF  NOFF or STNOFF: "x y z nx ny nz [s t]" lines, then "3 a b c"
//   STL  one facet a triangle, unit normal from its corners (0 0 0 when degenerate)
// Floats in text are the shortest form that reads back bit-identical. A triangle with a
// repeated corner is written on copies of its vertices (PLY, OFF), as OpenMesh's readers
// drop a face with a repeated vertex.
void writeMeshFile(const C3DModel& m, ModelFormat format, bool binary, const std::filesystem::path& path,
                   std::atomic<float>* progress = nullptr);
// Through OpenMesh IO (one TriMesh): used for OM, and by tests as the reference for the
// others. `binary`: PLY, STL and OFF binary (OM always). The extension of `path` picks
// OpenMesh's writer, so it must be the format's own.
void writeOpenMesh(const C3DModel& m, ModelFormat format, bool binary, const std::filesystem::path& path);

// Test hook: RTGI_CONVERT_SLOW_WRITE=1 makes writeObj write in small chunks with a pause
// after each, so a test can kill the process mid-write.
bool slowWriteRequested();

} // namespace rtgi
