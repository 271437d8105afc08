#pragma once
// What one OBJ line says, read alike by the serial parser (CObjModel.cpp) and the chunked
// one (ObjChunks.cpp): one reader means the two cannot drift apart in what they accept,
// and the chunked parse can be held to the serial one bit for bit.
//
//     detail::parseObjLine(p, eol, sink);   // p at the line's first non-blank
//
// The reader calls the sink, in the order the line says it:
//     position(glm::vec3), texcoord(glm::vec2), normal(glm::vec3)
//     beginFace(); per corner resolve(index, ObjAttr) for v, then vt and vn where given,
//         and corner(v, t, n) (kObjNone for an absent vt or vn); endFace()
//     group(name) (o and g; "default" when unnamed), material(name), smooth(group),
//     mtllib(names)
//     fail(what), which must not return (the serial parser throws with the line number).
// Statements the renderer has no use for (vp, l, p, curves, comments) are skipped here.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include <vector>

#include <glm/glm.hpp>

#include "model/LoadLimits.h"
#include "model/detail/Text.h"

namespace rtgi::detail {

constexpr std::uint32_t kObjNone = 0xFFFFFFFFu;
constexpr std::size_t kObjMaxElements = limits::kObjMaxElements;

enum class ObjAttr { Position, Texcoord, Normal };

// The corners of the face being read (position, uv and normal indices; kObjNone where
// absent), kept by a sink from beginFace() to endFace() and reused face after face, so
// reading faces allocates nothing.
struct ObjFace {
    std::vector<std::uint32_t> v, t, n;
    bool missingNormal = false;  // some corner has no normal
    void clear() {
        v.clear();
        t.clear();
        n.clear();
        missingNormal = false;
    }
    void add(std::uint32_t pv, std::uint32_t pt, std::uint32_t pn) {
        missingNormal |= pn == kObjNone;
        v.push_back(pv);
        t.push_back(pt);
        n.push_back(pn);
    }
};

template <class Sink>
float objNumber(const char*& p, const char* e, Sink& s) {
    float f;
    if (!parseFloat(p, e, f)) s.fail("expected a number");
    if (!std::isfinite(f)) s.fail("coordinate is not a finite number");
    return f;
}

template <class Sink>
void parseObjFace(const char* p, const char* e, Sink& s) {
    s.beginFace();
    for (;;) {
        p = skipSpace(p, e);
        if (p == e) break;
        std::int64_t iv = 0, it = 0, in = 0;
        if (!parseInt(p, e, iv)) s.fail("malformed face corner");
        std::uint32_t v = s.resolve(iv, ObjAttr::Position), t = kObjNone, n = kObjNone;
        if (p < e && *p == '/') {
            ++p;
            if (p < e && *p != '/' && !isSpace(*p)) {
                if (!parseInt(p, e, it)) s.fail("malformed texture index");
                t = s.resolve(it, ObjAttr::Texcoord);
            }
            if (p < e && *p == '/') {
                ++p;
                if (p < e && !isSpace(*p)) {
                    if (!parseInt(p, e, in)) s.fail("malformed normal index");
                    n = s.resolve(in, ObjAttr::Normal);
                }
            }
        }
        if (p < e && !isSpace(*p)) s.fail("malformed face corner");
        s.corner(v, t, n);
    }
    s.endFace();
}

// "s off", "s" and "s 0": flat. A group number beyond 32 bits, or negative, still smooths.
template <class Sink>
void parseObjSmooth(std::string_view v, Sink& s) {
    if (v == "off" || v.empty()) return s.smooth(0);
    const char* q = v.data();
    std::int64_t n;
    if (!parseInt(q, v.data() + v.size(), n)) s.fail("expected a smoothing group number or off");
    s.smooth((n < 0 || n > 0xFFFFFFFEll) ? 1u : std::uint32_t(n));
}

template <class Sink>
void parseObjLine(const char* p, const char* e, Sink& s) {
    if (p == e) return;
    const char c = p[0];
    const char c1 = p + 1 < e ? p[1] : ' ';
    if (c == 'v') {
        if (isSpace(c1)) {
            p += 1;
            float x = objNumber(p, e, s), y = objNumber(p, e, s), z = objNumber(p, e, s);
            s.position({x, y, z});
        } else if (c1 == 't' && (p + 2 == e || isSpace(p[2]))) {
            p += 2;
            float u = objNumber(p, e, s);
            float v = skipSpace(p, e) < e ? objNumber(p, e, s) : 0.0f;
            s.texcoord({u, v});
        } else if (c1 == 'n' && (p + 2 == e || isSpace(p[2]))) {
            p += 2;
            float x = objNumber(p, e, s), y = objNumber(p, e, s), z = objNumber(p, e, s);
            s.normal({x, y, z});
        }
        return;  // vp and other v* statements: ignored
    }
    if (c == 'f' && isSpace(c1)) return parseObjFace(p + 1, e, s);
    const char* t = skipToken(p, e);
    std::string_view key(p, std::size_t(t - p));
    if (key == "o" || key == "g") {
        auto n = restOfLine(t, e);
        s.group(n.empty() ? std::string_view("default") : n);
    } else if (key == "usemtl") {
        s.material(restOfLine(t, e));
    } else if (key == "s") {
        parseObjSmooth(restOfLine(t, e), s);
    } else if (key == "mtllib") {
        auto v = restOfLine(t, e);
        if (!v.empty()) s.mtllib(v);
    }
    // l, p, #, and statements we do not render (curves, cstype, ...) are skipped.
}

// What parseObjLine adds for one line, counted without reading numbers or indices: the
// same statements, a face's corners being its blank-separated tokens. Exact for lines
// parseObjLine accepts (for others the parse fails anyway).
struct ObjCounts {
    std::size_t positions = 0, texcoords = 0, normals = 0, triangles = 0;
};

inline void countObjLine(const char* p, const char* e, ObjCounts& n) {
    if (p == e) return;
    const char c = p[0];
    const char c1 = p + 1 < e ? p[1] : ' ';
    if (c == 'v') {
        if (isSpace(c1)) ++n.positions;
        else if (c1 == 't' && (p + 2 == e || isSpace(p[2]))) ++n.texcoords;
        else if (c1 == 'n' && (p + 2 == e || isSpace(p[2]))) ++n.normals;
    } else if (c == 'f' && isSpace(c1)) {
        std::size_t k = 0;
        for (p = skipSpace(p + 1, e); p < e; p = skipSpace(skipToken(p, e), e)) ++k;
        if (k >= 3) n.triangles += k - 2;
    }
}

} // namespace rtgi::detail
