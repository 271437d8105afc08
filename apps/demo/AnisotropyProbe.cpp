#include "AnisotropyProbe.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "core/Error.h"
#include "core/Numbers.h"
#include "render/CRenderContext.h"
#include "render/CShaderSource.h"
#include "slots.glsl"

namespace rtgi::demo {
using namespace render;

std::uint32_t chooseAnisotropy(const AnisotropyCost& cost) {
    if (!cost.measured || !std::isfinite(cost.extraMs())) return 4;
    return cost.extraMs() <= kAnisotropyBudgetMs ? 4 : 1;
}

AnisotropyCost measureAnisotropyCost(CRenderDevice& device, const CResourceManager& resources, std::uint32_t width,
                                     std::uint32_t height) {
    AnisotropyCost cost{.width = width, .height = height, .probeWidth = std::min(width, 256u),
                        .probeHeight = std::min(height, 256u)};
    ProgramDesc pd = loadProgramSources(resources, "fullscreen.vert", "anisotropy_probe.frag");
    pd.label = "anisotropy.probe";
    const ProgramHandle program = device.createProgram(pd);
    if (!program) throw Error("anisotropy_probe.frag", "shader program failed to build");
    PipelineDesc p{.program = program, .label = "anisotropy.probe"};
    p.raster.cull = CullMode::None;
    p.depth.test = Toggle::Off;
    p.depth.write = Toggle::Off;
    const PipelineHandle pipeline = device.createPipeline(p);
    // A 256x256 texture of fine detail (every texel differs from its neighbours), so the
    // filter's extra taps are real reads, with its full mip chain like a material's.
    std::vector<std::uint8_t> texels(256 * 256 * 4);
    for (std::size_t i = 0; i < texels.size(); ++i) texels[i] = std::uint8_t((i * 2654435761u) >> 24);
    const TextureHandle texture = device.createTexture({.width = 256, .height = 256, .mipLevels = kFullMipChain,
                                                        .format = Format::RGBA8, .initialData = texels.data(),
                                                        .label = "anisotropy.probe.texture"});
    auto& ctx = device.context();
    ctx.generateMips(texture);
    const ShaderResourceViewHandle view = device.createShaderResourceView({.texture = texture});
    const TextureHandle target = device.createTexture({.width = cost.probeWidth, .height = cost.probeHeight, .format = Format::RGBA8,
                                                       .bind = Bind::RenderTarget | Bind::ShaderResource,
                                                       .label = "anisotropy.probe.target"});
    const RenderTargetViewHandle rtv = device.createRenderTargetView({.texture = target});
    // The material sampler's settings (CBasicSceneManager) at the two levels.
    SamplerHandle samplers[2];
    for (int s = 0; s < 2; ++s)
        samplers[s] = device.createSampler({.mipFilter = MipFilter::Linear, .maxAnisotropy = s ? 4u : 1u,
                                            .label = s ? "anisotropy.probe.4x" : "anisotropy.probe.1x"});
    std::vector<double> ms[2];
    constexpr int kRounds = 4;   // the first of each level warms caches and shader variants up
    // Wall clock from an idle device to the draw's end (finish()), not timer queries:
    // llvmpipe's timestamps around this lone draw read 0.05 ms at every size where the
    // wall clock read 0.85 ms (256x256, 1x) and 2.5 ms (512x512), and 1-3 ms against
    // 20-90 ms at 4x (an RGBA16F target changed nothing; rtgi-bench's fetch-bound pass,
    // timed alike, agrees with its wall clock: why this draw does not is not known). What
    // the fixed part (submission, the wait) adds to both levels cancels in their difference.
    for (int round = 0; round < kRounds && program && pipeline && rtv; ++round)
        for (int s = 0; s < 2; ++s) {
            ctx.finish();
            const auto start = std::chrono::steady_clock::now();
            ctx.beginRenderPass({.colors = {{.view = rtv}}});
            ctx.setPipeline(pipeline);
            ctx.setShaderResource(RTGI_TEX_DIFFUSE, view, samplers[s]);
            ctx.draw(3);
            ctx.endRenderPass();
            ctx.finish();
            const double t = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
            if (round > 0) ms[s].push_back(t);
        }
    ctx.setShaderResource(RTGI_TEX_DIFFUSE, {});
    if (!ms[0].empty() && !ms[1].empty()) {
        cost.offMs = median(ms[0]);
        cost.fourMs = median(ms[1]);
        cost.measured = true;
    }
    for (SamplerHandle s : samplers) device.destroySampler(s);
    device.destroyRenderTargetView(rtv);
    device.destroyTexture(target);
    device.destroyShaderResourceView(view);
    device.destroyTexture(texture);
    device.destroyPipeline(pipeline);
    device.destroyProgram(program);
    return cost;
}

std::string describeAnisotropy(std::uint32_t level, const AnisotropyCost& cost) {
    std::string out = "anisotropic filtering " + std::to_string(level) + "x";
    if (!cost.measured) return out + " (not measured: the probe did not run)";
    return out + " (4x adds " + formatNumber("%.2f ms", cost.extraMs()) + " a frame at " + std::to_string(cost.width) + "x" +
           std::to_string(cost.height) + "; probe at " + std::to_string(cost.probeWidth) + "x" +
           std::to_string(cost.probeHeight) + ": " + formatNumber("%.2f", cost.offMs) + " against " +
           formatNumber("%.2f ms", cost.fourMs) + "; kept when it adds at most " +
           formatNumber("%.2f ms", kAnisotropyBudgetMs) + ")";
}

} // namespace rtgi::demo
