#version 450 core
#include "include/slots.glsl"
// Hardware-accelerated ambient occlusion, thesis 3.1.5 (after Shanmugam & Arikan 2007).
// Every ND-buffer pixel is a sphere <C, r>; P gathers
//     A(P, n) = sum S_omega(P, C, r) * max(n . PC/|PC|, 0)
//     S_omega = 2 pi (1 - cos(asin(r / |PC|)))   (the cap the sphere subtends)
// mode 0 (near, high frequency): full-resolution pixels within r_far (the AO radius),
//   from a square window or n random pixels within that distance;
// mode 1 (far, low frequency): a coarse (downsampled) ND-buffer, each pixel a larger
//   sphere, gathered out to d_far = r / sin(acos(1 - eps / 2 pi)), the distance beyond
//   which a sphere occludes less than eps; P inside a sphere takes A_psi = 1;
// mode 2: both, added (the thesis's combined AO).
// Fixes, each keeping the method:
//  - cos(asin(x)) is written sqrt(1 - x^2) and x clamped to 1: for |PC| < r asin is
//    undefined (P inside the sphere), and the cap is then the whole hemisphere;
//  - |PC| -> 0 (the pixel itself, or a coincident one) is skipped, not divided by;
//  - the sum is normalised by 1/pi, the cosine-weighted visibility integral's own
//    factor, so A is an occluded fraction, then clamped to [0, 1] (over-occlusion from
//    overlapping spheres, which the thesis notes, saturates instead of overflowing);
//  - a gathered pixel off the screen counts as unoccluded, not as the border pixel
//    (offScreen below), and the near square's grid is jittered per pixel (no bands).
#include "include/aoparams.glsl"
#include "include/haaoparams.glsl"

layout(binding = RTGI_TEX_AO_NORMAL) uniform sampler2D normalMap;
layout(binding = RTGI_TEX_AO_DEPTH) uniform sampler2D depthMap;
layout(binding = RTGI_TEX_AO_NOISE) uniform sampler2D noiseMap;
layout(binding = RTGI_TEX_AO_COARSE) uniform sampler2D coarseMap;     // xyz = view position, w = linear depth (far mode)

in vec2 uv;
out float occlusion;

const float PI = 3.14159265358979;

float capArea(float r, float d) {
    float x = min(r / d, 1.0);
    return 2.0 * PI * (1.0 - sqrt(max(1.0 - x * x, 0.0)));
}

// One occluder sphere; returns its A_psi.
float sphereOcclusion(vec3 P, vec3 N, vec3 C, float r, bool insideIsFull) {
    vec3 PC = C - P;
    float d = length(PC);
    if (d <= 1e-6 * max(-P.z, 1e-6)) return 0.0;
    float cosine = dot(N, PC / d);
    // P inside the sphere: A_psi = 1 (thesis, distant occluders), but only for a sphere in
    // front of P's surface. A coarse sphere of P's own plane contains P too (neighbouring
    // blocks are closer than their radius at grazing angles), and would stamp full
    // occlusion on every plane; it lies on the tangent plane (cosine ~ 0), so it is
    // told apart by the cosine.
    if (insideIsFull && d <= r) return cosine > 0.2 ? 1.0 : 0.0;
    return capArea(r, d) * max(cosine, 0.0) / PI;
}

// A gathered pixel off the screen is unknown and counts as unoccluded (as SSAO's samples
// do). Clamping it to the border instead (as this shader first did) gathered the border
// pixel, P's own neighbour on its own plane, in place of one `stride` pixels away, with
// the weight of stride^2 pixels: its huge cap times the small cosine error of an fp16
// normal summed to full occlusion along the edges of an unoccluded plane seen from
// close (tests/ao/invariants_test.cpp, UnoccludedPlane...).
bool offScreen(ivec2 q, ivec2 size) { return any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size)); }

