// The joint-bilateral upsample of a half-resolution AO buffer to a full-resolution pixel,
// shared by the composite and upsample.frag (the full-resolution AO for readers).
// Needs include/aoparams.glsl first.
//
// Half-resolution AO texel q was computed at G-buffer pixel 2q + 1 (the passes map a
// target pixel to the G-buffer pixel under its centre). A full-resolution pixel takes
// the 4 texels around it, each weighted by
//  - its bilinear weight (pixel 2q + 1 gets its own texel alone),
//  - plane distance: how far the texel's G-buffer point lies off this pixel's tangent
//    plane, in pixel footprints (a slanted floor keeps full weight, a wall behind a
//    box's edge gets none),
//  - normal agreement: pow(max(dot(N, Nq), 0), 16), so a crease does not smear.
// Texels without a surface get no weight. Where all four weights vanish (a thin sliver
// none of the texels saw) the texel whose point lies nearest the plane is taken.

vec3 upsampleTexelPoint(sampler2D depthMap, ivec2 gp, out float depth) {
    depth = texelFetch(depthMap, gp, 0).r;
    return reconstructPosition((vec2(gp) + 0.5) * gbufferSize.zw, depth);
}

// g: the full-resolution pixel; P, N: its view-space point and unit normal.
float upsampleOcclusion(sampler2D aoMap, sampler2D depthMap, sampler2D normalMap, ivec2 g, vec3 P, vec3 N) {
    ivec2 asize = textureSize(aoMap, 0);
    ivec2 gsize = ivec2(gbufferSize.xy);
    vec2 s = (vec2(g) - 1.0) * 0.5;              // in texel units: texel q sits at 2q + 1
    ivec2 q0 = ivec2(floor(s));
    vec2 f = s - vec2(q0);
    float footprint = pixelFootprint(-P.z);
    float sum = 0.0, weight = 0.0;
    float bestDistance = 1e30, best = 0.0;
    for (int k = 0; k < 4; ++k) {
        ivec2 o = ivec2(k & 1, k >> 1);
        ivec2 q = clamp(q0 + o, ivec2(0), asize - 1);
        ivec2 gq = clamp(q * 2 + 1, ivec2(0), gsize - 1);
        float dq;
        vec3 Pq = upsampleTexelPoint(depthMap, gq, dq);
        if (!(dq > 0.0)) continue;
        float a = texelFetch(aoMap, q, 0).r;
        float distance = abs(dot(N, Pq - P)) / footprint;
        if (distance < bestDistance) { bestDistance = distance; best = a; }
        vec4 nq = texelFetch(normalMap, gq, 0);
        float agree = max(dot(N, nq.xyz), 0.0);
        agree *= agree; agree *= agree; agree *= agree; agree *= agree;   // ^16
        float tolerance = 1.0 + 0.25 * length(vec2(gq - g));
        float plane = distance / tolerance;
        float bilinear = (o.x == 1 ? f.x : 1.0 - f.x) * (o.y == 1 ? f.y : 1.0 - f.y);
        float w = bilinear * agree * exp(-plane * plane);
        sum += a * w;
        weight += w;
    }
    return weight > 1e-4 ? sum / weight : best;
}
