// The rays ssrt.frag and rtao.frag cast from a pixel: cosine-weighted directions about its
// normal, each pixel walking its own R2 low-discrepancy sequence (Roberts 2018) rotated by a
// hash of the pixel, `rays` points a frame. Frames 0..k-1 together are k * rays well-spread
// rays, so an accumulation of frames converges to the integral the reference estimates.
//
//     HemisphereFrame f = hemisphereFrame(N);
//     uvec2 rotation = pixelRotation(pixelIndex);
//     for (int r = 0; r < rays; ++r) {
//         uint index = frame * uint(rays) + uint(r);
//         vec3 dir = cosineDirection(f, sequencePoint(rotation, index));
//     }

const float HEMISPHERE_TWO_PI = 6.28318531;
// R2's generators as 32-bit fractions (the plastic number's 1/g and 1/g^2).
const uvec2 R2_STEP = uvec2(3242174889u, 2447445413u);

// A well-mixed 32-bit hash (lowbias32, Wellons).
uint hash(uint x) {
    x ^= x >> 16; x *= 0x7feb352du;
    x ^= x >> 15; x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

// A frame around the unit normal n (Duff et al. 2017: continuous, no normalisation).
struct HemisphereFrame {
    vec3 t, b, n;
};
HemisphereFrame hemisphereFrame(vec3 n) {
    float sgn = n.z >= 0.0 ? 1.0 : -1.0;
    float a = -1.0 / (sgn + n.z), c = n.x * n.y * a;
    HemisphereFrame f;
    f.t = vec3(1.0 + sgn * n.x * n.x * a, sgn * c, -sgn * n.x);
    f.b = vec3(c, sgn + n.y * n.y * a, -n.y);
    f.n = n;
    return f;
}

// The rotation of pixel `pixel`'s sequence (its index in the G-buffer, row by row).
uvec2 pixelRotation(uint pixel) {
    return uvec2(hash(pixel * 2u + 1u), hash(pixel * 2u + 2u));
}

// Point `index` of the rotated sequence, in [0, 1)^2; the sequence's period is 2^32.
vec2 sequencePoint(uvec2 rotation, uint index) {
    return vec2(rotation + index * R2_STEP) * (1.0 / 4294967296.0);
}

// Cosine-weighted: a uniform point of the unit disc lifted onto the hemisphere about f.n.
vec3 cosineDirection(HemisphereFrame f, vec2 xi) {
    float radial = sqrt(xi.x), phi = HEMISPHERE_TWO_PI * xi.y;
    return f.t * (radial * cos(phi)) + f.b * (radial * sin(phi)) + f.n * sqrt(max(0.0, 1.0 - xi.x));
}
