#!/usr/bin/env python3
"""Writes the binary seeds of the fuzz corpus (3DS, MD2, reference cache files) into
fuzz/corpus/<harness>/gen-*.  Each is a small, whole, valid file of its format, made here
from the format's layout, so that the fuzzer starts from inputs that load all the way
(every MD2 frame decoded, every 3DS chunk kind reached) and mutates from there.

    python3 fuzz/make_seeds.py          # rewrites the gen-* seeds; the rest are by hand

The text seeds (OBJ, MTL, scene JSON, input scripts) are written by hand, and crashing
inputs once fixed are added as found-*; this script touches neither."""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def write(harness, name, data):
    folder = os.path.join(HERE, "corpus", harness)
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "gen-" + name), "wb") as f:
        f.write(data)


# --- 3DS: chunks are u16 id, u32 length (header included), then data and children.
def chunk(cid, payload=b"", *children):
    body = payload + b"".join(children)
    return struct.pack("<HI", cid, 6 + len(body)) + body


def cstr(s):
    return s.encode() + b"\0"


def colour_b(r, g, b):
    return chunk(0x0011, bytes([r, g, b]))


def colour_f(r, g, b):
    return chunk(0x0010, struct.pack("<3f", r, g, b))


def percent_i(p):
    return chunk(0x0030, struct.pack("<h", p))


def material(name, texture=None, two_sided=False):
    parts = [chunk(0xA000, cstr(name)),
             chunk(0xA010, b"", colour_b(40, 40, 40)),
             chunk(0xA020, b"", colour_f(0.8, 0.5, 0.2)),
             chunk(0xA030, b"", colour_b(255, 255, 255)),
             chunk(0xA040, b"", percent_i(30)),
             chunk(0xA050, b"", chunk(0x0031, struct.pack("<f", 10.0)))]
    if two_sided:
        parts.append(chunk(0xA081))
    if texture:
        parts.append(chunk(0xA200, b"", percent_i(100), chunk(0xA300, cstr(texture))))
        parts.append(chunk(0xA230, b"", chunk(0xA300, cstr("bump_" + texture))))
    return chunk(0xAFFF, b"", *parts)


def trimesh(verts, faces, uvs=None, mats=(), smoothing=None, matrix=True):
    parts = [chunk(0x4110, struct.pack("<H", len(verts)) + b"".join(struct.pack("<3f", *v) for v in verts))]
    if uvs:
        parts.append(chunk(0x4140, struct.pack("<H", len(uvs)) + b"".join(struct.pack("<2f", *t) for t in uvs)))
    face_children = [chunk(0x4130, cstr(m) + struct.pack("<H", len(ids)) + b"".join(struct.pack("<H", i) for i in ids))
                     for m, ids in mats]
    if smoothing is not None:
        face_children.append(chunk(0x4150, b"".join(struct.pack("<I", s) for s in smoothing)))
    face_data = struct.pack("<H", len(faces)) + b"".join(struct.pack("<4H", a, b, c, 7) for a, b, c in faces)
    parts.append(chunk(0x4120, face_data, *face_children))
    if matrix:
        parts.append(chunk(0x4160, struct.pack("<12f", 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0)))
    return chunk(0x4100, b"", *parts)


def object3ds(name, child):
    return chunk(0x4000, cstr(name), child)


def file3ds(*editor_children, keyframer=False):
    top = [chunk(0x0002, struct.pack("<I", 3)),
           chunk(0x3D3D, b"", chunk(0x3D3E, struct.pack("<I", 3)), chunk(0x0100, struct.pack("<f", 1.0)),
                 *editor_children)]
    if keyframer:
        top.append(chunk(0xB000, b"", chunk(0xB00A, struct.pack("<H", 5) + cstr("kf") + struct.pack("<H", 0))))
    return chunk(0x4D4D, b"", *top)


