#pragma once
// The Cornell-box view the accuracy tests compare with ground truth: the box framed, seen
// from above its open front past the tall box to the short one, and the ray-traced
// reference of its pixels (the geometric normals and eye-space positions rtgi-tradeoff uses:
// apps/tradeoff/ViewReference.h) at rtgi-tradeoff's middle radius, 5 % of the diagonal.
//
//     RTGI_REQUIRE_SCENE(path, "cornell-box/CornellBox-Original.obj");
//     const CornellView view = setUpCornellView(rig, path, 256);
//     rig.render(settings with .radius = view.radius);
//     reference::compareAO(ao, view.reference.result.ao, view.reference.samples.covered, 256, 256);
#include <cstdint>
#include <filesystem>

#include <glm/glm.hpp>

#include "TestRenderer.h"
#include "ViewReference.h"
#include "model/ModelFactory.h"
#include "scene/SceneFraming.h"

namespace rtgi::test {

inline constexpr float kCornellRadiusOfDiagonal = 0.05f;

struct CornellView {
    float radius = 0;   // scene units
    tradeoff::ViewReference reference;
};

// Adds the box to `rig` (size x size), places the camera and computes the reference.
inline CornellView setUpCornellView(COffscreenRenderer& rig, const std::filesystem::path& path, std::uint32_t size) {
    const SceneFraming framing = frameScene(rig.add(loadModel(path)));
    CornellView out;
    out.radius = kCornellRadiusOfDiagonal * framing.diagonal;
    rig.camera().setPerspective(glm::radians(60.0f), framing.nearPlane, framing.farPlane);
    rig.camera().lookAt({0.6f, 1.6f, 2.0f}, {-0.4f, 0.5f, 0.0f});
    rig.render({.method = ao::AOMethod::SSAO, .radius = out.radius});
    reference::ReferenceOptions o;
    o.radius = out.radius;
    out.reference = tradeoff::computeViewReference(rig.device(), rig.ao(), rig.scene(), rig.camera(), int(size), int(size), o);
    return out;
}

} // namespace rtgi::test
