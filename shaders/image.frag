#version 450 core
#include "include/slots.glsl"
// An uploaded picture drawn over the whole frame (the demo's reference and error views).
// The texture's rows are bottom first, as the frame's; nearest sampling, one texel a pixel.
layout(binding = RTGI_TEX_IMAGE) uniform sampler2D image;
in vec2 uv;
out vec4 fragColor;
void main() {
    fragColor = vec4(texture(image, uv).rgb, 1.0);
}
