#version 330 core
// Forward Phong shading: ambient + point lights. The AO passes replace the ambient term's
// visibility; this pass is what "--method none" shows.
#include "include/frame.glsl"
#include "include/phong.glsl"

in vec3 worldPosition;
in vec3 worldNormal;
in vec2 texcoord;

uniform sampler2D diffuseMap;

out vec4 fragColor;

void main() {
    vec3 N = normalize(worldNormal);
    vec3 V = normalize(cameraPosition.xyz - worldPosition);
    if (!gl_FrontFacing) N = -N;   // two-sided surfaces light from the side seen
    vec3 albedo = diffuseOpacity.rgb;
    if (flags.x != 0) albedo *= texture(diffuseMap, texcoord).rgb;
    // The ambient term uses the diffuse albedo, not the file's Ka: many real files set
    // Ka to 0 or 1 arbitrarily, and AO is read on the ambient term.
    vec3 color = ambientColor.rgb * ambientColor.a * albedo;
    color += phongDirect(worldPosition, N, V, albedo, specularShininess.rgb, specularShininess.a);
    fragColor = vec4(color, 1.0);
}
