#pragma once
// Every parameter of the AO frame, all changeable at run time (CAORenderer::setSettings).
// Changing method, blur, precision or resolution rebuilds the frame graph (so exactly
// the targets the new settings need exist); the others only update constants.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace rtgi::ao {

enum class AOMethod : std::uint8_t {
    None,          // Phong only: no AO pass, no AO target
    SSAO,          // thesis 3.1.4
    HAAONear,      // thesis 3.1.5 (1): image-space, high frequency
    HAAOFar,       // thesis 3.1.5 (2): distant occluders, low frequency
    HAAOCombined,  // thesis 3.1.5 (3): both, added
};

enum class Neighbourhood : std::uint8_t { Square, Random };   // HAAO near gathering

enum class DebugView : std::uint8_t { Final = 0, AOOnly = 1, Normals = 2, Depth = 3, Albedo = 4 };

struct AOSettings {
    AOMethod method = AOMethod::SSAO;
    int samples = 16;              // 1..256: SSAO samples, HAAO gathered pixels
    float radius = 1.0f;           // scene units: SSAO sphere, HAAO r_far
    float falloff = 1.0f;          // SSAO's k in 1 / (1 + zd^2 k), zd in radii
    float epsilon = 0.05f;         // HAAO far: smallest occlusion that counts
    float strength = 1.0f;         // multiplies the occlusion before clamping to [0, 1]
    float bias = 0.02f;            // SSAO: offset along the normal, in radii
    bool blur = false;             // two-pass separable depth-aware Gaussian
    bool fp32 = false;             // G-buffer normals in RGBA32F instead of RGBA16F
    bool halfResolution = false;   // AO (and its blur) at half width and height
    Neighbourhood neighbourhood = Neighbourhood::Square;
    bool aoOnAllLight = false;     // AO attenuates direct light too, not only ambient
    int coarseFactor = 4;          // HAAO far: downsampling of the coarse ND-buffer
    DebugView view = DebugView::Final;

    // Clamps every field into its valid range (samples to 1..256, radius positive and
    // finite, ...). Called by the renderer; tools call it to show what will be used.
    AOSettings sanitised() const;
    bool needsRebuild(const AOSettings& other) const;
};

std::string_view toString(AOMethod m);
std::optional<AOMethod> methodFromName(std::string_view name);   // none, ssao, haao, haao-near, haao-far

} // namespace rtgi::ao
