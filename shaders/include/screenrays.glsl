// Rays marched through the depth buffer, seen as a height field: the screen-space limit's
// own algorithm (engine/reference/ScreenSpaceLimit.h), shared by ssrt.frag (which trusts the
// screen's answer) and hybrid.frag (which hands what the screen cannot answer to the BVH).
// Needs include/aoparams.glsl and the samplers normalMap and depthMap (the G-buffer's).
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

// The ray o + t d, t in [0, len]: SCREEN_HIT, SCREEN_CLEAR or SCREEN_UNKNOWN (above).
// `jitter` in [0, 1) places the samples of a ray that has more pixels than maxSteps.
int marchScreen(vec3 o, vec3 d, float len, float thickness, int maxSteps, float jitter) {
    float tMax = visibleLength(o, d, len);
    if (!(tMax > 0.0)) return SCREEN_UNKNOWN;
    int answer = tMax < len ? SCREEN_UNKNOWN : SCREEN_CLEAR;
    vec3 end = o + d * tMax;
    float pixels = length(toPixel(end) - toPixel(o));
    int wanted = max(int(ceil(pixels)), 1);
    int steps = min(wanted, max(maxSteps, 1));
    float shift = steps < wanted ? jitter : 1.0;
    // Equal steps on the screen: a fraction u of the way between the projected ends is the
    // fraction u wA / ((1 - u) wB + u wA) of the 3D segment (w = depth).
    float wA = ortho() ? 1.0 : -o.z, wB = ortho() ? 1.0 : -end.z;
    ivec2 gsize = ivec2(gbufferSize.xy);
    for (int s = 0; s < steps; ++s) {
        float u = (float(s) + shift) / float(steps);
        vec3 q = o + d * (tMax * (u * wA / ((1.0 - u) * wB + u * wA)));
        vec2 f = toPixel(q);
        if (!(f.x >= 0.0 && f.y >= 0.0 && f.x < gbufferSize.x && f.y < gbufferSize.y)) return SCREEN_UNKNOWN;
        ivec2 g = min(ivec2(f), gsize - 1);
        float depth = texelFetch(depthMap, g, 0).r;
        if (!(depth > 0.0)) continue;
        vec2 surface = surfaceAt(g, depth, q);
        float excess = -q.z - surface.x;
        if (excess > surface.y && excess < thickness) return SCREEN_HIT;
        if (excess >= thickness) answer = SCREEN_UNKNOWN;
    }
    return answer;
}

