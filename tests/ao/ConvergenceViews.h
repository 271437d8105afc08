#pragma once
// The two still views on which the ray methods are held to what they converge to (ssrt to
// the screen-space limit, rtao to the reference): a Cornell box view and a Sponza view, each
// scene framed as rtgi-tradeoff frames it, at the radius it calls r1.
//
//     RTGI_REQUIRE_SCENE(path, kSponzaView.scene);
//     const float radius = showView(rig, path, kSponzaView);
//     rig.render(settings);                          // the method, raw: no blur, denoise or history
//     const FrameAverage a = averageFrames(rig, 32); // a.first, a.mean: rows bottom first
#include <filesystem>
#include <vector>

#include <glm/glm.hpp>

#include "app/COffscreenRenderer.h"
#include "model/ModelFactory.h"
#include "scene/SceneFraming.h"
#include "ViewReference.h"

namespace rtgi::test {

struct ConvergenceView {
    const char* scene;   // under the shared scenes folder
    glm::vec3 eye, target;
};
inline constexpr ConvergenceView kCornellView{"cornell-box/CornellBox-Original.obj", {-0.2f, 0.5f, 1.4f}, {0.7f, 0.15f, -0.05f}};
inline constexpr ConvergenceView kSponzaView{"sponza/sponza.obj", {-10.0f, 8.5f, 5.0f}, {5.0f, 2.0f, -4.0f}};

// Adds the scene at `path` to `rig`, places the camera; returns the r1 radius (5 % of the
// scene's diagonal).
inline float showView(COffscreenRenderer& rig, const std::filesystem::path& path, const ConvergenceView& view) {
    const SceneFraming framing = frameScene(rig.add(loadModel(path)));
    rig.camera().setPerspective(glm::radians(60.0f), framing.nearPlane, framing.farPlane);
    rig.camera().lookAt(view.eye, view.target);
    return 0.05f * framing.diagonal;
}

// The raw occlusion of `frames` frames of the settings last rendered, from a fresh history
// (TechniqueFrame::frameIndex 0, 1, ...): the first frame's and their mean, at the frame's size.
struct FrameAverage {
    std::vector<float> first, mean;
};
inline FrameAverage averageFrames(COffscreenRenderer& rig, int frames) {
    const int w = int(rig.width()), h = int(rig.height());
    rig.ao().resetHistory();
    std::vector<double> sum(std::size_t(w) * std::size_t(h), 0.0);
    FrameAverage a;
    for (int f = 0; f < frames; ++f) {
        rig.renderFrame();
        const std::vector<float> ao = tradeoff::readOcclusion(rig.device(), rig.ao(), w, h);
        if (f == 0) a.first = ao;
        for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += ao[i];
    }
    a.mean.resize(sum.size());
    for (std::size_t i = 0; i < sum.size(); ++i) a.mean[i] = float(sum[i] / frames);
    return a;
}

} // namespace rtgi::test
