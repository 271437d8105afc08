#pragma once
// The thesis demo application (thesis 4.2.2's CApp): defines the scene by overriding
// CBasicApplication::createScene (the built-in room, a scene file, or a model file),
// walks through it (keyboard and mouse), moves objects and lights, changes every AO
// parameter by hot keys, draws a text overlay (CFont) and saves frames.
#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "AnisotropyProbe.h"
#include "CommandLine.h"
#include "ReferenceView.h"
#include "ScaledFrame.h"
#include "ao/CAORenderer.h"
#include "app/CBasicApplication.h"
#include "app/CFont.h"
#include "scene/SceneFile.h"

namespace rtgi::demo {

// An MD2 animation a scene file asked for, on the node that shows the model. The demo
// only carries it; the GPU keyframe animation plays it.
struct NodeAnimation {
    CSceneNode* node = nullptr;
    ModelAnimation animation;
};

class CApp final : public CBasicApplication {
public:
    explicit CApp(DemoOptions options) : demo_(std::move(options)), aoSettings_(demo_.ao) {}
    ~CApp() override;

    const std::vector<NodeAnimation>& animations() const { return animations_; }

protected:
    void createScene() override;
    void update(double dt) override;
    void renderFrame(render::CRenderContext& ctx) override;
    void shutdown() override;
    std::string statisticsSuffix() const override;

private:
    // --ao-out: the last frame's occlusion buffer into that file.
    void writeAoOut();
    struct Selectable {
        CSceneNode* node = nullptr;   // or
        int light = -1;               // an index into scene().lights()
        std::string name;
    };

    std::vector<std::filesystem::path> dataPath() const;
    std::filesystem::path findSceneFile(const std::string& name) const;
    void loadModelFile(const std::filesystem::path& file);
    Bounds addAnimatedInstances(const C3DModel& model, const std::filesystem::path& file);
    void loadJsonScene(const std::filesystem::path& file);
    void placeCamera(const glm::vec3& centre, const glm::vec3& size, bool character);
    void addDefaultLights(const glm::vec3& centre, const glm::vec3& size);
    void collectSelectables();
    void navigate(float dt);
    void moveSelection(float dt);
    void hotKeys();
    void saveKeyScreenshot();
    void drawOverlay(render::CRenderContext& ctx);
    void chooseMaterialAnisotropy();
    std::string selectionText() const;
    std::string currentViewName() const;
    ao::AOSettings& aoSettings() { return aoSettings_; }
    ao::CAORenderer& aoRenderer();
    RenderScaleOptions renderScaleOptions();
    void timeFrame();

    DemoOptions demo_;
    ao::AOSettings aoSettings_;
    AnisotropyCost anisotropyCost_;   // what 4x costs here, measured at start (AnisotropyProbe.h)
    // The AO frame (G-buffer, AO, blur, Phong composite); made on the first frame.
    std::unique_ptr<ao::CAORenderer> ao_;
    std::vector<NodeAnimation> animations_;
    std::vector<Selectable> selectables_;
    int selected_ = -1;
    std::optional<SceneCamera> cameraPath_;   // followed until the user moves the camera
    glm::vec3 startEye_{0.0f};
    float startYaw_ = 0, startPitch_ = 0;
    float moveSpeed_ = 3.0f;                  // scene units per second
    bool mouseLook_ = false, overlay_ = false, help_ = false;
    std::unique_ptr<CFont> font_;
    // F9: the reference AO of this view (ReferenceView.h); 6 / 7 show it, or its error.
    std::unique_ptr<ReferenceView> reference_;
    bool startReference_ = false;             // F9 pressed: read the frame back once it is drawn
    int referencePicture_ = -1;               // -1: the renderer's view; else ReferenceView::Picture
    std::string referenceNote_;               // why 6 / 7 showed nothing
    // The 3D frame's scale of the window (--render-scale, --target-fps); made on the first frame.
    std::unique_ptr<ScaledFrame> scaled_;
    CViewport renderViewport_;                // the last frame's 3D view: the scaled size
    std::optional<std::chrono::steady_clock::time_point> lastFrameStart_;
    TextRect overlayBox_;
    bool overlayDrawn_ = false;
};

} // namespace rtgi::demo
