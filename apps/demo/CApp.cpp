#include "CApp.h"

#include <cmath>
#include <cstring>

#include "DefaultScene.h"
#include "app/ImageFile.h"
#include "core/Error.h"
#include "model/ModelFactory.h"
#include "render/CRenderContext.h"
#include "scene/CMesh.h"

namespace rtgi::demo {

void CApp::loadSceneFile() {
    C3DModel model = loadModel(demo_.scene);
    auto mesh = CMesh::create(device(), model, std::filesystem::path(demo_.scene).filename().string());
    scene().root().addChild("model").addEntity({.mesh = mesh});
    const Bounds b = model.bounds();
    const glm::vec3 size = b.max - b.min, centre = (b.min + b.max) * 0.5f;
    const float extent = std::max({size.x, size.y, size.z, 1e-6f});
    if (!demo_.radiusGiven) aoSettings().radius = 0.03f * glm::length(size);
    camera().setPerspective(1.0471976f, extent * 1e-3f, extent * 10.0f);
    if (!model.cameras.empty()) {
        camera().lookAt(model.cameras.front().position, model.cameras.front().target);
    } else if (model.format == "md2") {
        // A character: look at it from the front, a little above.
        camera().lookAt(centre + glm::vec3(extent * 1.6f, extent * 0.3f, 0), centre);
    } else {
        // An interior (Sponza, Sibenik): stand inside, look along the longer horizontal axis.
        const bool alongX = size.x >= size.z;
        const glm::vec3 axis = alongX ? glm::vec3(1, 0, 0) : glm::vec3(0, 0, 1);
        const float half = (alongX ? size.x : size.z) * 0.4f;
        const glm::vec3 eye = centre - axis * half + glm::vec3(0, -size.y * 0.25f, 0);
        camera().lookAt(eye, centre + axis * half + glm::vec3(0, -size.y * 0.2f, 0));
    }
    // Lights: one above the centre, one moving through the scene, sized to it.
    scene().lights().push_back({.name = "key", .position = centre + glm::vec3(0, size.y * 0.45f, 0),
                                .color = {1.0f, 0.95f, 0.85f}, .intensity = 1.0f, .range = extent * 1.5f});
    CLight moving{.name = "moving", .position = centre, .color = {0.6f, 0.7f, 1.0f}, .intensity = 0.7f, .range = extent * 0.6f};
    moving.animator = [centre, size](CLight& l, double t) {
        const float a = float(t) * 0.5f;
        l.position = centre + glm::vec3(std::cos(a) * size.x * 0.35f, -size.y * 0.2f, std::sin(a) * size.z * 0.35f);
    };
    scene().lights().push_back(moving);
    scene().ambientStrength = 0.5f;
}

void CApp::createScene() {
    if (demo_.scene.empty()) buildDefaultScene(device(), scene(), camera());
    else loadSceneFile();
    if (demo_.eye) camera().lookAt(*demo_.eye, *demo_.target);
    if (!demo_.aoOut.empty() && aoSettings().method == ao::AOMethod::None)
        throw Error("--ao-out needs an AO method (not --method none)");
}

void CApp::update(double) {
    if (input().pressed(Key::Escape)) requestQuit();
}

void CApp::shutdown() {
    if (demo_.aoOut.empty()) return;
    auto tex = aoRenderer().occlusionTexture();
    const auto* rec = device().texture(tex);
    if (!rec) throw Error(demo_.aoOut, "no occlusion buffer to write");
    std::vector<std::byte> px;
    if (!device().context().readPixels(tex, px, render::ReadFormat::R32F))
        throw Error(demo_.aoOut, "cannot read the occlusion buffer back");
    const int w = int(rec->width), h = int(rec->height);
    std::vector<float> rows(std::size_t(w) * std::size_t(h));
    for (int y = 0; y < h; ++y)   // GL rows start at the bottom; files at the top
        std::memcpy(rows.data() + std::size_t(y) * std::size_t(w), px.data() + std::size_t(h - 1 - y) * std::size_t(w) * 4,
                    std::size_t(w) * 4);
    writeImageFloat(demo_.aoOut, w, h, 1, rows.data());
}

std::string CApp::statisticsSuffix() const {
    const auto& s = const_cast<CApp*>(this)->aoSettings();
    std::string out = ", ao " + std::string(ao::toString(s.method));
    if (s.method != ao::AOMethod::None) out += " " + std::to_string(s.samples) + " samples" + (s.blur ? " blurred" : "");
    return out;
}

} // namespace rtgi::demo
