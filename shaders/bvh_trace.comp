#version 450 core
// One ray per invocation through the scene's BVH (include/bvh.glsl): whether anything lies
// on the segment, and the nearest hit. What tests/bvh/bvh_gpu_test.cpp checks the shader's
// walk with, against Embree; also a tool for any caller with rays of its own.
#include "include/slots.glsl"
#include "include/bvh.glsl"

layout(local_size_x = 64) in;

struct TraceRay {
    vec4 originNear;   // xyz origin, w tnear
    vec4 dirFar;       // xyz direction (any length: t is in units of it), w tfar
};
struct TraceResult {
    uint occluded;     // 1: bvhOccluded
    uint hit;          // 1: bvhIntersect found a hit; then:
    float t;
    uint triangle;
    uint instance;
    uint pad[3];
};
layout(std430, binding = RTGI_BUF_TRACE_RAYS) readonly buffer TraceRays { TraceRay rays[]; };
layout(std430, binding = RTGI_BUF_TRACE_RESULTS) writeonly buffer TraceResults { TraceResult results[]; };

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= uint(rays.length()) || i >= uint(results.length())) return;
    vec3 o = rays[i].originNear.xyz, d = rays[i].dirFar.xyz;
    float tnear = rays[i].originNear.w, tfar = rays[i].dirFar.w;
    TraceResult r;
    r.occluded = bvhOccluded(o, d, tnear, tfar) ? 1u : 0u;
    float t;
    uint triangle, instance;
    r.hit = bvhIntersect(o, d, tnear, tfar, t, triangle, instance) ? 1u : 0u;
    r.t = t;
    r.triangle = triangle;
    r.instance = instance;
    r.pad = uint[3](0u, 0u, 0u);
    results[i] = r;
}
