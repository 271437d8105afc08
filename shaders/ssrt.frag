#version 450 core
#include "include/slots.glsl"
// Screen-space rays: the screen-space limit's own algorithm (engine/reference/ScreenSpaceLimit.h)
// on the GPU. Per pixel, `rays` cosine-weighted rays of length `radius` leave the surface and
// are marched through the depth buffer, seen as a height field: a ray is occluded when a
// sample along it lies behind the surface of the pixel it projects to by more than the depth
// bias (half a pixel footprint) and less than `thickness`. The surface a sample is compared
// with is the tangent plane of the pixel it lands in (its position and normal), cut by the
// eye ray through the sample, so a plane never occludes itself, however slanted.
//
// A ray crossing n pixels takes min(n, maxSteps) samples, equally spaced on the screen; with
// n <= maxSteps they sit where the limit's do (the far end of each step), beyond that each
// ray jitters its samples. A sample outside the image ends the ray unoccluded; a background
// pixel holds no occluder.
//
// Directions: include/hemisphererays.glsl's, so frames 0..k-1 together are k * rays
// well-spread rays and an accumulation of frames converges to the limit's image.
#include "include/aoparams.glsl"
#include "include/ssrtparams.glsl"
#include "include/hemisphererays.glsl"

layout(binding = RTGI_TEX_AO_NORMAL) uniform sampler2D normalMap;
layout(binding = RTGI_TEX_AO_DEPTH) uniform sampler2D depthMap;

in vec2 uv;
layout(location = 0) out float occlusion;

// The limit's rules for trusting a tangent plane: not closer to edge-on than this cosine
// with the eye ray, and not landing nearer than the pixel's own depth over this ratio (a
// plane landing further is trusted however far: a floor towards the horizon).
const float EDGE_ON_COSINE = 0.002;
const float MAX_PLANE_RATIO = 2.0;
const float BIAS_PIXELS = 0.5;
const float MIN_FACING = 1e-6;

bool ortho() { return projectionScale.z > 0.5; }

vec2 toPixel(vec3 q) {
    vec2 ndc = ortho() ? projectionScale.xy * q.xy : projectionScale.xy * q.xy / -q.z;
    return (ndc * 0.5 + 0.5) * gbufferSize.xy;
}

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

// Pixel g's surface on the eye ray through q, as (depth, bias): its tangent plane with the
// half-pixel bias, or its own depth where that plane is nearly edge-on or lands far nearer
// than it, with the bias divided by the cosine between its normal and its eye ray (the depth
// range a slanted surface spans in one pixel: a floor at a grazing angle spans without
// bound).
vec2 surfaceAt(ivec2 g, float depth, vec3 q) {
    float bias = BIAS_PIXELS * (ortho() ? pixelFootprint(1.0) : pixelFootprint(depth));
    vec3 n = texelFetch(normalMap, g, 0).xyz;
    if (!(dot(n, n) > 1e-12)) return vec2(depth, bias);
    n = normalize(n);
    vec3 P = reconstructPosition((vec2(g) + 0.5) * gbufferSize.zw, depth);
    vec3 eye = ortho() ? vec3(0.0, 0.0, -1.0) : normalize(P);
    vec2 own = vec2(depth, bias / max(abs(dot(n, eye)), MIN_FACING));
    float c = dot(n, P);
    if (ortho()) {
        if (!(abs(n.z) > EDGE_ON_COSINE)) return own;
        float plane = (n.x * q.x + n.y * q.y - c) / n.z;
        return plane - depth > -MAX_PLANE_RATIO * depth ? vec2(plane, bias) : own;
    }
    float denom = dot(n, q);
    if (!(denom * denom > EDGE_ON_COSINE * EDGE_ON_COSINE * dot(q, q))) return own;
    float plane = -q.z * (c / denom);
    return plane > depth / MAX_PLANE_RATIO ? vec2(plane, bias) : own;
}

// Whether the ray o + t d, t in [0, len], passes behind a depth sample by more than the
// bias and less than the thickness. `jitter` in [0, 1) places the samples of a ray that
// has more pixels than maxSteps.
bool occluded(vec3 o, vec3 d, float len, float jitter) {
    float tMax = visibleLength(o, d, len);
    if (!(tMax > 0.0)) return false;
    vec3 end = o + d * tMax;
    float pixels = length(toPixel(end) - toPixel(o));
    int wanted = max(int(ceil(pixels)), 1);
    int steps = min(wanted, max(ssrt.maxSteps, 1));
    float shift = steps < wanted ? jitter : 1.0;
    // Equal steps on the screen: a fraction u of the way between the projected ends is the
    // fraction u wA / ((1 - u) wB + u wA) of the 3D segment (w = depth).
    float wA = ortho() ? 1.0 : -o.z, wB = ortho() ? 1.0 : -end.z;
    ivec2 gsize = ivec2(gbufferSize.xy);
    for (int s = 0; s < steps; ++s) {
        float u = (float(s) + shift) / float(steps);
        vec3 q = o + d * (tMax * (u * wA / ((1.0 - u) * wB + u * wA)));
        vec2 f = toPixel(q);
        if (!(f.x >= 0.0 && f.y >= 0.0 && f.x < gbufferSize.x && f.y < gbufferSize.y)) return false;
        ivec2 g = min(ivec2(f), gsize - 1);
        float depth = texelFetch(depthMap, g, 0).r;
        if (!(depth > 0.0)) continue;
        vec2 surface = surfaceAt(g, depth, q);
        float excess = -q.z - surface.x;
        if (excess > surface.y && excess < ssrt.thickness) return true;
    }
    return false;
}

void main() {
    ivec2 gsize = ivec2(gbufferSize.xy);
    ivec2 g = clamp(ivec2(gl_FragCoord.xy * gbufferSize.xy * targetSize.zw), ivec2(0), gsize - 1);
    float depth = texelFetch(depthMap, g, 0).r;
    occlusion = 0.0;
    if (!(depth > 0.0) || !(ssrt.radius > 0.0)) return;   // background, or NaN guard
    vec3 P = reconstructPosition((vec2(g) + 0.5) * gbufferSize.zw, depth);
    vec3 N = texelFetch(normalMap, g, 0).xyz;
    if (!(dot(N, N) > 1e-12)) return;
    N = normalize(N);
    HemisphereFrame frame = hemisphereFrame(N);
    vec3 origin = P + N * (ssrt.originOffset * max(1.0, max(abs(P.x), max(abs(P.y), abs(P.z)))));

    uint pixel = uint(g.x) + uint(g.y) * uint(gsize.x);
    uvec2 rotation = pixelRotation(pixel);
    int rays = clamp(ssrt.rays, 1, 256);
    int hits = 0;
    for (int r = 0; r < rays; ++r) {
        uint index = ssrt.frame * uint(rays) + uint(r);
        vec3 dir = cosineDirection(frame, sequencePoint(rotation, index));
        float jitter = float(hash(index ^ rotation.x) >> 8) * (1.0 / 16777216.0);
        if (occluded(origin, dir, ssrt.radius, jitter)) ++hits;
    }
    occlusion = clamp(ssrt.strength * float(hits) / float(rays), 0.0, 1.0);
}
