#version 330 core
// Forward pass: world-space position and normal for Phong lighting.
#include "include/frame.glsl"

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;

out vec3 worldPosition;
out vec3 worldNormal;
out vec2 texcoord;

void main() {
    vec4 wp = model * vec4(position, 1.0);
    worldPosition = wp.xyz;
    worldNormal = mat3(normalMatrix) * normal;
    texcoord = uv;
    gl_Position = viewProjection * wp;
}
