// One à-trous level of the edge-aware denoise (denoise.frag says what it weighs and why),
// shared by denoise.frag and the composite, which does the last level itself where the
// denoise is the AO's last stage at full resolution. Needs include/aoparams.glsl first.

ivec2 denoiseGBufferPixel(ivec2 q, ivec2 asize, ivec2 gsize) {
    return clamp(ivec2((vec2(q) + 0.5) * gbufferSize.xy / vec2(asize)), ivec2(0), gsize - 1);
}

// The filtered occlusion of AO texel p: taps `step` texels apart, planeTolerance in
// centre footprints.
float denoiseTaps(sampler2D aoMap, sampler2D depthMap, sampler2D normalMap, ivec2 p, int step, float planeTolerance) {
    ivec2 gsize = ivec2(gbufferSize.xy);
    ivec2 asize = textureSize(aoMap, 0);
    float centre = texelFetch(aoMap, p, 0).r;
    ivec2 g = denoiseGBufferPixel(p, asize, gsize);
    float d0 = texelFetch(depthMap, g, 0).r;
    if (!(d0 > 0.0)) return centre;
    vec3 P0 = reconstructPosition((vec2(g) + 0.5) * gbufferSize.zw, d0);
    // gbuffer.frag writes unit normals; a tap's is dotted as stored (fp16: within 1e-3).
    vec3 N0 = texelFetch(normalMap, g, 0).xyz;
    N0 = dot(N0, N0) > 1e-12 ? normalize(N0) : vec3(0.0, 0.0, 1.0);
    float planeP0 = dot(P0, N0);
    // One AO pixel spans this many G-buffer pixels (2 at half resolution).
    float aoPixel = gbufferSize.x / float(asize.x);
    float tolerance = planeTolerance * pixelFootprint(d0) * aoPixel;
    const float kernel[2] = float[2](0.5, 0.25);
    float sum = 0.0, weight = 0.0;
    for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x) {
            ivec2 q = p + ivec2(x, y) * step;
            if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, asize))) continue;
            ivec2 qg = denoiseGBufferPixel(q, asize, gsize);
            float d = texelFetch(depthMap, qg, 0).r;
            if (!(d > 0.0)) continue;
            vec3 P = reconstructPosition((vec2(qg) + 0.5) * gbufferSize.zw, d);
            float plane = abs(dot(P, N0) - planeP0) / (tolerance * (1.0 + 0.25 * float(step) * length(vec2(x, y))));
            // pow(max(dot, 0), 32) as five squarings.
            float wn = max(dot(N0, texelFetch(normalMap, qg, 0).xyz), 0.0);
            wn *= wn; wn *= wn; wn *= wn; wn *= wn; wn *= wn;
            float w = kernel[abs(x)] * kernel[abs(y)] * wn * exp(-plane * plane);
            sum += texelFetch(aoMap, q, 0).r * w;
            weight += w;
        }
    return weight > 0.0 ? sum / weight : centre;
}
