// Binding slots of every program's uniform blocks and samplers, written once.
//
// Both languages read this file: the shaders #include it and write
// `layout(binding = RTGI_...)`, and the C++ that binds resources includes it
// (engine/scene/SceneConstants.h, CAnimatedMesh.h, the AO passes, CFont) and passes the
// same names to CRenderContext::setUniformBuffer/setShaderResource. So it may hold
// only #define lines and // comments, which GLSL and C++ both accept.
//
// Uniform-block slots (0 .. kMaxUniformSlots-1), texture slots (0 .. kMaxTextureSlots-1)
// and storage-buffer slots (0 .. kMaxStorageSlots-1) are separate ranges; within one program
// no two blocks, no two samplers and no two storage buffers share a slot.
#ifndef RTGI_SLOTS_GLSL
#define RTGI_SLOTS_GLSL

// Uniform blocks. Scene passes (gbuffer*, md2_debug): Frame and Object (include/frame.glsl).
// Every AO pass adds AOView (include/aoparams.glsl) and its own block at RTGI_BLOCK_AO_PASS:
// a technique's constants (include/ssaoparams.glsl, include/haaoparams.glsl,
// include/horizonparams.glsl, include/ssrtparams.glsl, include/rtaoparams.glsl), blur.frag's Blur, denoise.frag's Denoise or temporal.frag's
// Temporal; the composite pass adds Composite.
#define RTGI_BLOCK_FRAME 0
#define RTGI_BLOCK_OBJECT 1
#define RTGI_BLOCK_AO_VIEW 2
#define RTGI_BLOCK_COMPOSITE 3
#define RTGI_BLOCK_AO_PASS 4
#define RTGI_BLOCK_SSAO_PARAMS RTGI_BLOCK_AO_PASS
#define RTGI_BLOCK_HAAO_PARAMS RTGI_BLOCK_AO_PASS
#define RTGI_BLOCK_HORIZON_PARAMS RTGI_BLOCK_AO_PASS
#define RTGI_BLOCK_SSRT_PARAMS RTGI_BLOCK_AO_PASS
#define RTGI_BLOCK_RTAO_PARAMS RTGI_BLOCK_AO_PASS
#define RTGI_BLOCK_BLUR RTGI_BLOCK_AO_PASS
#define RTGI_BLOCK_DENOISE RTGI_BLOCK_AO_PASS
#define RTGI_BLOCK_TEMPORAL RTGI_BLOCK_AO_PASS
// text.vert
#define RTGI_BLOCK_TEXT 0

// Samplers of the scene passes: gbuffer.frag, and the MD2 keyframes of include/md2.glsl
// (gbuffer_md2.vert, md2_debug.vert).
#define RTGI_TEX_DIFFUSE 0
#define RTGI_TEX_MD2_FRAMES 1
#define RTGI_TEX_MD2_FRAME_PARAMS 2
#define RTGI_TEX_MD2_NORMALS 3

// ssao.frag, haao.frag, downsample.frag, fetchbound.frag, horizon.frag, ssrt.frag, rtao.frag,
// hybrid.frag
#define RTGI_TEX_AO_NORMAL 0
#define RTGI_TEX_AO_DEPTH 1
#define RTGI_TEX_AO_NOISE 2
#define RTGI_TEX_AO_COARSE 3
// horizon.frag: the depth MIP chain's atlas of levels 1.. (level 0 is RTGI_TEX_AO_DEPTH)
#define RTGI_TEX_AO_DEPTH_CHAIN 4
// ssao.frag with DEINTERLEAVE 1: the G-buffer depth split into 16 layers (Deinterleave.h)
#define RTGI_TEX_AO_DEPTH_LAYERS 5
// ssrt.frag, hybrid.frag: the bound of the hierarchical march (NearestSurfaceChain.h), its
// level 0 and its atlas of levels 1..
#define RTGI_TEX_AO_NEAREST 6
#define RTGI_TEX_AO_NEAREST_CHAIN 7

// Storage-buffer slots (0 .. kMaxStorageSlots-1), a range of their own.
// include/bvh.glsl: the scene's BVH (engine/bvh/BvhLayout.h), four read-only arrays
// (filled by engine/ao/CSceneRays.h for rtao.frag, by the tests for bvh_trace.comp).
#define RTGI_BUF_BVH_NODES 0
#define RTGI_BUF_BVH_TRIANGLES 1
#define RTGI_BUF_BVH_TOP_NODES 2
#define RTGI_BUF_BVH_INSTANCES 3
// bvh_trace.comp: the rays it traces and what it found.
#define RTGI_BUF_TRACE_RAYS 4
#define RTGI_BUF_TRACE_RESULTS 5
// hybrid.frag: its rays and those it handed to the BVH, counted over the frame.
#define RTGI_BUF_HYBRID_COUNTS 4

// deinterleave.frag and reinterleave.frag (engine/ao/Deinterleave.h)
#define RTGI_TEX_DEINTERLEAVE_SOURCE 0
#define RTGI_TEX_REINTERLEAVE_LAYERS 0

// depthmip.frag
#define RTGI_TEX_DEPTH_MIP_SOURCE 0
// nearestsurface.frag reads the AO normal and depth slots; nearestchain.frag its level 0
#define RTGI_TEX_NEAREST_SOURCE 0

// blur.frag
#define RTGI_TEX_BLUR_INPUT 0
#define RTGI_TEX_BLUR_DEPTH 1

// denoise.frag
#define RTGI_TEX_DENOISE_INPUT 0
#define RTGI_TEX_DENOISE_DEPTH 1
#define RTGI_TEX_DENOISE_NORMAL 2

// temporal.frag
#define RTGI_TEX_TEMPORAL_AO 0
#define RTGI_TEX_TEMPORAL_DEPTH 1
#define RTGI_TEX_TEMPORAL_NORMAL 2
#define RTGI_TEX_TEMPORAL_MOTION 3
#define RTGI_TEX_TEMPORAL_HISTORY 4

// composite.frag
#define RTGI_TEX_COMPOSITE_ALBEDO 0
#define RTGI_TEX_COMPOSITE_NORMAL 1
#define RTGI_TEX_COMPOSITE_DEPTH 2
#define RTGI_TEX_COMPOSITE_AO 3

// upsample.frag (and the composite's joint-bilateral upsample: the composite's own slots)
#define RTGI_TEX_UPSAMPLE_AO 0
#define RTGI_TEX_UPSAMPLE_DEPTH 1
#define RTGI_TEX_UPSAMPLE_NORMAL 2

// text.frag
#define RTGI_TEX_TEXT_ATLAS 0
// image.frag
#define RTGI_TEX_IMAGE 0

#endif
