#version 450 core
#include "include/slots.glsl"
// Coverage from the glyph atlas (R8) times the quad's colour; blended over the frame.
// Panels point their texcoords at the atlas's solid texel.
layout(binding = RTGI_TEX_TEXT_ATLAS) uniform sampler2D atlas;
in vec2 uv;
in vec4 tint;
out vec4 fragColor;
void main() {
    float coverage = texture(atlas, uv).r;
    fragColor = vec4(tint.rgb, tint.a * coverage);
}
