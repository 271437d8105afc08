#version 450 core
// The anisotropy probe (apps/demo/AnisotropyProbe.h): one texture read a pixel whose
// footprint is 8 times longer than wide, as on a floor seen at a grazing angle, so that
// 4x anisotropic filtering takes all its extra samples on every pixel.
#include "include/slots.glsl"
layout(binding = RTGI_TEX_DIFFUSE) uniform sampler2D probeTexture;
in vec2 uv;
out vec4 color;
void main() { color = texture(probeTexture, uv * vec2(4.0, 32.0)); }
