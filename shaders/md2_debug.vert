#version 450 core
// Test-only: the object-space position and normal the MD2 shader computes for each
// vertex, drawn as one point per vertex at pixel (i % W, i / W) of a W x H target
// (W, H = viewport.xy of the Frame block), for comparison with the CPU reference.
#include "include/frame.glsl"
#include "include/md2.glsl"

layout(location = 0) in uint sourceVertex;
layout(location = 2) in vec2 uv;
layout(location = 11) in vec4 instanceFrames;

flat out vec3 debugPosition;
flat out vec3 debugNormal;

void main() {
    md2Interpolate(sourceVertex, uint(flags.y), instanceFrames, debugPosition, debugNormal);
    int w = int(viewport.x);
    vec2 pixel = vec2(gl_VertexID % w, gl_VertexID / w) + 0.5;
    gl_Position = vec4(pixel * viewport.zw * 2.0 - 1.0, 0.0, 1.0);
    gl_PointSize = 1.0;
}
