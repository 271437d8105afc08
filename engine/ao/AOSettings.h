#pragma once
// Every parameter of the AO frame, all changeable at run time (CAORenderer::setSettings).
// Changing method, blur, denoise, temporal, precision or resolution (or a technique
// parameter marked `rebuilds`) rebuilds the frame graph, so exactly the targets the new
// settings need exist; the others only update constants.
//
// The edge-aware denoise and the temporal accumulation are on or off per technique by
// default (TechniqueModule::denoisedByDefault); a value set here overrides that:
//
//     AOSettings s{.method = AOMethod::SSAO, .temporal = true};
//     s.temporalOn();    // true; with .temporal unset, the method's default
//
// The fields are what every technique shares; a technique's own parameters (SSAO's
// falloff, HAAO's epsilon, ...) are declared by its module (techniques/) and held by key:
//
//     AOSettings s{.method = AOMethod::HAAOFar, .samples = 64};
//     s.set("epsilon", 0.01f);
//     s.parameter("epsilon");   // 0.01; a key never set reads its default
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "ao/techniques/TechniqueList.h"

namespace rtgi::ao {

enum class AOMethod : std::uint8_t {
    None,   // Phong only: no AO pass, no AO target
#define RTGI_AO_ENUMERATOR(id, name, label, module, variant, help) id,
    RTGI_AO_TECHNIQUES(RTGI_AO_ENUMERATOR)
#undef RTGI_AO_ENUMERATOR
};

// BentNormals: the technique's bent normals where it makes them (GTAO and the bitmask with
// bentNormals on), else the normals.
enum class DebugView : std::uint8_t { Final = 0, AOOnly = 1, Normals = 2, Depth = 3, Albedo = 4, BentNormals = 5 };

struct AOSettings {
    AOMethod method = AOMethod::SSAO;
    int samples = 16;              // 1..256: SSAO samples, HAAO gathered pixels, GTAO/bitmask depth samples
                                   // (slices x 2 sides x steps: steps = samples / (2 slices), at least 1)
    float radius = 1.0f;           // scene units: SSAO sphere, HAAO r_far
    float strength = 1.0f;         // multiplies the occlusion before clamping to [0, 1]
    bool blur = false;             // two-pass separable depth-aware Gaussian
    // Edge-aware à-trous filter of the AO (depth and normal weights), after the technique
    // and the temporal accumulation; unset: the method's default.
    std::optional<bool> denoise;
    // Accumulation over frames, reprojected by the G-buffer's motion vectors; unset: the
    // method's default.
    std::optional<bool> temporal;
    bool fp32 = false;             // G-buffer normals in RGBA32F instead of RGBA16F
    bool halfResolution = false;   // AO (and its blur) at half width and height
    bool aoOnAllLight = false;     // AO attenuates direct light too, not only ambient
    // The composite brightens visibility by GTAO's multi-bounce fit to the albedo (light
    // that bounces off occluders); the AO buffer and the AO-only view stay unchanged.
    bool multiBounce = false;
    DebugView view = DebugView::Final;
    // The techniques' own parameters by key; absent keys hold their defaults.
    std::map<std::string, float, std::less<>> parameters;

    // A technique parameter's value (its default when not set). Throws rtgi::Error for a
    // key no technique declares.
    float parameter(std::string_view key) const;
    AOSettings& set(std::string_view key, float value);

    // Clamps every field and parameter into its valid range (samples to 1..256, radius
    // positive and finite, each parameter into its spec's). Called by the renderer; tools
    // call it to show what will be used.
    AOSettings sanitised() const;
    bool needsRebuild(const AOSettings& other) const;

    // denoise and temporal resolved: the value set, else the method's default (off for
    // AOMethod::None, where there is no AO to filter).
    bool denoiseOn() const;
    bool temporalOn() const;
};

// "none", "ssao", ... (techniques/TechniqueList.h); methodFromName also takes "haao-combined".
std::string_view toString(AOMethod m);
std::optional<AOMethod> methodFromName(std::string_view name);

} // namespace rtgi::ao
