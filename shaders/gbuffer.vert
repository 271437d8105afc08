#version 450 core
// G-buffer pass. `model` holds model-view here: the CPU multiplies view * model in double
// precision, so a scene a million units from the origin keeps centimetre detail in eye
// space (a float world position there is only good to 1/16 unit).
// MOTION (0 or 1, set by CAORenderer): whether the frame has a motion target (temporal AO).
// Without one the last pose is neither computed nor interpolated: on a CPU rasterizer every
// varying costs per fragment.
#include "include/frame.glsl"

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;

out vec3 viewPosition;
out vec3 viewNormal;
out vec2 texcoord;
#if MOTION
out vec4 currentClip;
out vec4 previousClip;
out float previousDepth;
#endif

void main() {
    vec4 vp = model * vec4(position, 1.0);
    viewPosition = vp.xyz;
    viewNormal = mat3(normalMatrix) * normal;
    texcoord = uv;
    gl_Position = projection * vp;
#if MOTION
    currentClip = gl_Position;
    vec4 before = previousModel * vec4(position, 1.0);
    previousClip = previousProjection * before;
    previousDepth = -before.z;
#endif
}
