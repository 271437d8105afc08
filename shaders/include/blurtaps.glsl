// The depth-aware Gaussian of the separable AO blur (thesis 3.1.4 step 7), one direction,
// shared by blur.frag and the composite (which does the vertical direction itself when
// the blur is the AO's last stage). A tap on another surface (relative depth difference
// beyond the sharpness) gets no weight, so occlusion does not bleed across silhouettes.
//
// The horizontal pass writes pairs (occlusion, linear depth of the texel's G-buffer
// pixel) into an RG16F target, so the vertical taps read one texel each instead of an AO
// texel and a depth texel: half the fetches. Depth in half precision moves a tap's
// relative depth difference by about 1e-3, its weight by under 1e-4.
#define BLUR_RADIUS 4

float blurWeight(int i, float d, float d0, float sharpness) {
    const float sigma = 2.0;
    float rel = (d - d0) / d0 * sharpness;
    return exp(-float(i * i) / (2.0 * sigma * sigma)) * exp(-rel * rel);
}

// The vertical taps around AO texel p over the horizontal pass's pairs: the blurred
// occlusion (the centre's own where no tap lies on a surface).
float blurPairs(sampler2D pairs, ivec2 p, float sharpness) {
    ivec2 asize = textureSize(pairs, 0);
    vec2 c = texelFetch(pairs, p, 0).rg;
    float d0 = c.g;
    if (!(d0 > 0.0)) return c.r;
    float sum = 0.0, weight = 0.0;
    for (int i = -BLUR_RADIUS; i <= BLUR_RADIUS; ++i) {
        vec2 t = texelFetch(pairs, ivec2(p.x, clamp(p.y + i, 0, asize.y - 1)), 0).rg;
        if (!(t.g > 0.0)) continue;
        float w = blurWeight(i, t.g, d0, sharpness);
        sum += t.r * w;
        weight += w;
    }
    return weight > 0.0 ? sum / weight : c.r;
}
