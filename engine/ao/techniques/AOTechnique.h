#pragma once
// The shape every AO technique has. CAORenderer draws the G-buffer, hands it to the
// technique of the chosen method, and blurs and composites what the technique returns;
// the technique adds its own passes and resources to the frame graph, owns its shaders
// and its constant block, and declares its parameters (ParameterSpec).
//
// A module (techniques/<Name>Technique.cpp) defines one TechniqueModule, kModule_<name>,
// that TechniqueList.h's rows name:
//
//     extern const TechniqueModule kModule_ssao = {
//         .name = "ssao", .parameters = kParameters, .passes = kPasses,
//         .sweeps = kSweeps, .benchmarks = kBenchmarks, .create = createTechnique<SSAOTechnique>};
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ao/AOConstants.h"
#include "ao/AOSettings.h"
#include "framegraph/CFrameGraph.h"
#include "ao/techniques/ParameterSpec.h"
#include "core/CResourceManager.h"

namespace rtgi::ao {

class CSceneRays;

// What the renderer lends every technique for its life.
struct TechniqueServices {
    render::CRenderDevice& device;
    const CResourceManager& resources;
    render::ShaderResourceViewHandle noise;   // 4x4 random unit vectors (RGBA8, xyz * 0.5 + 0.5)
    render::SamplerHandle pointSampler, linearSampler;
    render::BufferHandle view;                // AOView for targets of the AO buffer's size
};

// A pass added through this is timed like the renderer's own (passTimesMs).
using AddPass = std::function<void(const std::string& name, std::function<void(FGBuilder&)> setup,
                                   std::function<void(FGContext&)> execute)>;

// What a technique builds on: the G-buffer and the sizes of the frame.
struct TechniqueGraph {
    const AOSettings& settings;   // sanitised
    int variant;                  // the row's variant (TechniqueList.h)
    FGResource normal, depth;     // G-buffer: view normals (RGBA16F/32F), linear depth (R32F, 0 = none)
    std::uint32_t width, height;  // of the G-buffer
    std::uint32_t aoWidth, aoHeight;
    AddPass addPass;
};

// What a technique's constants are made of each frame.
struct TechniqueFrame {
    const AOSettings& settings;
    int variant;
    const AOViewConstants& view;  // the AO-sized view block (the renderer uploads it)
    // Frames since the temporal history began (0 on the first frame after a reset, a
    // rebuild or a resize): a technique that varies its pattern per frame (rotates its
    // samples) keys it on this, so frame N of an accumulation is the same every run.
    std::uint64_t frameIndex;
    // Whether the renderer accumulates over frames (settings.temporalOn()): a technique
    // whose pattern is fixed otherwise may vary it per frame then.
    bool temporal = false;
    // The scene's BVH on the GPU (CSceneRays.h: bind() it in the pass), for modules that
    // trace the scene (TechniqueModule::tracesScene); null for the others.
    const CSceneRays* sceneRays = nullptr;
};

class AOTechnique {
public:
    virtual ~AOTechnique() = default;
    // Adds the passes that turn the G-buffer into raw occlusion; returns that resource
    // (R16F, aoWidth x aoHeight, 0 unoccluded .. 1 occluded), which the blur and the
    // composite read.
    virtual FGResource addPasses(const TechniqueGraph& graph) = 0;
    // Uploads this frame's constants (called before the graph executes).
    virtual void update(render::CRenderContext& ctx, const TechniqueFrame& frame) = 0;
    // Resources of the last build besides the result, for tests that check them (HAAO's
    // coarse buffer); empty by default.
    virtual std::vector<FGResource> intermediates() const { return {}; }
    // The bent normals of the last build (RGBA16F, aoWidth x aoHeight: view-space unit
    // direction, w 1 where there is a surface), for techniques and settings that make them;
    // invalid otherwise. The renderer keeps the resource alive (a graph output).
    virtual FGResource bentNormals() const { return {}; }
    // For a technique that casts rays into the scene: how many its last frame cast and how
    // many of those went to the BVH (the hybrid); nothing for the others. Reads back.
    struct RayCounts {
        std::uint64_t cast = 0, traced = 0;
    };
    virtual std::optional<RayCounts> rayCounts(render::CRenderContext&) { return std::nullopt; }
};

// One configuration that tests, benchmarks and rtgi-tradeoff sweep.
struct SweepCase {
    int variant;
    std::string_view key;          // rtgi-tradeoff's method key ("haao-near-square")
    std::string_view name;         // test and table name ("HAAONearSquare")
    std::string_view setKey;       // a parameter this case fixes (empty: none) ...
    float setValue = 0;            // ... to this value
    std::array<int, 3> tradeoffSamples{};   // sample counts rtgi-tradeoff sweeps (0: unused)
    // The case's default strength (AOSettings::strength), as rtgi-tradeoff's fit found it;
    // tests/tradeoff holds it equal to docs/tradeoff/fitted-defaults.json.
    float strength = 1.0f;
};

// One row of rtgi-bench's frame benchmarks.
struct BenchmarkCase {
    int variant;
    std::string_view name;         // "SSAO16", "HAAOFar"
    int samples;
    bool blur = false;
    std::string_view setKey = {};   // a parameter this row fixes (SSRT4Linear: hierarchicalDepth off) ...
    float setValue = 0.0f;          // ... at this value
};

struct TechniqueModule {
    std::string_view name;
    std::span<const ParameterSpec> parameters;
    std::span<const std::string_view> passes;   // its timed passes' names (their sum is its AO cost)
    std::span<const SweepCase> sweeps;
    std::span<const BenchmarkCase> benchmarks;
    std::unique_ptr<AOTechnique> (*create)(const TechniqueServices& services);
    // Whether the edge-aware denoise and the temporal accumulation are on when the
    // settings leave them unset (AOSettings::denoiseOn/temporalOn): for techniques whose
    // raw output is noisy by design and varies per frame.
    bool denoisedByDefault = false;
    // Whether its passes trace the scene's triangles: the renderer then keeps the scene's
    // BVH (CSceneRays) while the method is selected, and hands it over in TechniqueFrame.
    bool tracesScene = false;
};

// TechniqueModule::create for a technique class constructed from the services.
template <class T>
std::unique_ptr<AOTechnique> createTechnique(const TechniqueServices& services) {
    return std::make_unique<T>(services);
}

} // namespace rtgi::ao
