#version 450 core
#include "include/slots.glsl"
// Horizon-based AO in screen-space slices, two ways (horizon.mode):
//  0 GTAO (Jimenez et al. 2016): per slice the highest occluder on each side (the horizon),
//    and the analytic cosine-weighted visibility of the arc between the two horizons
//    against the normal projected into the slice;
//  1 visibility bitmask (Therrien, Levesque & Gilet 2023): per slice 32 angular sectors;
//    each depth sample is an occluder of constant thickness that covers the sectors from
//    its front to its back, so a thin object occludes only what it covers, not everything
//    behind it.
// Both walk the same slices: `slices` screen-space directions, rotated per pixel and per
// frame, `steps` jittered samples on each side out to the AO radius, each read from the
// depth MIP level its pixel distance allows.
//
// The slice integrand is cos(theta - n) |sin theta| (theta from the view vector, n the
// projected normal's angle); its integral over the unoccluded half-circle is
// cos n + n sin n, which is 1 only for n = 0, so a pixel's occlusion is the ratio of the
// occluded to the unoccluded integral summed over its slices (each weighted by the
// projected normal's length). An unoccluded surface so reads exactly 0 with any number of
// slices, and the ratio tends to the cosine-weighted occluded fraction as slices grow.
//
// BENT_NORMALS 1 (the bentNormals parameter) adds a second target: the bent normal, the
// mean direction of the unoccluded cosine-weighted directions (view space, unit; w 1 where
// there is a surface). Over the whole hemisphere that mean is N * 2 pi / 3 exactly, so the
// bent normal is that minus what each slice's occluded arcs hold: an unoccluded surface
// gets exactly N with any number of slices.
#ifndef BENT_NORMALS
#define BENT_NORMALS 0
#endif
#include "include/aoparams.glsl"
#include "include/horizonparams.glsl"

layout(binding = RTGI_TEX_AO_NORMAL) uniform sampler2D normalMap;
layout(binding = RTGI_TEX_AO_DEPTH) uniform sampler2D depthLevel0;
layout(binding = RTGI_TEX_AO_DEPTH_CHAIN) uniform sampler2D depthChain;   // levels 1..4 (DepthMipChain.h)

in vec2 uv;
layout(location = 0) out float occlusion;
#if BENT_NORMALS
layout(location = 1) out vec4 bentNormal;
#endif

const float PI = 3.14159265;
const float HALF_PI = 1.57079633;
const int SECTORS = 32;
// A step reads the level whose texels are about 1/8 of its distance from the pixel.
const float LEVEL_OFFSET = 3.0;
const float STEP_POWER = 1.0;

// Texel t of a level: (depth, the full-resolution pixel it is). Levels 1.. lie in the
// chain's atlas from row `row`; level 0 is the G-buffer's.
vec3 levelTexel(int level, ivec2 t, int row) {
    return level == 0 ? vec3(texelFetch(depthLevel0, t, 0).r, vec2(t)) : texelFetch(depthChain, t + ivec2(0, row), 0).xyz;
}

// Interleaved gradient noise (Jimenez 2014): well spread over neighbouring pixels.
float interleavedGradient(vec2 p) { return fract(52.9829189 * fract(dot(p, vec2(0.06711056, 0.00583715)))); }

// The integral of cos(t - n) |sin t| from 0 to theta, signed as theta (cs: cos n, sin n).
float sliceIntegral(float theta, float n, vec2 cs) {
    float g = 0.25 * (-cos(2.0 * theta - n) + cs.x + 2.0 * theta * cs.y);
    return theta < 0.0 ? -g : g;
}

// The cosine-weighted directions from 0 to theta, signed as theta: the integral of
// (cos t, sin t) cos(t - n) |sin t|, in the slice's (V, across) coordinates.
vec2 sliceDirections(float theta, float n, vec2 cs) {
    float c = cos(theta), s = sin(theta);
    float c3 = c * c * c, s3 = s * s * s;
    vec2 h = vec2(cs.x * (1.0 - c3) + cs.y * s3, cs.x * s3 + cs.y * (2.0 - 3.0 * c + c3)) * (1.0 / 3.0);
    return theta < 0.0 ? -h : h;
}

// The cosine weight of the sectors set in `mask` (sector k spans lo + k pi / 32 ..); with
// BENT_NORMALS also their directions' integral (sliceDirections) in `directions`.
float coveredWeight(uint mask, float lo, float n, vec2 cs, out vec2 directions) {
    float sum = 0.0;
    directions = vec2(0.0);
    while (mask != 0u) {
        int first = findLSB(mask);
        uint rest = ~mask & ~((1u << first) - 1u);   // free sectors at or after `first`
        int end = rest == 0u ? SECTORS : findLSB(rest);
        float a = lo + float(first) * (PI / float(SECTORS)), b = lo + float(end) * (PI / float(SECTORS));
        sum += sliceIntegral(b, n, cs) - sliceIntegral(a, n, cs);
#if BENT_NORMALS
        directions += sliceDirections(b, n, cs) - sliceDirections(a, n, cs);
#endif
        mask = end >= SECTORS ? 0u : mask & ~((1u << end) - 1u);
    }
    return sum;
}

