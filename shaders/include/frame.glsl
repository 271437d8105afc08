// Per-frame and per-object constants, std140. The C++ mirrors are FrameConstants and
// ObjectConstants in engine/scene/SceneConstants.h: change both together.
#include "slots.glsl"
#define MAX_LIGHTS 8

layout(std140, binding = RTGI_BLOCK_FRAME) uniform Frame {
    mat4 view;
    mat4 projection;
    mat4 viewProjection;
    vec4 cameraPosition;          // world space
    vec4 ambientColor;            // rgb, a = ambient strength
    ivec4 lightCount;             // x
    vec4 lightPositionRange[MAX_LIGHTS];   // world xyz, w = range
    vec4 lightColor[MAX_LIGHTS];           // rgb * intensity
    vec4 viewport;                // width, height, 1/width, 1/height
    vec4 time;                    // x = scene seconds
    mat4 previousProjection;      // the last frame's, for motion vectors
};

layout(std140, binding = RTGI_BLOCK_OBJECT) uniform Object {
    mat4 model;
    mat4 normalMatrix;            // inverse transpose of model's 3x3, padded
    vec4 diffuseOpacity;          // rgb, a = opacity
    vec4 specularShininess;       // rgb, a = Phong exponent
    ivec4 flags;                  // x = has diffuse texture
    mat4 previousModel;           // where model was the last frame (motion vectors)
};
