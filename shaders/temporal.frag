#version 450 core
#include "include/slots.glsl"
// Temporal accumulation of the AO buffer: this frame's occlusion blended into a history
// reprojected by the G-buffer's motion vectors, with a per-pixel count of the frames it
// holds. The blend weight of the new frame is 1 / count, so a still view averages its
// frames evenly until the count reaches its cap, then keeps an exponential average of the
// last `cap` or so (a still camera converges; a change fades in over the cap).
//
// The history is read where this pixel's surface was the last frame, as a bilinear of the
// four texels around that point, each tap kept only when it holds the same surface:
//  - its stored linear depth matches what this surface's depth was the last frame (the
//    motion target's z gives that ratio) within a relative tolerance;
//  - its stored normal, turned into this frame's view, agrees (dot above a threshold).
// A point that was off screen, or whose taps all fail (it was hidden: disocclusion), starts
// over at count 1. So a moving object leaves no trail: the wall it uncovers has no history
// of its own there and restarts from the raw frame.
//
// History texels (RGBA32F): x = accumulated occlusion, y = frames (0: none), z = linear
// depth, w = the view normal, octahedral, two 8-bit halves as an integer (exact in fp32).
#include "include/aoparams.glsl"

// C++ mirror: TemporalConstants in engine/ao/CAODenoiser.cpp.
layout(std140, binding = RTGI_BLOCK_TEMPORAL) uniform Temporal {
    mat4 currentToPreviousView;   // rotates this frame's view normals into the last frame's view
    vec4 temporal;                // x = 1 when the history holds a last frame, y = frame cap,
                                  // z = relative depth tolerance, w = normal dot threshold
};

layout(binding = RTGI_TEX_TEMPORAL_AO) uniform sampler2D aoMap;
layout(binding = RTGI_TEX_TEMPORAL_DEPTH) uniform sampler2D depthMap;
layout(binding = RTGI_TEX_TEMPORAL_NORMAL) uniform sampler2D normalMap;
layout(binding = RTGI_TEX_TEMPORAL_MOTION) uniform sampler2D motionMap;
layout(binding = RTGI_TEX_TEMPORAL_HISTORY) uniform sampler2D historyMap;

in vec2 uv;
layout(location = 0) out vec4 outHistory;
layout(location = 1) out float occlusion;

vec2 octEncode(vec3 n) {
    n /= abs(n.x) + abs(n.y) + abs(n.z);
    vec2 e = n.z >= 0.0 ? n.xy : (1.0 - abs(n.yx)) * vec2(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0);
    return e * 0.5 + 0.5;
}

vec3 octDecode(vec2 e) {
    e = e * 2.0 - 1.0;
    vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
    if (n.z < 0.0) n.xy = (1.0 - abs(n.yx)) * vec2(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0);
    return normalize(n);
}

float packNormal(vec3 n) {
    vec2 q = floor(clamp(octEncode(n), 0.0, 1.0) * 255.0 + 0.5);
    return q.x + 256.0 * q.y;
}

vec3 unpackNormal(float v) {
    float y = floor(v / 256.0);
    return octDecode(vec2(v - 256.0 * y, y) / 255.0);
}

void main() {
    ivec2 gsize = ivec2(gbufferSize.xy);
    ivec2 asize = textureSize(aoMap, 0);
    ivec2 p = ivec2(gl_FragCoord.xy);
    ivec2 g = clamp(ivec2((vec2(p) + 0.5) * gbufferSize.xy / vec2(asize)), ivec2(0), gsize - 1);
    float current = texelFetch(aoMap, p, 0).r;
    current = current == current ? current : 0.0;
    float depth = texelFetch(depthMap, g, 0).r;
    if (!(depth > 0.0)) {
        outHistory = vec4(current, 0.0, 0.0, 0.0);
        occlusion = current;
        return;
    }
    vec3 N = texelFetch(normalMap, g, 0).xyz;
    N = dot(N, N) > 1e-12 ? normalize(N) : vec3(0.0, 0.0, 1.0);
    vec4 motion = texelFetch(motionMap, g, 0);
    vec2 before = (vec2(p) + 0.5) / vec2(asize) - motion.xy;
    float expectedDepth = depth * motion.z;
    vec3 expectedNormal = normalize(mat3(currentToPreviousView) * N);

    float history = 0.0, frames = 0.0, weight = 0.0;
    if (temporal.x > 0.5 && all(greaterThanEqual(before, vec2(0.0))) && all(lessThanEqual(before, vec2(1.0)))) {
        vec2 at = before * vec2(asize) - 0.5;
        ivec2 base = ivec2(floor(at));
        vec2 f = at - vec2(base);
        for (int k = 0; k < 4; ++k) {
            ivec2 o = ivec2(k & 1, k >> 1);
            ivec2 q = base + o;
            if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, asize))) continue;
            vec4 h = texelFetch(historyMap, q, 0);
            if (!(h.y >= 1.0) || !(h.z > 0.0)) continue;
            if (abs(h.z - expectedDepth) > temporal.z * expectedDepth) continue;
            if (dot(unpackNormal(h.w), expectedNormal) < temporal.w) continue;
            float w = (o.x == 1 ? f.x : 1.0 - f.x) * (o.y == 1 ? f.y : 1.0 - f.y);
            history += h.x * w;
            frames += h.y * w;
            weight += w;
        }
    }
    // Less than a tenth of the bilinear footprint left: too little to trust, start over.
    float count = 1.0;
    float result = current;
    if (weight > 0.1) {
        history /= weight;
        count = min(floor(frames / weight + 0.5) + 1.0, temporal.y);
        result = mix(history, current, 1.0 / count);
    }
    outHistory = vec4(result, count, depth, packNormal(N));
    occlusion = result;
}
