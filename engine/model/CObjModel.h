#pragma once
// CObjModel: Wavefront OBJ (thesis 4.2.2), parsed from memory.
//
//     rtgi::LoadOptions opt;
//     opt.readFile = ...;   // how to read "mtllib" files; see ModelFactory for the file version
//     rtgi::CObjModel m(bytes, "sponza.obj", opt);   // a C3DModel
//
// Understood: v (extra values such as vertex colours are ignored), vt, vn, f with
// positive and negative indices in all four corner forms, o, g, s, usemtl, mtllib.
// Polygons are triangulated by ear clipping in their best-fit plane; points (p, and f
// with one corner) and lines (l, and f with two) are dropped, as assimp counts them.
// Faces are grouped into one mesh per (group or object name, material). Corners without
// a normal get one from Normals.h using the `s` groups (no `s`, or `s off`: flat).
// Text may be UTF-8 (with or without BOM) or UTF-16 with BOM, with LF or CRLF ends and
// no final newline. Files above 1 MiB are parsed on several threads (detail/ObjChunks.h;
// RTGI_THREADS=1 for one), with the serial parse's result, bit for bit, and its errors.
//
// Errors (rtgi::Error, "file: line N: what"): an empty file, a malformed number, an index of 0 or out of
// range (indices must refer to vertices defined above, as the format says), NaN or Inf
// coordinates (rejected, not sanitised: a broken file should say so), more than 2^31
// elements. A usemtl naming an unknown material and a missing mtllib are warnings.
#include <cstddef>
#include <span>
#include <string>

#include "model/C3DModel.h"
#include "model/LoadOptions.h"

namespace rtgi {

class CObjModel : public C3DModel {
public:
    CObjModel(std::span<const std::byte> data, const std::string& name,
              const LoadOptions& options = {});
};

} // namespace rtgi
