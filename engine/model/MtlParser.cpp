#include "model/MtlParser.h"

#include <cmath>
#include <cstring>

#include "core/Error.h"
#include "model/detail/Text.h"

namespace rtgi {

namespace {

using namespace detail;

struct Line {
    const char* p;
    const char* e;
    std::uint64_t number;
    const std::string& file;

    [[noreturn]] void fail(const std::string& what) const { throw Error(whereLine(file, number), what); }
    float number1() {
        float f;
        if (!parseFloat(p, e, f)) fail("expected a number");
        if (!std::isfinite(f)) fail("number is not finite");
        return f;
    }
    glm::vec3 colour() {
        glm::vec3 c;
        c.x = number1();
        // "Kd 0.5" means grey; a spectral or xyz form we do not support reads as grey too.
        const char* q = skipSpace(p, e);
        if (q == e) return glm::vec3(c.x);
        c.y = number1();
        c.z = number1();
        return c;
    }
};

bool keyIs(std::string_view key, const char* k) { return key == k; }

std::string textureName(const char* p, const char* e) {
    // Skip "-option args" pairs. Options with a fixed word argument take one; the
    // numeric ones (-o, -s, -t take up to 3; -mm 2; -bm, -texres 1) take what parses.
    for (;;) {
        p = skipSpace(p, e);
        if (p == e || *p != '-' || p + 1 == e || isSpace(p[1])) break;
        const char* t = skipToken(p, e);
        std::string_view opt(p, std::size_t(t - p));
        p = t;
        int words = (opt == "-blendu" || opt == "-blendv" || opt == "-cc" || opt == "-clamp" ||
                     opt == "-imfchan" || opt == "-type")
                        ? 1 : 0;
        if (words) {
            p = skipToken(skipSpace(p, e), e);
            continue;
        }
        for (int k = 0; k < 3; ++k) {
            const char* q = skipSpace(p, e);
            float f;
            const char* r = q;
            if (r < e && (*r == '-' || *r == '+' || *r == '.' || unsigned(*r - '0') <= 9) &&
                parseFloat(r, e, f)) p = r;
            else break;
        }
    }
    auto s = restOfLine(p, e);
    return std::string(s);
}

} // namespace

std::vector<MtlMaterial> parseMtl(std::string_view text, const std::string& name) {
    std::vector<MtlMaterial> out;
    std::vector<char> hasD;  // per material: d was given, so Tr is ignored
    const char* p = text.data();
    const char* end = p + text.size();
    std::uint64_t lineNo = 0;
    while (p < end) {
        ++lineNo;
        const char* eol = static_cast<const char*>(std::memchr(p, '\n', std::size_t(end - p)));
        if (!eol) eol = end;
        const char* s = skipSpace(p, eol);
        const char* t = skipToken(s, eol);
        std::string_view key(s, std::size_t(t - s));
        Line ln{t, eol, lineNo, name};
        if (key.empty() || key[0] == '#') {
        } else if (keyIs(key, "newmtl")) {
            out.emplace_back();
            hasD.push_back(0);
            out.back().material.name = std::string(restOfLine(t, eol));
        } else if (out.empty()) {
            // Statements before the first newmtl have nothing to apply to; real exporters
            // write none, and ignoring them is what other readers do.
        } else {
            Material& m = out.back().material;
            auto& tex = out.back().textureNames;
            if (keyIs(key, "Ka")) m.ambient = ln.colour();
            else if (keyIs(key, "Kd")) m.diffuse = ln.colour();
            else if (keyIs(key, "Ks")) m.specular = ln.colour();
            else if (keyIs(key, "Ns")) m.shininess = ln.number1();
            else if (keyIs(key, "d")) { m.opacity = ln.number1(); hasD.back() = 1; }
            else if (keyIs(key, "Tr")) {
                float tr = ln.number1();
                // Only when no d came before: exporters that write both agree with d.
                if (!hasD.back() && tr >= 0.0f && tr <= 1.0f) m.opacity = 1.0f - tr;
            } else if (keyIs(key, "illum")) {
                std::int64_t v;
                const char* q = skipSpace(t, eol);
                if (!parseInt(q, eol, v)) ln.fail("expected an integer after illum");
                m.illum = int(v < 0 ? 0 : (v > 100 ? 100 : v));
            }
            else if (keyIs(key, "map_Kd")) tex[int(TextureRole::Diffuse)] = textureName(t, eol);
            else if (keyIs(key, "map_Ka")) tex[int(TextureRole::Ambient)] = textureName(t, eol);
            else if (keyIs(key, "map_Ks")) tex[int(TextureRole::Specular)] = textureName(t, eol);
            else if (keyIs(key, "map_bump") || keyIs(key, "bump") || keyIs(key, "map_Bump"))
                tex[int(TextureRole::Bump)] = textureName(t, eol);
            else if (keyIs(key, "map_d")) tex[int(TextureRole::Opacity)] = textureName(t, eol);
        }
        p = eol + (eol < end ? 1 : 0);
    }
    // Clamp what the renderer relies on being in range.
    for (auto& mm : out) {
        mm.material.opacity = std::fmin(1.0f, std::fmax(0.0f, mm.material.opacity));
        mm.material.shininess = std::fmax(0.0f, mm.material.shininess);
    }
    return out;
}

} // namespace rtgi
