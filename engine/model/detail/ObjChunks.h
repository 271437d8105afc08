#pragma once
// The OBJ parse on several threads (core/ParallelFor.h). The text is cut at line ends
// into chunks and read in three parallel passes, with a short serial step after each of
// the first two; the result is exactly the arrays the serial parse fills: same elements,
// same order, same slots.
//   1. count: what each chunk's lines add (detail/ObjLine.h, countObjLine); the counts
//      before a chunk say where its elements go, and how many of each kind are defined
//      before its first line.
//   2. read: each chunk parses its lines (parseObjLine, as the serial parser reads them)
//      straight into its place. Indices are checked and resolved against the count
//      defined before their line, as in the serial parse. Polygons whose corners are all
//      the chunk's own are triangulated here; the others wait for step 3.
//   The join, in file order: faces before a chunk's first o/g, usemtl or s carry on the
//   group, material or smoothing group in force where the previous chunk ended; a mesh
//   slot is made at the first face of its (group, material), as in the serial parse.
//   3. finish: slots and smoothing groups as joined, waiting polygons triangulated.
// It is a fast path for well-formed files: on anything it does not take on (a malformed
// line, an index out of range, a limit reached) it gives up and returns false, and the
// caller parses serially, which reports the error, with its line number, as it always has.
// Cancellation (LoadCancelled) is thrown as usual; progress goes 0 .. 0.7 in step 2.
//
//     detail::ObjArrays a{pos, nrm, uv, cv, ct, cn, triSlot, triGroup, slots, mtllibs, missing};
//     if (auto bytes = detail::objChunkBytes(text.size(), opt))
//         parsed = detail::parseObjChunked(text, name, opt, bytes, a);
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "model/LoadOptions.h"

namespace rtgi::detail {

// A mesh of the result: the faces of one (group or object name, material).
struct ObjSlot {
    std::string group;
    std::string material;  // empty: no usemtl
    std::size_t triangles = 0;
};

// The parse's output (the serial parser's arrays): per triangle corner cv/ct/cn index
// pos/uv/nrm (kObjNone: no uv or normal), per triangle its slot and smoothing group.
struct ObjArrays {
    std::vector<glm::vec3>& pos;
    std::vector<glm::vec3>& nrm;
    std::vector<glm::vec2>& uv;
    std::vector<std::uint32_t>&cv, &ct, &cn, &triSlot, &triGroup;
    std::vector<ObjSlot>& slots;
    std::vector<std::string>& mtllibs;
    bool& anyMissingNormal;
};

// The chunk size for a text of `size` bytes; 0 to parse serially (small files, one
// thread). LoadOptions::objChunkBytes overrides it.
std::size_t objChunkBytes(std::size_t size, const LoadOptions& opt);

// Parses `text` in chunks of about `chunkBytes` into `out`, whose arrays it resizes and
// overwrites (what they held before does not matter); false when it gave up, leaving
// `out` for the serial parser to clear.
bool parseObjChunked(std::string_view text, const std::string& name, const LoadOptions& opt,
                     std::size_t chunkBytes, ObjArrays& out);

} // namespace rtgi::detail
