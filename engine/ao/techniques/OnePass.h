#pragma once
// A technique that is one full-screen pass over the G-buffer's normal and depth into the raw
// occlusion, with a constant block of its own (ssrt, rtao). A module derives from it, uploads
// its block in update() and, where its shader reads more, binds it in beforeDraw():
//
//     class RTAOTechnique final : public OnePassTechnique {
//     public:
//         explicit RTAOTechnique(const TechniqueServices& s) : OnePassTechnique(s, "rtao", "rtao.frag", sizeof(RTAOConstants)) {}
//         void update(CRenderContext& ctx, const TechniqueFrame& f) override { upload(ctx, rtaoConstants(...)); }
//     };
//
// The program is built when the method is first chosen (addPasses), so a renderer that never
// uses it does not compile it; the pass is timed under `pass`.
#include <cstddef>
#include <string>

#include "ao/techniques/AOTechnique.h"

namespace rtgi::ao {

class OnePassTechnique : public AOTechnique {
public:
    FGResource addPasses(const TechniqueGraph& graph) final;

protected:
    OnePassTechnique(const TechniqueServices& services, std::string pass, std::string fragmentShader,
                     std::size_t constantBytes);
    ~OnePassTechnique() override;

    template <class Constants>
    void upload(render::CRenderContext& ctx, const Constants& k) {
        ctx.updateBuffer(constants_, &k, sizeof k);
    }
    // In the pass, after the G-buffer's textures are bound and before the draw; and after it.
    virtual void beforeDraw(render::CRenderContext&) {}
    virtual void afterDraw(render::CRenderContext&) {}

    TechniqueServices s_;

private:
    std::string pass_, fragmentShader_;
    render::ProgramHandle program_;
    render::PipelineHandle pipeline_;
    render::BufferHandle constants_;
    FGResource normal_, depth_, raw_;
};

} // namespace rtgi::ao
