#pragma once
// Small synthetic writers for test inputs: 3DS chunk trees, MD2 files, OBJ text. Tests
// build their hostile inputs from these, so no test depends on files being present.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <vector>

namespace rtgi::test {

using Bytes = std::vector<std::byte>;

inline void put16(Bytes& b, std::uint16_t v) { b.push_back(std::byte(v & 0xFF)); b.push_back(std::byte(v >> 8)); }
inline void put32(Bytes& b, std::uint32_t v) { for (int i = 0; i < 4; ++i) b.push_back(std::byte((v >> (8 * i)) & 0xFF)); }
inline void putF(Bytes& b, float f) { std::uint32_t u; std::memcpy(&u, &f, 4); put32(b, u); }
inline void putStr(Bytes& b, const std::string& s) { for (char c : s) b.push_back(std::byte(c)); b.push_back(std::byte{0}); }
inline void putRaw(Bytes& b, const Bytes& more) { b.insert(b.end(), more.begin(), more.end()); }

// A chunk: id, length (header + payload), payload (which holds any children).
inline Bytes chunk(std::uint16_t id, const Bytes& payload) {
    Bytes b;
    put16(b, id);
    put32(b, std::uint32_t(6 + payload.size()));
    putRaw(b, payload);
    return b;
}

struct Tri3ds { std::uint16_t a, b, c; };

// A 3DS file with one material ("red", diffuse map "tex.png") and one object holding a
// quad of two triangles, faces assigned to "red", smoothing group 1 on both.
inline Bytes make3ds(float coordinate = 1.0f) {
    Bytes verts; put16(verts, 4);
    float v[4][3] = {{0, 0, 0}, {coordinate, 0, 0}, {coordinate, 1, 0}, {0, 1, 0}};
    for (auto& p : v) for (float c : p) putF(verts, c);
    Bytes uvs; put16(uvs, 4);
    for (int i = 0; i < 4; ++i) { putF(uvs, float(i & 1)); putF(uvs, float(i >> 1)); }
    Bytes faces; put16(faces, 2);
    for (Tri3ds t : {Tri3ds{0, 1, 2}, Tri3ds{0, 2, 3}}) { put16(faces, t.a); put16(faces, t.b); put16(faces, t.c); put16(faces, 7); }
    Bytes grp; putStr(grp, "red"); put16(grp, 2); put16(grp, 0); put16(grp, 1);
    putRaw(faces, chunk(0x4130, grp));
    Bytes sm; put32(sm, 1); put32(sm, 1);
    putRaw(faces, chunk(0x4150, sm));
    Bytes matrix; for (int i = 0; i < 12; ++i) putF(matrix, (i % 4 == 0 && i < 9) ? 1.0f : 0.0f);
    Bytes tri = chunk(0x4110, verts);
    putRaw(tri, chunk(0x4140, uvs));
    putRaw(tri, chunk(0x4160, matrix));
    putRaw(tri, chunk(0x4120, faces));
    Bytes obj; putStr(obj, "quad"); putRaw(obj, chunk(0x4100, tri));
    Bytes name; putStr(name, "red");
    Bytes rgb; putF(rgb, 1); putF(rgb, 0); putF(rgb, 0);
    Bytes pct; put16(pct, 50);
    Bytes mapName; putStr(mapName, "tex.png");
    Bytes mat = chunk(0xA000, name);
    putRaw(mat, chunk(0xA020, chunk(0x0010, rgb)));
    putRaw(mat, chunk(0xA040, chunk(0x0030, pct)));
    putRaw(mat, chunk(0xA200, chunk(0xA300, mapName)));
    Bytes cam; for (float f : {0.f, 0.f, 5.f, 0.f, 0.f, 0.f, 0.f, 35.f}) putF(cam, f);
    Bytes camObj; putStr(camObj, "cam"); putRaw(camObj, chunk(0x4700, cam));
    Bytes editor = chunk(0xAFFF, mat);
    putRaw(editor, chunk(0x4000, obj));
    putRaw(editor, chunk(0x4000, camObj));
    Bytes ver; put32(ver, 3);
    Bytes main = chunk(0x0002, ver);
    putRaw(main, chunk(0x3D3D, editor));
    return chunk(0x4D4D, main);
}

struct Md2Spec {
    int numXyz = 3, numSt = 3, numTris = 1, numFrames = 3, numSkins = 1;
    int skinW = 64, skinH = 32;
    std::uint8_t normalIndex = 5;
    bool unterminatedSkin = false;
};

// A well-formed MD2: frames named stand1, stand2, run1, ...; vertex v of frame f at
// (v + f, v, 0) * scale 1.
inline Bytes makeMd2(const Md2Spec& s = {}) {
    const int frameSize = 40 + 4 * s.numXyz;
    const int ofsSkins = 68, ofsSt = ofsSkins + 64 * s.numSkins, ofsTris = ofsSt + 4 * s.numSt,
              ofsFrames = ofsTris + 12 * s.numTris, ofsGl = ofsFrames + frameSize * s.numFrames,
              numGl = 1 + 1 + 3 * 3, ofsEnd = ofsGl + 4 * numGl;
    Bytes b;
    put32(b, 0x32504449); put32(b, 8);
    for (int v : {s.skinW, s.skinH, frameSize, s.numSkins, s.numXyz, s.numSt, s.numTris, numGl, s.numFrames,
                  ofsSkins, ofsSt, ofsTris, ofsFrames, ofsGl, ofsEnd})
        put32(b, std::uint32_t(v));
    for (int i = 0; i < s.numSkins; ++i) {
        std::string n = s.unterminatedSkin ? std::string(64, 'x') : "skin" + std::to_string(i) + ".pcx";
        n.resize(64, '\0');
        for (char c : n) b.push_back(std::byte(c));
    }
    for (int i = 0; i < s.numSt; ++i) { put16(b, std::uint16_t(i * 8)); put16(b, std::uint16_t(i * 4)); }
    for (int t = 0; t < s.numTris; ++t) {
        for (int k = 0; k < 3; ++k) put16(b, std::uint16_t((t + k) % s.numXyz));
        for (int k = 0; k < 3; ++k) put16(b, std::uint16_t((t + k) % s.numSt));
    }
    const char* names[] = {"stand1", "stand2", "run1", "run2", "run3"};
    for (int f = 0; f < s.numFrames; ++f) {
        for (int k = 0; k < 3; ++k) putF(b, 1.0f);
        for (int k = 0; k < 3; ++k) putF(b, 0.0f);
        std::string n = f < 5 ? names[f] : "pain" + std::to_string(f);
        n.resize(16, '\0');
        for (char c : n) b.push_back(std::byte(c));
        for (int v = 0; v < s.numXyz; ++v) {
            b.push_back(std::byte(std::uint8_t(v + f))); b.push_back(std::byte(std::uint8_t(v)));
            b.push_back(std::byte{0}); b.push_back(std::byte(s.normalIndex));
        }
    }
    put32(b, 3);
    for (int k = 0; k < 3; ++k) { putF(b, 0); putF(b, 0); put32(b, std::uint32_t(k % s.numXyz)); }
    put32(b, 0);
    return b;
}

inline Bytes bytesOf(const std::string& s) {
    Bytes b(s.size());
    // An empty vector's data() may be null, and memcpy's pointers must not be (UBSan).
    if (!s.empty()) std::memcpy(b.data(), s.data(), s.size());
    return b;
}

} // namespace rtgi::test
