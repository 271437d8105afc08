#version 450 core
// G-buffer pass. `model` holds model-view here: the CPU multiplies view * model in double
// precision, so a scene a million units from the origin keeps centimetre detail in eye
// space (a float world position there is only good to 1/16 unit).
#include "include/frame.glsl"

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;

out vec3 viewPosition;
out vec3 viewNormal;
out vec2 texcoord;
out vec4 currentClip;
out vec4 previousClip;
out float previousDepth;

void main() {
    vec4 vp = model * vec4(position, 1.0);
    viewPosition = vp.xyz;
    viewNormal = mat3(normalMatrix) * normal;
    texcoord = uv;
    gl_Position = projection * vp;
    currentClip = gl_Position;
    vec4 before = previousModel * vec4(position, 1.0);
    previousClip = previousProjection * before;
    previousDepth = -before.z;
}
