#pragma once
// Rendering without a window: a backend (by registry name, headless context), the
// resources for shaders, a scene manager, a camera, the AO frame (CAORenderer) and a frame
// target (a CFBO) of its own size; and readbacks of what a frame produced as images, rows
// top first (as files store them).
//
//     rtgi::registerBuiltinBackends();                             // backends/BuiltinBackends.h
//     rtgi::COffscreenRenderer r({.width = 256, .height = 256});   // GL on EGL
//     const Bounds b = r.add(loadModel("sponza.obj"));             // model/ModelFactory.h
//     const SceneFraming f = frameScene(b);                        // scene/SceneFraming.h
//     r.camera().setPerspective(glm::radians(60.0f), f.nearPlane, f.farPlane);
//     r.camera().lookAt(f.centre + glm::vec3(0, 0, f.extent), f.centre);
//     r.scene().lights().push_back({.position = f.centre + glm::vec3(0, f.size.y, 0), .range = 2 * f.extent});
//     r.render({.method = ao::AOMethod::SSAO, .radius = f.aoRadius});
//     r.writeFrame("frame.png");          // or frameImage(), aoImage(), occlusion(), depth(), normals()
//
// Shapes built in code go in the same way: r.add(makeBox({1, 1, 1}), {0, 0.5f, 0}) puts a
// node at the root (scene/MeshData.h). Construction throws rtgi::Error naming the backend
// when it cannot be made (no EGL, an unknown name). A renderer can also share another's
// device (several scenes or targets in one process): COffscreenRenderer(device, options)
// owns no backend then.
#include <any>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "ao/CAORenderer.h"
#include "app/TextureReadback.h"
#include "core/CResourceManager.h"
#include "model/C3DModel.h"
#include "model/Image.h"
#include "render/BackendRegistry.h"
#include "scene/CBasicSceneManager.h"
#include "scene/CCamera.h"
#include "scene/CFBO.h"
#include "scene/CViewport.h"

namespace rtgi {

class CMesh;
struct MeshData;

struct OffscreenOptions {
    std::string backend = "gl";       // a name registered in render/BackendRegistry.h
    std::any backendOptions;          // the backend's own (gl::GLOptions{.context = "osmesa"}); empty: its defaults
    std::uint32_t width = 256, height = 256;   // the frame target (resize() changes it)
    bool debug = true;                // backend debug checks (KHR_debug); off for timing
    std::string label = "offscreen.frame";
    // The folder that holds shaders/, for a program outside this build and its install
    // (one built against the installed package passes RTGI_DATA_DIR); empty: the usual
    // search (beside the program, then the source tree).
    std::filesystem::path dataDir;
};

// The headless backend COffscreenRenderer(options) makes; throws rtgi::Error naming the
// backend when it cannot be made.
render::BackendInstance createOffscreenBackend(const OffscreenOptions& options);

class COffscreenRenderer {
public:
    explicit COffscreenRenderer(const OffscreenOptions& options = {});
    // On a backend made by the caller (who may want to tell "no backend here" apart from
    // other errors); options.backend and backendOptions are not used.
    COffscreenRenderer(render::BackendInstance backend, const OffscreenOptions& options);
    // On a device that outlives this object (options.backend and backendOptions are not used).
    COffscreenRenderer(render::CRenderDevice& device, const OffscreenOptions& options);
    ~COffscreenRenderer();
    COffscreenRenderer(const COffscreenRenderer&) = delete;
    COffscreenRenderer& operator=(const COffscreenRenderer&) = delete;

