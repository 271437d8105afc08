#version 450 core
#include "include/slots.glsl"
// Overlay text and panels (CFont): quads in pixels, top-left origin, y down.
layout(std140, binding = RTGI_BLOCK_TEXT) uniform Text {
    vec4 screen;   // xy = target size in pixels
};
layout(location = 0) in vec2 position;
layout(location = 1) in vec2 texcoord;
layout(location = 2) in vec4 colour;
out vec2 uv;
out vec4 tint;
void main() {
    uv = texcoord;
    tint = colour;
    vec2 ndc = position / screen.xy * 2.0 - 1.0;
    gl_Position = vec4(ndc.x, -ndc.y, 0.0, 1.0);
}
