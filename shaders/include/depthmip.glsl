// Which full-resolution pixel a texel of the depth MIP chain holds (engine/ao/DepthMipChain.h):
// level l's texel t is level l-1's texel (2 t.x + (t.y & 1), 2 t.y + (t.x & 1)), clamped to
// that level's size, exactly as depthmip.frag picks it; `size0` is level 0's size.
ivec2 depthLevelSize(int level, ivec2 size0) {
    ivec2 s = size0;
    for (int l = 0; l < level; ++l) s = max(s / 2, ivec2(1));
    return s;
}

ivec2 depthLevelSourcePixel(int level, ivec2 texel, ivec2 size0) {
    for (int l = level; l > 0; --l) {
        ivec2 below = depthLevelSize(l - 1, size0);
        texel = min(ivec2(2 * texel.x + (texel.y & 1), 2 * texel.y + (texel.x & 1)), below - 1);
    }
    return texel;
}
