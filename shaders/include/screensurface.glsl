// The surface a screen-space ray's depth sample is compared with: the screen-space limit's
// rule (engine/reference/ScreenSpaceLimit.h), shared by the march (include/screenrays.glsl)
// and the pass that bounds it per pixel for the hierarchical march (nearestsurface.frag).
// Needs include/aoparams.glsl and the samplers normalMap and depthMap (the G-buffer's).
//
// The surface of the pixel a sample lands in is its tangent plane (its position and normal),
// cut by the eye ray through the sample, so a plane never occludes itself, however slanted.
#ifndef RTGI_SCREENSURFACE_GLSL
#define RTGI_SCREENSURFACE_GLSL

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

// A lower bound on surfaceAt(g, depth, q).x for every q whose eye ray crosses pixel g: what
// the hierarchical march (include/screenrays.glsl) may skip a pixel by. A sample nearer the
// camera than this cannot be behind g's surface, so it neither hits nor passes behind it.
// The tangent plane's depth along the eye rays through a pixel is a ratio of linear functions
// of the screen position, so over the pixel's square it is least at a corner, unless the
// plane turns edge-on inside the pixel (the denominator changes sign): then only the ratio
// rule bounds it. Background: no surface, an infinite bound.
const float NO_SURFACE = 1e30;

float nearestSurfaceInPixel(ivec2 g, float depth) {
    if (!(depth > 0.0)) return NO_SURFACE;
    vec3 n = texelFetch(normalMap, g, 0).xyz;
    if (!(dot(n, n) > 1e-12)) return depth;
    n = normalize(n);
    vec3 P = reconstructPosition((vec2(g) + 0.5) * gbufferSize.zw, depth);
    float c = dot(n, P);
    // surfaceAt trusts a plane landing beyond depth * lowest, else it uses the pixel's depth.
    float lowest = ortho() ? 1.0 - MAX_PLANE_RATIO : 1.0 / MAX_PLANE_RATIO;
    if (ortho() && !(abs(n.z) > EDGE_ON_COSINE)) return depth;
    float cornerMin = NO_SURFACE;
    float firstSign = 0.0;
    for (int corner = 0; corner < 4; ++corner) {
        vec2 uv = (vec2(g) + vec2(corner & 1, corner >> 1)) * gbufferSize.zw;
        vec3 q = reconstructPosition(uv, 1.0);   // perspective: the corner's eye ray at depth 1
        if (ortho()) {
            cornerMin = min(cornerMin, (n.x * q.x + n.y * q.y - c) / n.z);
            continue;
        }
        float denom = dot(n, q);
        if (corner == 0) firstSign = sign(denom);
        if (!(abs(denom) > 1e-20) || sign(denom) != firstSign) return min(depth, depth * lowest);
        cornerMin = min(cornerMin, c / denom);
    }
    return min(depth, max(depth * lowest, cornerMin));
}

#endif
