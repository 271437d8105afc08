// Rays marched through the depth buffer, seen as a height field: the screen-space limit's
// own algorithm (engine/reference/ScreenSpaceLimit.h), shared by ssrt.frag (which trusts the
// screen's answer) and hybrid.frag (which hands what the screen cannot answer to the BVH).
// Needs include/aoparams.glsl, the samplers normalMap and depthMap (the G-buffer's), and
// nearestMap and nearestChain (the hierarchical bound, below; unread when depthLevels is 0).
//
// A ray is occluded (SCREEN_HIT) when a sample along it lies behind the surface of the pixel
// it projects to by more than the depth bias (half a pixel footprint) and less than
// `thickness`. The surface a sample is compared with is the tangent plane of the pixel it
// lands in (its position and normal), cut by the eye ray through the sample, so a plane never
// occludes itself, however slanted.
//
// A ray crossing n pixels takes min(n, maxSteps) samples, equally spaced on the screen; with
// n <= maxSteps they sit where the limit's do (the far end of each step), beyond that each
// ray jitters its samples. A background pixel holds no occluder. What the screen cannot
// answer is SCREEN_UNKNOWN: the ray leaves the view (a side of the image, or behind the
// camera) before its end, or passes behind a depth sample by more than the thickness (what
// is behind it there is not in the G-buffer), and hits nothing on screen.

const int SCREEN_CLEAR = 0;
const int SCREEN_HIT = 1;
const int SCREEN_UNKNOWN = 2;

#include "screensurface.glsl"

// How far along o + t d (t <= len) the ray stays in the view: in front of the camera and
// inside the image's four sides (each side's test is linear in t).
float visibleLength(vec3 o, vec3 d, float len) {
    float t = len;
    for (int axis = 0; axis < 2; ++axis)
        for (int side = -1; side <= 1; side += 2) {
            float k = float(side) * projectionScale[axis];
            float f0 = ortho() ? k * o[axis] - 1.0 : k * o[axis] + o.z;
            float slope = ortho() ? k * d[axis] : k * d[axis] + d.z;
            if (slope > 0.0) t = min(t, -f0 / slope);
        }
    if (!ortho() && d.z > 0.0) t = min(t, -(o.z + 1e-3 * -o.z) / d.z);   // stop just in front of the camera
    return t;
}

// The hierarchical bound, when the pass has it (depthLevels > 0 below): nearestSurfaceInPixel
// of every pixel in the sampler nearestMap (level 0), and in the atlas nearestChain levels
// 1 .. depthLevels - 1, level l the least of level 0 over cells of 2^l x 2^l pixels, its
// size the G-buffer's over 2^l rounded up, its rows above those of levels 1 .. l-1
// (engine/ao/NearestSurfaceChain.h).
const int SCREEN_MAX_LEVELS = 7;

// Where along u (the screen-linear parameter of the ray's samples, fA to fB) the ray leaves
// the cell of level l it is in at pixel f, a hundredth of a pixel early so that a sample
// rounding onto the next cell is judged there; 2 when its end is in the cell.
float leaveCell(vec2 fA, vec2 fB, vec2 f, int l) {
    ivec2 cell = ivec2(f) >> l;
    vec2 delta = fB - fA;
    float u = 2.0;
    for (int axis = 0; axis < 2; ++axis) {
        if (delta[axis] > 0.0) u = min(u, (float((cell[axis] + 1) << l) - 0.01 - fA[axis]) / delta[axis]);
        else if (delta[axis] < 0.0) u = min(u, (float(cell[axis] << l) + 0.01 - fA[axis]) / delta[axis]);
    }
    return u;
}

