// MD2 keyframes in textures (layout: engine/scene/CAnimatedMesh.h). Decodes a source
// vertex of a frame and interpolates two frames the way interpolateMd2 does on the CPU:
// p = pa + (pb - pa) * t, n = normalize(na * (1 - t) + nb * t), frame a's normal where
// opposite normals cancel.
#include "slots.glsl"
layout(binding = RTGI_TEX_MD2_FRAMES) uniform sampler2D md2Frames;       // RGBA8: x, y, z, normal index, as bytes / 255
layout(binding = RTGI_TEX_MD2_FRAME_PARAMS) uniform sampler2D md2FrameParams;  // RGBA32F, 2 x frames: (scale, translate) per row
layout(binding = RTGI_TEX_MD2_NORMALS) uniform sampler2D md2Normals;      // RGBA32F, 162 x 1

void md2Decode(uint sourceVertex, uint sourceCount, uint frame, out vec3 p, out vec3 n) {
    int width = textureSize(md2Frames, 0).x;
    int k = int(frame * sourceCount + sourceVertex);
    // Unorm bytes come back as b / 255; times 255 and rounded they are exact again.
    vec4 q = floor(texelFetch(md2Frames, ivec2(k % width, k / width), 0) * 255.0 + 0.5);
    vec3 scale = texelFetch(md2FrameParams, ivec2(0, int(frame)), 0).xyz;
    vec3 translate = texelFetch(md2FrameParams, ivec2(1, int(frame)), 0).xyz;
    p = q.xyz * scale + translate;
    n = texelFetch(md2Normals, ivec2(int(q.w) % 162, 0), 0).xyz;
}

// frames = (frameA, frameB, blend, unused), as Md2Instance::frames.
void md2Interpolate(uint sourceVertex, uint sourceCount, vec4 frames, out vec3 position, out vec3 normal) {
    vec3 pa, na, pb, nb;
    md2Decode(sourceVertex, sourceCount, uint(frames.x), pa, na);
    md2Decode(sourceVertex, sourceCount, uint(frames.y), pb, nb);
    float t = frames.z;
    position = pa + (pb - pa) * t;
    vec3 n = na * (1.0 - t) + nb * t;
    float len = length(n);
    normal = len > 1e-6 ? n / len : na;
}
