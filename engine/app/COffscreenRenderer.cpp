#include "app/COffscreenRenderer.h"

#include <algorithm>
#include <cmath>

#include "app/ImageFile.h"
#include "core/Error.h"
#include "render/CRenderContext.h"
#include "scene/CMesh.h"
#include "scene/MeshData.h"

namespace rtgi {
using namespace render;


BackendInstance createOffscreenBackend(const OffscreenOptions& options) {
    // The surface is never drawn to; the frame target is the renderer's own.
    return createBackend(options.backend, {.width = 64, .height = 64, .debug = options.debug, .specific = options.backendOptions});
}

COffscreenRenderer::COffscreenRenderer(const OffscreenOptions& options)
    : COffscreenRenderer(createOffscreenBackend(options), options) {}

COffscreenRenderer::COffscreenRenderer(BackendInstance backend, const OffscreenOptions& options)
    : backend_(std::move(backend)), device_(backend_.device.get()) {
    init(options);
}

COffscreenRenderer::COffscreenRenderer(CRenderDevice& device, const OffscreenOptions& options) : device_(&device) {
    init(options);
}

void COffscreenRenderer::init(const OffscreenOptions& options) {
    label_ = options.label;
    if (!options.dataDir.empty()) resources_.addFolder(ResourceKind::Shader, options.dataDir / "shaders");
    makeAO();
    scene_ = std::make_unique<CDefaultSceneManager>(device());
    camera_.setPerspective(glm::radians(60.0f), 0.1f, 100.0f);
    resize(options.width, options.height);
}

COffscreenRenderer::~COffscreenRenderer() {
    // The scene's meshes and the renderer's targets go before the device they live on.
    scene_.reset();
    ao_.reset();
    frame_.reset();
}

CRenderContext& COffscreenRenderer::context() { return device_->context(); }

ao::CAORenderer& COffscreenRenderer::ao() {
    if (!ao_) makeAO();
    return *ao_;
}

void COffscreenRenderer::makeAO() {
    ao_ = std::make_unique<ao::CAORenderer>(device(), resources_);
    // Off-screen frames are wanted whole: a method that traces the scene waits for its trees.
    ao_->waitForSceneBuild = true;
}

void COffscreenRenderer::resetScene() {
    scene_ = std::make_unique<CDefaultSceneManager>(device());
    nodes_ = 0;
}

void COffscreenRenderer::resize(std::uint32_t w, std::uint32_t h) {
    width_ = w;
    height_ = h;
    if (frame_) {
        frame_->resize(w, h);
        return;
    }
    frame_ = std::make_unique<CFBO>(device(), FBODesc{.width = w, .height = h, .label = label_});
    frame_->setCamera(&camera_);
}

std::shared_ptr<CMesh> COffscreenRenderer::mesh(const MeshData& data, const std::string& label) {
    return CMesh::create(device(), data, label);
}

CSceneNode& COffscreenRenderer::add(const MeshData& data, const glm::vec3& translation, const glm::quat& rotation) {
    CSceneNode& n = scene().root().addChild("n" + std::to_string(nodes_++));
    n.setTranslation(translation);
    n.setRotation(rotation);
    n.addEntity({.mesh = mesh(data)});
    return n;
}

Bounds COffscreenRenderer::add(const C3DModel& model, const std::string& label) {
    scene().root().addChild(label).addEntity({.mesh = CMesh::create(device(), model, label)});
    return model.bounds();
}

void COffscreenRenderer::render(const ao::AOSettings& settings, double sceneTime, int frames) {
    ao().setSettings(settings);
    ao().resetHistory();
    scene_->update(sceneTime);
    for (int i = 0; i < frames; ++i) renderFrame(sceneTime);
}

void COffscreenRenderer::renderFrame(double sceneTime) { renderFrame(*scene_, sceneTime); }

void COffscreenRenderer::renderFrame(CBasicSceneManager& scene, double sceneTime) {
    ao().render(context(), scene, camera_, viewport(), target(), sceneTime);
}

FloatImage COffscreenRenderer::readFloat(TextureHandle texture, int channels) {
    return readFloatImage(device(), texture, channels);
}

CImage COffscreenRenderer::readRGBA8(TextureHandle texture) { return readRGBA8Image(device(), texture); }

CImage COffscreenRenderer::frameImage() { return readRGBA8(frame_->colour(0)); }

FloatImage COffscreenRenderer::occlusion() { return readFloat(ao().occlusionTexture(), 1); }
FloatImage COffscreenRenderer::depth() { return readFloat(ao().gbufferTextures().depth, 1); }
FloatImage COffscreenRenderer::normals() { return readFloat(ao().gbufferTextures().normal, 4); }
FloatImage COffscreenRenderer::albedo() { return readFloat(ao().gbufferTextures().albedo, 4); }

CImage COffscreenRenderer::aoImage() {
    const FloatImage a = occlusion();
    CImage img;
    img.width = a.width;
    img.height = a.height;
    img.pixels.resize(a.pixels.size() * 4);
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        const auto g = std::uint8_t(std::lround(std::clamp(1.0f - a.pixels[i], 0.0f, 1.0f) * 255.0f));
        std::uint8_t* p = &img.pixels[i * 4];
        p[0] = p[1] = p[2] = g;
        p[3] = 255;
    }
    return img;
}

void COffscreenRenderer::writeFrame(const std::filesystem::path& path) {
    CImage img = frameImage();
    if (img.pixels.empty()) throw Error(path.string(), "no frame to write");
    // Opaque: the frame's alpha is whatever the last pass wrote, not coverage.
    for (std::size_t i = 3; i < img.pixels.size(); i += 4) img.pixels[i] = 255;
    writeImage(path, img.width, img.height, 4, img.pixels.data());
}

} // namespace rtgi