// Each ND-buffer pixel is the sphere whose cross-section has the pixel's area at its
// depth: r = footprint / sqrt(pi). When only every stride-th pixel is gathered, each
// gathered sphere stands for stride^2 of them (its A_psi is weighted so), which keeps the
// sum an estimate of the thesis's sum over all pixels within r_far.
float nearOcclusion(vec3 P, vec3 N, ivec2 g, float depth, vec3 rnd) {
    float rFar = haao.radius;
    ivec2 gsize = ivec2(gbufferSize.xy);
    float windowPx = clamp(rFar / pixelFootprint(depth), 1.0, 256.0);
    int samples = clamp(haao.samples, 1, 256);
    float sum = 0.0;
    if (haao.neighbourhood == 0) {
        // Square window of side 2 * windowPx on a grid of about `samples` points.
        int side = max(1, int(sqrt(float(samples))));
        float stride = max(1.0, 2.0 * windowPx / float(side));
        float weight = stride * stride;
        // Each grid point is jittered within its cell by the pixel's noise vector: a grid
        // at the same offsets for every pixel put a crease at the same grid distance from
        // a whole row of pixels, which showed as bright and dark bands parallel to every
        // crease (Cornell box golden); jittered, they become the same 4x4 noise as SSAO's,
        // which the blur removes. Still the square of the thesis, one pixel per cell.
        vec2 jitter = clamp(rnd.xy * 0.5, vec2(-0.5), vec2(0.5));
        for (int j = 0; j < side; ++j)
            for (int i = 0; i < side; ++i) {
                vec2 offset = (vec2(i, j) + 0.5 + (stride > 1.0 ? jitter : vec2(0.0))) * stride - windowPx;
                ivec2 q = g + ivec2(round(offset));
                if (offScreen(q, gsize)) continue;
                float qd = texelFetch(depthMap, q, 0).r;
                if (!(qd > 0.0)) continue;
                vec3 C = reconstructPosition((vec2(q) + 0.5) * gbufferSize.zw, qd);
                if (distance(C, P) >= rFar) continue;
                sum += weight * sphereOcclusion(P, N, C, pixelFootprint(qd) / sqrt(PI), false);
            }
    } else {
        // n random pixels within the distance: a golden-angle spiral rotated per pixel
        // (the noise texture), each standing for pi * window^2 / n pixels.
        float angle0 = atan(rnd.y, rnd.x);
        float weight = max(PI * windowPx * windowPx / float(samples), 1.0);
        for (int i = 0; i < samples; ++i) {
            float t = (float(i) + 0.5) / float(samples);
            float a = angle0 + float(i) * 2.39996323;
            vec2 offset = vec2(cos(a), sin(a)) * sqrt(t) * windowPx;
            ivec2 q = g + ivec2(round(offset));
            if (offScreen(q, gsize)) continue;
            float qd = texelFetch(depthMap, q, 0).r;
            if (!(qd > 0.0)) continue;
            vec3 C = reconstructPosition((vec2(q) + 0.5) * gbufferSize.zw, qd);
            if (distance(C, P) >= rFar) continue;
            sum += weight * sphereOcclusion(P, N, C, pixelFootprint(qd) / sqrt(PI), false);
        }
    }
    return sum;
}

// Distant occluders from the coarse buffer: each coarse texel a sphere of its (larger)
// footprint, counted when P lies within its d_far; the gather window is d_far projected
// (d'_far), capped at haao.maxFarPixels coarse pixels. P's own block is skipped: it is P's own
// surface, and P inside it would otherwise count as fully occluded.
float farOcclusion(vec3 P, vec3 N, vec2 puv, float depth) {
    float factor = haao.coarseFactor;
    ivec2 csize = textureSize(coarseMap, 0);
    float eps = clamp(haao.epsilon, 1e-4, 2.0 * PI);
    float farRatio = 1.0 / sin(acos(1.0 - eps / (2.0 * PI)));   // d_far / r
    // d'_far in coarse pixels for a sphere at P's depth: farRatio * r / footprint.
    float windowPx = clamp(farRatio / sqrt(PI), 1.0, haao.maxFarPixels);
    int samples = clamp(haao.samples, 1, 256);
    int side = max(1, int(sqrt(float(samples))));
    float stride = max(1.0, 2.0 * windowPx / float(side));
    float weight = stride * stride;
    ivec2 c0 = ivec2(puv * vec2(csize));
    float sum = 0.0;
    for (int j = 0; j < side; ++j)
        for (int i = 0; i < side; ++i) {
            vec2 offset = (vec2(i, j) + 0.5) * stride - windowPx;
            ivec2 q = c0 + ivec2(round(offset));
            if (q == c0 || offScreen(q, csize)) continue;   // off screen: unoccluded, as above
            vec4 pd = texelFetch(coarseMap, q, 0);
            if (!(pd.w > 0.0)) continue;
            vec3 C = pd.xyz;
            float r = pixelFootprint(pd.w) * factor / sqrt(PI);
            if (distance(C, P) > farRatio * r) continue;
            sum += weight * sphereOcclusion(P, N, C, r, true);
        }
    return sum;
}

void main() {
    ivec2 gsize = ivec2(gbufferSize.xy);
    ivec2 g = clamp(ivec2(gl_FragCoord.xy * gbufferSize.xy * targetSize.zw), ivec2(0), gsize - 1);
    float depth = texelFetch(depthMap, g, 0).r;
    if (!(depth > 0.0)) { occlusion = 0.0; return; }
    vec2 puv = (vec2(g) + 0.5) * gbufferSize.zw;
    vec3 P = reconstructPosition(puv, depth);
    vec3 N = texelFetch(normalMap, g, 0).xyz;
    N = dot(N, N) > 1e-12 ? normalize(N) : vec3(0.0, 0.0, 1.0);
    vec3 rnd = texelFetch(noiseMap, g & 3, 0).xyz * 2.0 - 1.0;
    float a = 0.0;
    if (haao.mode == 0 || haao.mode == 2) a += nearOcclusion(P, N, g, depth, rnd);
    if (haao.mode == 1 || haao.mode == 2) a += farOcclusion(P, N, puv, depth);
    occlusion = clamp(haao.strength * a, 0.0, 1.0);
}
