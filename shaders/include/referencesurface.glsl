// A pixel's surface as the ray-traced reference takes it (apps/tradeoff/ViewReference.h), for
// the passes that trace the scene (rtao.frag, hybrid.frag). Needs include/aoparams.glsl,
// include/bvh.glsl and the G-buffer samplers normalMap and depthMap.
//
// P from the G-buffer's depth at the pixel centre; N the geometric normal of the nearest
// triangle along the eye ray through that centre at or beyond 99% of that depth, turned
// towards the camera. The G-buffer's normal is the interpolated shading normal: rays about it
// enter the surface wherever it bends away from the triangle's, so it is used only where the
// eye ray finds nothing (a silhouette pixel the rasteriser covered and the ray just missed).
// Rays leave from P + eps N and start at t = eps, eps = offset * max(1, |P|inf).
struct ReferenceSurface {
    vec3 position, normal, origin;
    float eps;
};

vec3 referenceNormal(ivec2 g, float depth, vec3 P) {
    bool ortho = projectionScale.z > 0.5;
    vec2 ndc = ((vec2(g) + 0.5) * gbufferSize.zw) * 2.0 - 1.0;
    vec3 origin = ortho ? vec3(P.xy, 0.0) : vec3(0.0);
    vec3 dir = ortho ? vec3(0.0, 0.0, -1.0) : vec3(ndc / projectionScale.xy, -1.0);   // t = depth
    BvhHit hit;
    if (bvhNearest(origin, dir, 0.99 * depth, 1e30, hit)) {
        vec3 n = bvhHitNormal(hit);
        return dot(n, dir) > 0.0 ? -n : n;
    }
    return texelFetch(normalMap, g, 0).xyz;
}

// False for a background pixel or one without a usable normal (a degenerate triangle, a NaN).
bool referenceSurface(ivec2 g, float offset, out ReferenceSurface s) {
    float depth = texelFetch(depthMap, g, 0).r;
    s.position = s.normal = s.origin = vec3(0.0);
    s.eps = 0.0;
    if (!(depth > 0.0)) return false;
    vec3 P = reconstructPosition((vec2(g) + 0.5) * gbufferSize.zw, depth);
    vec3 N = referenceNormal(g, depth, P);
    if (!(dot(N, N) > 1e-30)) return false;
    s.position = P;
    s.normal = normalize(N);
    s.eps = offset * max(1.0, max(abs(P.x), max(abs(P.y), abs(P.z))));
    s.origin = P + s.normal * s.eps;
    return true;
}