CUBE_V = [(x, y, z) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
CUBE_F = [(0, 1, 3), (0, 3, 2), (4, 6, 7), (4, 7, 5), (0, 4, 5), (0, 5, 1),
          (2, 3, 7), (2, 7, 6), (0, 2, 6), (0, 6, 4), (1, 5, 7), (1, 7, 3)]


def seeds_3ds():
    tri = trimesh([(0, 0, 0), (1, 0, 0), (0, 1, 0)], [(0, 1, 2)], matrix=False)
    write("3ds", "triangle.3ds", file3ds(object3ds("tri", tri)))
    cube = trimesh(CUBE_V, CUBE_F, uvs=[(v[0] * 0.5 + 0.5, v[1] * 0.5 + 0.5) for v in CUBE_V],
                   mats=[("red", list(range(6))), ("wood", list(range(6, 12)))],
                   smoothing=[1, 1, 2, 2, 4, 4, 8, 8, 16, 16, 0, 0])
    write("3ds", "cube-materials.3ds",
          file3ds(material("red"), material("wood", texture="wood.png", two_sided=True), object3ds("cube", cube),
                  keyframer=True))
    light = chunk(0x4600, struct.pack("<3f", 2, 5, 3), colour_f(1.0, 0.9, 0.8))
    camera = chunk(0x4700, struct.pack("<3f3f2f", 0, 2, 8, 0, 0, 0, 0.0, 35.0))
    write("3ds", "cube-light-camera.3ds",
          file3ds(material("red"), object3ds("cube", trimesh(CUBE_V, CUBE_F, mats=[("red", list(range(12)))])),
                  object3ds("lamp", light), object3ds("cam", camera)))
    two = [object3ds("a", trimesh(CUBE_V, CUBE_F[:4])), object3ds("b", trimesh(CUBE_V, CUBE_F[4:], smoothing=[3] * 8))]
    write("3ds", "two-objects.3ds", file3ds(*two))
    # Rejected ones, so replays reach the error paths too: a face index past the vertices,
    # a chunk longer than its parent; and editor chunks nested 20 deep, which the parser
    # steps over (it descends only into the containers it knows).
    write("3ds", "bad-face-index.3ds", file3ds(object3ds("tri", trimesh([(0, 0, 0), (1, 0, 0), (0, 1, 0)], [(0, 1, 3)]))))
    good = file3ds(object3ds("tri", tri))
    write("3ds", "bad-chunk-past-parent.3ds", good[:-12] + struct.pack("<HI", 0x4110, 4000) + good[-6:])
    deep = chunk(0x4000, cstr("x"))
    for _ in range(20):
        deep = chunk(0x3D3D, b"", deep)
    write("3ds", "nested-editors.3ds", chunk(0x4D4D, b"", deep))


# --- MD2: a 68-byte header of 17 int32, then skins, texture coordinates, triangles,
# frames and GL commands at the offsets it gives.
def md2(frames, tris, st, skins=("skin.pcx",), skin_size=(64, 64), glcmds=True):
    num_xyz = len(frames[0][2])
    framesize = 40 + 4 * num_xyz
    skin_data = b"".join(s.encode().ljust(64, b"\0") for s in skins)
    st_data = b"".join(struct.pack("<2h", s, t) for s, t in st)
    tri_data = b"".join(struct.pack("<6h", *v, *t) for v, t in tris)
    frame_data = b""
    for name, (scale, translate), verts in frames:
        frame_data += struct.pack("<3f3f", *scale, *translate) + name.encode().ljust(16, b"\0")
        frame_data += b"".join(bytes([x, y, z, n]) for x, y, z, n in verts)
    gl = b""
    if glcmds:
        # One strip over the first triangle's corners, then the end marker.
        v, t = tris[0]
        gl = struct.pack("<i", 3) + b"".join(struct.pack("<2fi", st[t[k]][0] / skin_size[0], st[t[k]][1] / skin_size[1], v[k])
                                             for k in range(3)) + struct.pack("<i", 0)
    ofs = 68
    ofs_skins = ofs; ofs += len(skin_data)
    ofs_st = ofs; ofs += len(st_data)
    ofs_tris = ofs; ofs += len(tri_data)
    ofs_frames = ofs; ofs += len(frame_data)
    ofs_gl = ofs; ofs += len(gl)
    header = struct.pack("<4s16i", b"IDP2", 8, skin_size[0], skin_size[1], framesize, len(skins), num_xyz, len(st),
                         len(tris), len(gl) // 4, len(frames), ofs_skins, ofs_st, ofs_tris, ofs_frames, ofs_gl, ofs)
    return header + skin_data + st_data + tri_data + frame_data + gl


def seeds_md2():
    quad_tris = [((0, 1, 2), (0, 1, 2)), ((0, 2, 3), (0, 2, 3))]
    quad_st = [(0, 0), (63, 0), (63, 63), (0, 63)]
    def quad(lift):
        return [(0, 0, lift, 0), (255, 0, lift, 10), (255, 255, lift, 20), (0, 255, lift, 161)]
    frames = [("stand%02d" % i, ((0.1, 0.1, 0.1), (-12.0, -12.0, 0.0)), quad(i * 40)) for i in range(1, 4)]
    frames += [("run%d" % i, ((0.1, 0.1, 0.2), (-12.0, -12.0, 1.0)), quad(200 - i * 30)) for i in range(1, 3)]
    write("md2", "quad-5-frames.md2", md2(frames, quad_tris, quad_st))
    one = [("pose", ((1.0, 1.0, 1.0), (0.0, 0.0, 0.0)), [(0, 0, 0, 5), (10, 0, 0, 6), (0, 10, 0, 7)])]
    write("md2", "triangle-1-frame.md2", md2(one, [((0, 1, 2), (0, 1, 2))], [(0, 0), (8, 0), (0, 8)], skins=(),
                                             glcmds=False))
    # Shared positions with split texture coordinates: 4 source vertices, 6 texture corners.
    split_st = [(0, 0), (31, 0), (31, 31), (32, 0), (63, 0), (63, 31)]
    split_tris = [((0, 1, 2), (0, 1, 2)), ((1, 3, 2), (3, 4, 5))]
    f = [("wave%02d" % i, ((0.05, 0.05, 0.05), (0.0, 0.0, 0.0)),
          [(0, 0, 0, 0), (100, 0, i * 20, 50), (0, 100, 0, 100), (100, 100, 255 - i * 20, 150)]) for i in range(1, 5)]
    write("md2", "split-uv-4-frames.md2", md2(f, split_tris, split_st, skins=("a.pcx", "b.pcx")))
    # Rejected ones: a normal index past the 162-entry table, a file cut inside its frames.
    bad_normal = [("pose", ((1.0, 1.0, 1.0), (0.0, 0.0, 0.0)), [(0, 0, 0, 5), (10, 0, 0, 162), (0, 10, 0, 7)])]
    write("md2", "bad-normal-index.md2", md2(bad_normal, [((0, 1, 2), (0, 1, 2))], [(0, 0), (8, 0), (0, 8)]))
    whole = md2(frames, quad_tris, quad_st)
    write("md2", "bad-truncated.md2", whole[:len(whole) - 60])


# --- Reference cache: "RTGIREF1", u32 version, width, height, reserved, 16-byte key,
# u64 rays, f64 seconds, u64 invalid, f32 ao[n], f32 stdError[n], u16 rays[n], 16-byte
# checksum. The checksum written here is zero: the harness also reads each input with
# its checksum made right, which is how these seeds get past that check.
def refcache(width, height, ao, err, rays, key=(0x0123456789ABCDEF, 0x0FEDCBA987654321)):
    n = width * height
    assert len(ao) == len(err) == len(rays) == n
    head = b"RTGIREF1" + struct.pack("<4I2Q", 1, width, height, 0, *key) + struct.pack("<QdQ", sum(rays), 0.25, 0)
    body = struct.pack("<%df" % n, *ao) + struct.pack("<%df" % n, *err) + struct.pack("<%dH" % n, *rays)
    return head + body + bytes(16)


def seeds_refcache():
    write("refcache", "2x2.rtgiref", refcache(2, 2, [0.0, 0.25, 0.5, 1.0], [0.0, 0.01, 0.02, 0.0], [0, 64, 128, 256]))
    write("refcache", "4x1.rtgiref", refcache(4, 1, [0.1] * 4, [0.005] * 4, [64] * 4, key=(1, 2)))
    write("refcache", "0x0.rtgiref", refcache(0, 0, [], [], []))
    write("refcache", "3x3-out-of-range.rtgiref", refcache(3, 3, [0.5] * 8 + [1.5], [0.0] * 9, [32] * 9))


if __name__ == "__main__":
    seeds_3ds()
    seeds_md2()
    seeds_refcache()
