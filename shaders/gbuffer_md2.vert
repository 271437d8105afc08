#version 450 core
// G-buffer pass for MD2 models: keyframes interpolated here, one instanced draw per mesh.
// Writes what gbuffer.vert writes, so gbuffer.frag serves both. The instance's model-view
// comes multiplied on the CPU in double precision, as the static path's does.
#include "include/frame.glsl"
#include "include/md2.glsl"

layout(location = 0) in uint sourceVertex;
layout(location = 2) in vec2 uv;
layout(location = 4) in mat4 instanceModelView;      // locations 4..7
layout(location = 8) in vec4 instanceNormal0;
layout(location = 9) in vec4 instanceNormal1;
layout(location = 10) in vec4 instanceNormal2;
layout(location = 11) in vec4 instanceFrames;        // frameA, frameB, blend
layout(location = 12) in mat4 instancePreviousModelView;   // locations 12..15: the last frame's
layout(location = 3) in vec4 instancePreviousFrames;

out vec3 viewPosition;
out vec3 viewNormal;
out vec2 texcoord;
#if MOTION   // set by CAORenderer: the frame has a motion target (gbuffer.vert)
out vec4 currentClip;
out vec4 previousClip;
out float previousDepth;
#endif

void main() {
    vec3 p, n;
    md2Interpolate(sourceVertex, uint(flags.y), instanceFrames, p, n);
    vec4 vp = instanceModelView * vec4(p, 1.0);
    viewPosition = vp.xyz;
    viewNormal = mat3(instanceNormal0.xyz, instanceNormal1.xyz, instanceNormal2.xyz) * n;
    texcoord = uv;
    gl_Position = projection * vp;
#if MOTION
    currentClip = gl_Position;
    // The last frame's pose: its keyframes interpolated, through its model-view.
    vec3 pp = p;
    if (instancePreviousFrames != instanceFrames) {
        vec3 pn;
        md2Interpolate(sourceVertex, uint(flags.y), instancePreviousFrames, pp, pn);
    }
    vec4 before = instancePreviousModelView * vec4(pp, 1.0);
    previousClip = previousProjection * before;
    previousDepth = -before.z;
#endif
}
