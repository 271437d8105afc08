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
// uses it does not compile it; the pass is timed under `pass`. A technique that marches rays
// through the depth buffer (ssrt, the hybrid) passes ScreenBound::Yes: the passes of the
// hierarchical march's bound (ao/NearestSurfaceChain.h) then run before its own, their
// textures are bound at RTGI_TEX_AO_NEAREST and RTGI_TEX_AO_NEAREST_CHAIN, and
// screenBoundLevels() is the depthLevels its shader gets.
#include <cstddef>
#include <memory>
#include <string>

#include "ao/techniques/AOTechnique.h"

namespace rtgi::ao {

class CNearestSurfaceChain;

class OnePassTechnique : public AOTechnique {
public:
    FGResource addPasses(const TechniqueGraph& graph) final;

protected:
    enum class ScreenBound { No, Yes };
    OnePassTechnique(const TechniqueServices& services, std::string pass, std::string fragmentShader,
                     std::size_t constantBytes, ScreenBound bound = ScreenBound::No);
    ~OnePassTechnique() override;

    template <class Constants>
    void upload(render::CRenderContext& ctx, const Constants& k) {
        ctx.updateBuffer(constants_, &k, sizeof k);
    }
    // In the pass, after the G-buffer's textures are bound and before the draw; and after it.
    virtual void beforeDraw(render::CRenderContext&) {}
    virtual void afterDraw(render::CRenderContext&) {}
    // With ScreenBound::Yes, whether these settings march hierarchically (else the bound's
    // passes are left out of the graph; a parameter that turns it off must rebuild).
    virtual bool usesScreenBound(const AOSettings&) const { return true; }
    // Levels of the bound in this graph (1 .. CNearestSurfaceChain::kMaxLevels); 0 when it
    // has none.
    int screenBoundLevels() const { return boundLevels_; }

    TechniqueServices s_;

private:
    std::string pass_, fragmentShader_;
    render::ProgramHandle program_;
    render::PipelineHandle pipeline_;
    render::BufferHandle constants_;
    FGResource normal_, depth_, raw_;
    bool screenBound_ = false;
    std::unique_ptr<CNearestSurfaceChain> bound_;   // made by the first addPasses that marches hierarchically
    FGResource boundLevel0_, boundChain_;
    int boundLevels_ = 0;
};

} // namespace rtgi::ao
