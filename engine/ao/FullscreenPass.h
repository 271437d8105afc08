#pragma once
// What every full-screen AO pass does the same way: its program (the scene's blocks, AOView,
// Composite and the pass's own block bound to their slots, AOConstants.h), a pipeline
// without depth or culling, and the draw of one triangle over the target.
//
//     ProgramHandle p = buildFullscreenProgram(device, res, "ssao.frag", {"normalMap", "depthMap"}, "SSAOParams");
//     PipelineHandle pipe = device.createPipeline(fullscreenPipeline(p, "ssao"));
//     drawFullscreen(c, pipe, c.rtv(target), viewConstants, ssaoConstants);
#include <initializer_list>
#include <string>

#include "ao/CFrameGraph.h"
#include "core/CResourceManager.h"
#include "render/CRenderDevice.h"

namespace rtgi::ao {

// Throws rtgi::Error naming the shaders when the program does not build. `ownBlock`: the
// name of the pass's own uniform block (slot kPassBlock), or null.
render::ProgramHandle buildProgram(render::CRenderDevice& device, const CResourceManager& resources, const char* vs,
                                   const char* fs, std::initializer_list<const char*> textures,
                                   const char* ownBlock = nullptr);
render::ProgramHandle buildFullscreenProgram(render::CRenderDevice& device, const CResourceManager& resources,
                                             const char* fs, std::initializer_list<const char*> textures,
                                             const char* ownBlock = nullptr);
render::PipelineDesc fullscreenPipeline(render::ProgramHandle program, const char* label);

// Binds AOView (`view`) and the pass's own block (`own`, if valid) and draws into `target`.
void drawFullscreen(FGContext& c, render::PipelineHandle pipeline, render::RenderTargetViewHandle target,
                    render::BufferHandle view, render::BufferHandle own = {});

// A dynamic uniform buffer of `size` bytes.
render::BufferHandle createConstantBuffer(render::CRenderDevice& device, std::size_t size, const char* label);

} // namespace rtgi::ao