// The ray o + t d, t in [0, len]: SCREEN_HIT, SCREEN_CLEAR or SCREEN_UNKNOWN (above).
// `jitter` in [0, 1) places the samples of a ray that has more pixels than maxSteps.
// depthLevels 0: every sample is tested. Otherwise the samples are the same, but the march
// skips every sample in a cell of the hierarchy where the ray stays nearer the camera than
// the cell's bound (neither a hit nor passing behind is possible there), going a level up
// after each skip and down after each cell it cannot skip: the answer is the one testing
// every sample gives, at a few fetches for a ray over open space.
int marchScreen(vec3 o, vec3 d, float len, float thickness, int maxSteps, float jitter, int depthLevels) {
    float tMax = visibleLength(o, d, len);
    if (!(tMax > 0.0)) return SCREEN_UNKNOWN;
    int answer = tMax < len ? SCREEN_UNKNOWN : SCREEN_CLEAR;
    vec3 end = o + d * tMax;
    vec2 fA = toPixel(o), fB = toPixel(end);
    int wanted = max(int(ceil(length(fB - fA))), 1);
    int steps = min(wanted, max(maxSteps, 1));
    float shift = steps < wanted ? jitter : 1.0;
    // Equal steps on the screen: a fraction u of the way between the projected ends is the
    // fraction u wA / ((1 - u) wB + u wA) of the 3D segment (w = depth); along it the depth
    // changes monotonically, so over a stretch it is greatest at one of its ends.
    float wA = ortho() ? 1.0 : -o.z, wB = ortho() ? 1.0 : -end.z;
    ivec2 gsize = ivec2(gbufferSize.xy);
    int top = clamp(depthLevels, 0, SCREEN_MAX_LEVELS) - 1;
    // The atlas rows from the bound's own size, not from gbufferSize: lavapipe recompiles a
    // shader whose run-time indexed array holds uniform values at every draw
    // (backends/vulkan/VulkanDriver.h).
    int height0 = textureSize(nearestMap, 0).y;
    int rows[SCREEN_MAX_LEVELS];
    rows[0] = 0, rows[1] = 0;
    for (int l = 2; l <= top; ++l) rows[l] = rows[l - 1] + ((height0 + (1 << (l - 1)) - 1) >> (l - 1));
    int level = -1;   // -1: test sample s; 0 .. top: try to skip the samples in its cell of that level
    int s = 0;
    // Each turn moves on at least one sample or goes a level down, and a level up only after
    // a sample: 2 steps + 2 turns end every ray.
    for (int turn = 0; s < steps && turn < 2 * steps + 2; ++turn) {
        float u = (float(s) + shift) / float(steps);
        vec3 q = o + d * (tMax * (u * wA / ((1.0 - u) * wB + u * wA)));
        vec2 f = toPixel(q);
        if (!(f.x >= 0.0 && f.y >= 0.0 && f.x < gbufferSize.x && f.y < gbufferSize.y)) return SCREEN_UNKNOWN;
        if (level >= 0) {
            ivec2 cell = min(ivec2(f), gsize - 1) >> level;
            float nearest = level == 0 ? texelFetch(nearestMap, cell, 0).r
                                       : texelFetch(nearestChain, ivec2(cell.x, rows[level] + cell.y), 0).r;
            float leave = leaveCell(fA, fB, f, level);
            float uFar = min(leave, 1.0);
            float farDepth = max(-q.z, -(o + d * (tMax * (uFar * wA / ((1.0 - uFar) * wB + uFar * wA)))).z);
            if (farDepth <= nearest) {
                s = leave >= 1.0 ? steps : max(s + 1, int(ceil(leave * float(steps) - shift)));
                level = min(level + 1, top);
            } else {
                --level;
            }
            continue;
        }
        ivec2 g = min(ivec2(f), gsize - 1);
        ++s;
        level = min(0, top);
        float depth = texelFetch(depthMap, g, 0).r;
        if (!(depth > 0.0)) continue;
        vec2 surface = surfaceAt(g, depth, q);
        float excess = -q.z - surface.x;
        if (excess > surface.y && excess < thickness) return SCREEN_HIT;
        if (excess >= thickness) answer = SCREEN_UNKNOWN;
    }
    return answer;
}
