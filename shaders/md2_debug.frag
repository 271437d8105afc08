#version 450 core
// Test-only partner of md2_debug.vert: target 0 position, target 1 normal (RGBA32F).
flat in vec3 debugPosition;
flat in vec3 debugNormal;

layout(location = 0) out vec4 outPosition;
layout(location = 1) out vec4 outNormal;

void main() {
    outPosition = vec4(debugPosition, 1.0);
    outNormal = vec4(debugNormal, 1.0);
}
