#pragma once
// What every full-screen AO pass does the same way: its program (the shaders bind their
// blocks and samplers to the slots of shaders/include/slots.glsl themselves), a pipeline
// without depth or culling, and one triangle over the target in a render pass of its own.
//
//     ProgramHandle p = buildFullscreenProgram(device, res, "ssao.frag");
//     PipelineHandle pipe = device.createPipeline(fullscreenPipeline(p, "ssao"));
//     c.ctx.setShaderResource(RTGI_TEX_AO_DEPTH, c.srv(depth), pointSampler);
//     drawFullscreen(c, pipe, c.rtv(target), viewConstants, ssaoConstants);
//
// A pass that turns one texture into a new one (a depth chain, a layer split) in one call:
//
//     FGResource out = addTexturePass(add, "depth.mip", depth, RTGI_TEX_DEPTH_MIP_SOURCE,
//                                     {"ao.depthChain", w, h, Format::RGBA32F}, pipe, viewConstants);
#include <initializer_list>
#include <string>

#include "framegraph/CFrameGraph.h"
#include "ao/techniques/AOTechnique.h"
#include "core/CResourceManager.h"
#include "render/CRenderDevice.h"

namespace rtgi::ao {

// Throws rtgi::Error naming the shaders when the program does not build.
// `defines` ("#define X 1\n") go after each #version line (render/CShaderSource.h).
render::ProgramHandle buildProgram(render::CRenderDevice& device, const CResourceManager& resources, const char* vs,
                                   const char* fs, const std::string& defines = {});
render::ProgramHandle buildFullscreenProgram(render::CRenderDevice& device, const CResourceManager& resources,
                                             const char* fs, const std::string& defines = {});
render::PipelineDesc fullscreenPipeline(render::ProgramHandle program, const char* label);

// Draws into `target` (its contents kept: the triangle covers it) with AOView (`view`) at
// kViewBlock and the pass's own block (`own`, if valid) at kPassBlock. The pass's samplers
// are set before.
void drawFullscreen(FGContext& c, render::PipelineHandle pipeline, render::RenderTargetViewHandle target,
                    render::BufferHandle view, render::BufferHandle own = {});
// The same outside a frame graph's pass (a pass run on demand after the frame).
void drawFullscreen(render::CRenderContext& ctx, render::PipelineHandle pipeline, render::RenderTargetViewHandle target,
                    render::BufferHandle view, render::BufferHandle own = {});
// Into several targets at once (the shader's outputs 0, 1, ... in this order, all one size).
void drawFullscreen(render::CRenderContext& ctx, render::PipelineHandle pipeline,
                    std::initializer_list<render::RenderTargetViewHandle> targets, render::BufferHandle view,
                    render::BufferHandle own = {});

// Adds a pass named `name` that reads `input` at sampler slot `slot` and draws `pipeline`
// over a new target `out` with AOView (`view`); returns the target.
FGResource addTexturePass(const AddPass& add, const std::string& name, FGResource input, std::uint32_t slot,
                          const FGTextureDesc& out, render::PipelineHandle pipeline, render::BufferHandle view);

// A dynamic uniform buffer of `size` bytes.
render::BufferHandle createConstantBuffer(render::CRenderDevice& device, std::size_t size, const char* label);

} // namespace rtgi::ao