// Sectors [a, b) of the half-circle lo .. lo + pi, from angles (either order).
uint sectorsBetween(float a, float b, float lo) {
    float t0 = clamp((min(a, b) - lo) / PI, 0.0, 1.0), t1 = clamp((max(a, b) - lo) / PI, 0.0, 1.0);
    // Rounded, not widened to whole sectors: an occluder covers sectors by their centres,
    // so the count is unbiased.
    int first = int(round(t0 * float(SECTORS))), end = int(round(t1 * float(SECTORS)));
    first = min(first, SECTORS);
    int count = end - first;
    if (count <= 0) return 0u;
    uint bits = count >= SECTORS ? 0xffffffffu : (1u << count) - 1u;
    return bits << first;
}

void main() {
    // The G-buffer's size from its depth texture rather than from gbufferSize (the same
    // numbers): a value made of uniforms alone, stored in levelSize and levelRow (arrays indexed
    // at run time, so kept in memory), makes Mesa 22.3's lavapipe compile this shader again at
    // every draw and keep every copy, 1.4 MiB and several ms a frame (VulkanDriver.h).
    ivec2 gsize = textureSize(depthLevel0, 0);
    ivec2 g = clamp(ivec2(gl_FragCoord.xy * gbufferSize.xy * targetSize.zw), ivec2(0), gsize - 1);
    float depth = texelFetch(depthLevel0, g, 0).r;
#if BENT_NORMALS
    bentNormal = vec4(0.0);
#endif
    if (!(depth > 0.0)) { occlusion = 0.0; return; }   // background, or NaN guard
    vec3 P = reconstructPosition((vec2(g) + 0.5) * gbufferSize.zw, depth);
    vec3 N = texelFetch(normalMap, g, 0).xyz;
    N = dot(N, N) > 1e-12 ? normalize(N) : vec3(0.0, 0.0, 1.0);
    bool ortho = projectionScale.z > 0.5;
    vec3 V = ortho ? vec3(0.0, 0.0, 1.0) : normalize(-P);

#if BENT_NORMALS
    bentNormal = vec4(N, 1.0);
#endif
    float radius = horizon.radius;
    float radiusPixels = radius / pixelFootprint(depth);
    if (!(radiusPixels >= 1.0)) { occlusion = 0.0; return; }   // no other pixel within the radius
    // A point within the radius but nearer the camera than P lies further out on screen than
    // the radius at P's depth: the walk reaches out to the radius at the nearest depth such
    // a point can have (at most twice as far), and dist < radius below keeps the cut in 3D.
    float walkPixels = ortho ? radiusPixels : radius / pixelFootprint(max(depth - radius, 0.5 * depth));
    int slices = clamp(horizon.slices, 1, 64), steps = clamp(horizon.steps, 1, 128);
    int levels = clamp(horizon.depthLevels, 1, 5);
    ivec2 levelSize[5];
    int levelRow[5];
    levelSize[0] = gsize;
    levelRow[0] = 0;
    levelRow[1] = 0;
    for (int l = 1; l < 5; ++l) levelSize[l] = max(levelSize[l - 1] / 2, ivec2(1));
    for (int l = 2; l < 5; ++l) levelRow[l] = levelRow[l - 1] + levelSize[l - 1].y;
    bool bitmask = horizon.mode == 1;
    float falloff = max(horizon.falloffRange, 0.0) * radius;
    float thin = clamp(horizon.thinOccluder, 0.0, 1.0);
    float thickness = max(horizon.thickness, 0.0);

    // This frame's rotation of the slices and offset of the steps, per pixel of the target.
    vec2 pixel = floor(gl_FragCoord.xy);
    float f = float(horizon.frame % 1024u);
    float rotation = fract(interleavedGradient(pixel) + 0.61803399 * f);
    float jitter = fract(interleavedGradient(pixel + vec2(37.0, 11.0)) + 0.75487767 * f);

    vec2 centre = vec2(g) + 0.5;
    float occluded = 0.0, unoccluded = 0.0;
    vec3 occludedDirections = vec3(0.0);   // sum over slices of projectedLength * the occluded arcs' directions
    for (int i = 0; i < slices; ++i) {
        float phi = (float(i) + rotation) * (PI / float(slices));
        vec2 dir = vec2(cos(phi), sin(phi));   // on screen, in pixels; the slice plane holds V and (dir, 0)
        vec3 dirV = vec3(dir, 0.0);
        vec3 across = normalize(dirV - dot(dirV, V) * V);   // in the slice, perpendicular to V, towards side +1
        vec3 axis = cross(across, V);
        vec3 projected = N - axis * dot(N, axis);
        float projectedLength = length(projected);
        if (projectedLength < 1e-6) continue;
        float cosN = clamp(dot(projected, V) / projectedLength, 0.0, 1.0);
        float n = (dot(projected, across) < 0.0 ? -1.0 : 1.0) * acos(cosN);
        // The half-circle the surface sees: theta from n - pi/2 (side -1) to n + pi/2 (side +1).
        float lo = n - HALF_PI;
        vec2 cs = vec2(cosN, sin(n));
        // The integral at the half-circle's ends, n + pi/2 (>= 0) and n - pi/2 (<= 0), in
        // closed form; their difference is cos n + n sin n.
        float atHi = 0.25 * (2.0 * cs.x + (2.0 * n + PI) * cs.y), atLo = -0.25 * (2.0 * cs.x + (2.0 * n - PI) * cs.y);
        float whole = atHi - atLo;
        uint mask = 0u;
        float sliceOccluded = 0.0;
        vec2 sliceDirs = vec2(0.0);   // the occluded arcs' directions, (V, across)
        for (int side = -1; side <= 1; side += 2) {
            float s = float(side);
            float limitCos = -s * cs.y;   // cos(n + s pi/2), the tangent direction: nothing below it occludes
            float horizonCos = limitCos;
            for (int j = 0; j < steps; ++j) {
                float t = (float(j) + jitter) / float(steps);
                float offset = max(pow(t, STEP_POWER) * walkPixels, 1.0);   // denser near the pixel, where occluders weigh most
                vec2 at = centre + s * dir * offset;
                if (any(lessThan(at, vec2(0.0))) || any(greaterThanEqual(at, gbufferSize.xy))) break;
                int level = clamp(int(log2(offset) - LEVEL_OFFSET), 0, levels - 1);
                vec3 found = levelTexel(level, min(ivec2(at) >> level, levelSize[level] - 1), levelRow[level]);
                float sampleDepth = found.x;
                if (!(sampleDepth > 0.0)) continue;
                vec3 d = reconstructPosition((found.yz + 0.5) * gbufferSize.zw, sampleDepth) - P;
                float dist = length(d);
                // On or below the tangent plane (within normal and depth precision): a flat
                // surface cannot occlude itself, however grazing the view.
                bool above = dot(d, N) > 2e-3 * dist + 1e-6 * depth && dist < radius;
                if (bitmask) {
                    if (!above) continue;
                    vec3 back = d - V * (thickness * radius);
                    float front = s * acos(clamp(dot(d, V) / dist, -1.0, 1.0));
                    float behind = s * acos(clamp(dot(back, V) / max(length(back), 1e-20), -1.0, 1.0));
                    mask |= sectorsBetween(front, behind, lo);
                } else {
                    float weight = falloff > 0.0 ? clamp((radius - dist) / falloff, 0.0, 1.0) : 1.0;
                    float c = above ? mix(limitCos, dot(d, V) / dist, weight) : limitCos;
                    horizonCos = c > horizonCos ? c : mix(horizonCos, c, thin);
                }
            }
            if (!bitmask && horizonCos > limitCos) {   // a side nothing rose above adds exactly 0
                float h = s * acos(clamp(horizonCos, -1.0, 1.0));
                h = n + clamp(h - n, -HALF_PI, HALF_PI);
                sliceOccluded += side > 0 ? atHi - sliceIntegral(h, n, cs) : sliceIntegral(h, n, cs) - atLo;
#if BENT_NORMALS
                sliceDirs += side > 0 ? sliceDirections(n + HALF_PI, n, cs) - sliceDirections(h, n, cs)
                                      : sliceDirections(h, n, cs) - sliceDirections(n - HALF_PI, n, cs);
#endif
            }
        }
        if (bitmask) sliceOccluded = coveredWeight(mask, lo, n, cs, sliceDirs);
#if BENT_NORMALS
        occludedDirections += projectedLength * (sliceDirs.x * V + sliceDirs.y * across);
#endif
        occluded += projectedLength * clamp(sliceOccluded, 0.0, whole);
        unoccluded += projectedLength * whole;
    }
    float fraction = unoccluded > 1e-6 ? clamp(occluded / unoccluded, 0.0, 1.0) : 0.0;
    float visibility = pow(1.0 - fraction, max(horizon.finalPower, 1e-3));
    occlusion = clamp(horizon.strength * (1.0 - visibility), 0.0, 1.0);
#if BENT_NORMALS
    // Slices are spread over pi of screen angle, each standing for pi / slices of it: the
    // hemisphere's 2 pi / 3 N over pi is 2/3 N against a slice mean of the occluded part.
    vec3 bent = (2.0 / 3.0) * N - occludedDirections / float(slices);
    float bentLength = length(bent);
    // Fully occluded (nothing left to point at): the normal itself.
    bentNormal = vec4(bentLength > 1e-6 ? bent / bentLength : N, 1.0);
#endif
}
