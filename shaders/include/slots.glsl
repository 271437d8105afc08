// Binding slots of every program's uniform blocks and samplers, written once.
//
// Both languages read this file: the shaders #include it and write
// `layout(binding = RTGI_...)`, and the C++ that binds resources includes it
// (engine/scene/SceneConstants.h, CAnimatedMesh.h, CAORenderer, CFont) and passes the
// same names to CRenderContext::setUniformBuffer/setShaderResource. So it may hold
// only #define lines and // comments, which GLSL and C++ both accept.
//
// Uniform-block slots (0 .. kMaxUniformSlots-1) and texture slots
// (0 .. kMaxTextureSlots-1) are separate ranges; within one program no two blocks and
// no two samplers share a slot.
#ifndef RTGI_SLOTS_GLSL
#define RTGI_SLOTS_GLSL

// Uniform blocks. Scene passes (gbuffer*, md2_debug): Frame and Object; the AO passes add
// AOParams, the composite pass Composite (include/frame.glsl, include/aoparams.glsl).
#define RTGI_BLOCK_FRAME 0
#define RTGI_BLOCK_OBJECT 1
#define RTGI_BLOCK_AO_PARAMS 2
#define RTGI_BLOCK_COMPOSITE 3
// text.vert
#define RTGI_BLOCK_TEXT 0

// Samplers of the scene passes: gbuffer.frag, and the MD2 keyframes of include/md2.glsl
// (gbuffer_md2.vert, md2_debug.vert).
#define RTGI_TEX_DIFFUSE 0
#define RTGI_TEX_MD2_FRAMES 1
#define RTGI_TEX_MD2_FRAME_PARAMS 2
#define RTGI_TEX_MD2_NORMALS 3

// ssao.frag, haao.frag, downsample.frag, fetchbound.frag
#define RTGI_TEX_AO_NORMAL 0
#define RTGI_TEX_AO_DEPTH 1
#define RTGI_TEX_AO_NOISE 2
#define RTGI_TEX_AO_COARSE 3

// blur.frag
#define RTGI_TEX_BLUR_INPUT 0
#define RTGI_TEX_BLUR_DEPTH 1

// composite.frag
#define RTGI_TEX_COMPOSITE_ALBEDO 0
#define RTGI_TEX_COMPOSITE_NORMAL 1
#define RTGI_TEX_COMPOSITE_DEPTH 2
#define RTGI_TEX_COMPOSITE_AO 3

// text.frag
#define RTGI_TEX_TEXT_ATLAS 0
// image.frag
#define RTGI_TEX_IMAGE 0

#endif