    render::CRenderDevice& device() { return *device_; }
    render::CRenderContext& context();
    // The backend this renderer made (its surface names the context); empty when shared.
    const render::BackendInstance& backend() const { return backend_; }
    CResourceManager& resources() { return resources_; }
    CDefaultSceneManager& scene() { return *scene_; }
    // A fresh, empty scene (the old one's meshes are released).
    void resetScene();
    CCamera& camera() { return camera_; }
    // The AO frame; made again after destroyAO(). Its waitForSceneBuild is on: a method
    // that traces the scene (rtao) traces all of it from the first frame.
    ao::CAORenderer& ao();
    // Frees the AO renderer and every target its graph holds (a test counting what the
    // device holds; a caller done with AO). The frame target and the scene stay.
    void destroyAO() { ao_.reset(); }

    std::uint32_t width() const { return width_; }
    std::uint32_t height() const { return height_; }
    // A new frame target of this size (a no-op at the current size).
    void resize(std::uint32_t width, std::uint32_t height);
    // The frame target: an off-screen buffer (CFBO) that this renderer's camera draws into.
    CFBO& frame() { return *frame_; }
    ao::FrameTarget target() const { return {frame_->colour(0), frame_->renderTarget(0)}; }
    CViewport viewport() { return {0, 0, width_, height_, &camera_}; }

    // Scene building shortcuts: a GPU mesh on this device; a node at the root drawing it.
    std::shared_ptr<CMesh> mesh(const MeshData& data, const std::string& label = "mesh");
    CSceneNode& add(const MeshData& data, const glm::vec3& translation = glm::vec3(0.0f),
                    const glm::quat& rotation = glm::quat(1, 0, 0, 0));
    // A model as one node; returns its bounds (for frameScene).
    Bounds add(const C3DModel& model, const std::string& label = "model");

    // Settings, scene.update(sceneTime), then `frames` frames of this one view, the
    // readbacks then of the last. The AO history starts afresh first, so with temporal
    // accumulation on (AOSettings::temporal) the AO buffer is the accumulation of exactly
    // `frames` frames, the same every run:
    //
    //     for (int n : {1, 2, 4, 8, 16, 32}) {
    //         r.render({.method = ao::AOMethod::SSAO, .temporal = true}, 0.0, n);
    //         errorOf(r.occlusion());   // n frames accumulated
    //     }
    //
    // (The AO renderer's timer queries also settle over a few frames.) To go on with a
    // history across scene changes, call ao().setSettings, scene().update and renderFrame.
    void render(const ao::AOSettings& settings, double sceneTime = 0.0, int frames = 1);
    // One frame with the current settings and no scene update: of scene(), or of another
    // scene on this device.
    void renderFrame(double sceneTime = 0.0);
    void renderFrame(CBasicSceneManager& scene, double sceneTime);

    // Readbacks of the last frame, rows top first. An empty image where the texture does
    // not exist (no AO buffer with AOMethod::None, a G-buffer target the graph culled).
    CImage frameImage();                 // RGBA8 as drawn (alpha as the last pass left it)
    CImage aoImage();                    // visibility (1 - occlusion) as 8-bit grey, alpha 255
    FloatImage occlusion();              // the AO buffer, 1 channel, at its own resolution
    FloatImage depth();                  // G-buffer linear eye depth (0: no surface)
    FloatImage normals();                // G-buffer eye-space normals, 4 channels
    FloatImage albedo();                 // G-buffer albedo, 4 channels
    FloatImage readFloat(render::TextureHandle texture, int channels);   // 1 (R) or 4 (RGBA)
    CImage readRGBA8(render::TextureHandle texture);
    // The frame as an image file (by extension), opaque: alpha is set to 255.
    void writeFrame(const std::filesystem::path& path);

private:
    void init(const OffscreenOptions& options);
    void makeAO();

    render::BackendInstance backend_;
    render::CRenderDevice* device_ = nullptr;
    CResourceManager resources_;
    std::unique_ptr<ao::CAORenderer> ao_;
    std::unique_ptr<CDefaultSceneManager> scene_;
    CCamera camera_;
    std::string label_;
    std::uint32_t width_ = 0, height_ = 0;
    std::unique_ptr<CFBO> frame_;
    int nodes_ = 0;
};

} // namespace rtgi
