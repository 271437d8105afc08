#pragma once
// The application frame (thesis 4.2.2: "provides basic interface between application
// specific data and rest of application; connects the rendering context to the window").
//
// It owns the backend (window or headless context), the scene manager, camera, timer,
// input and resources, and runs the main loop. An application derives from it (the
// thesis's CApp), fills the scene in createScene() and draws it in renderFrame(); the
// renderer (the AO frame, say) is the application's own:
//
//     class CApp : public rtgi::CBasicApplication {
//         void createScene() override {
//             auto box = CMesh::create(device(), makeBox({1, 1, 1}), "box");
//             scene().root().addChild("box").addEntity({.mesh = box});
//             scene().lights().push_back({.position = {0, 5, 0}});
//             camera().lookAt({0, 2, 5}, {0, 0, 0});
//         }
//         void renderFrame(render::CRenderContext& ctx) override {
//             if (!ao_) ao_ = std::make_unique<ao::CAORenderer>(device(), resources());
//             ao_->render(ctx, scene(), camera(), viewport(), {frameColor(), frameRenderTarget()},
//                         timer().timeSeconds());
//         }
//         std::unique_ptr<ao::CAORenderer> ao_;
//     };
//     int main(int argc, char** argv) { return CApp().run(options); }
//
// Headless runs (no window) advance a fixed time step per frame, so frame N of a run is
// the same picture every time; they write a screenshot and print one line of statistics.
#include <any>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/CInputScript.h"
#include "app/CRenderWindow.h"
#include "core/CInputManager.h"
#include "core/CResourceManager.h"
#include "core/CTimer.h"
#include "render/BackendRegistry.h"
#include "scene/CBasicSceneManager.h"
#include "scene/CCamera.h"
#include "scene/CFBO.h"
#include "scene/CViewport.h"

namespace rtgi {

struct ApplicationOptions {
    std::string backend = "gl";
    std::any backendOptions;             // the backend's own options (BackendOptions::specific)
    bool headless = false;               // no window even when a display exists
    std::uint32_t width = 1280, height = 720;
    std::uint64_t frames = 0;            // 0: until the window closes (headless: 60)
    double fixedStep = 0;                // seconds per frame; headless default 1/60
    double frameCap = 0;                 // fps limit for windowed runs; 0: none
    std::string screenshot;              // written after the last frame
    std::string title = "rtgi";
    bool quiet = false;                  // no statistics line
    std::string script;                  // recorded input to replay (CInputScript)
    bool verifyScreenshot = false;       // re-read each saved frame; compare with the framebuffer
};

struct FrameStatistics {
    std::uint64_t frames = 0;
    double meanMs = 0, medianMs = 0, minMs = 0, maxMs = 0;
};

class CBasicApplication {
public:
    CBasicApplication();
    virtual ~CBasicApplication();
    CBasicApplication(const CBasicApplication&) = delete;
    CBasicApplication& operator=(const CBasicApplication&) = delete;

    // Runs until the window closes or options.frames have been drawn. Returns the exit
    // code (0 ok; 1 after an error, which is printed naming its cause).
    int run(const ApplicationOptions& options);
    const FrameStatistics& statistics() const { return stats_; }

protected:
    // The one method an application must provide: fill scene() and place camera().
    virtual void createScene() = 0;
    // Per frame, before the scene's animators run: react to input, move things.
    virtual void update(double /*dt*/) {}
    // Draws the frame into frameRenderTarget(); the default clears it to `background`.
    virtual void renderFrame(render::CRenderContext& ctx);
    // After the loop, before the screenshot (the device is still alive).
    virtual void shutdown() {}
    virtual std::string statisticsSuffix() const { return {}; }

    render::CRenderDevice& device() { return *backend_.device; }
    CBasicSceneManager& scene() { return *scene_; }
    CCamera& camera() { return camera_; }
    CViewport& viewport() { return viewport_; }
    CInputManager& input() { return input_; }
    CTimer& timer() { return timer_; }
    CResourceManager& resources() { return resources_; }
    CRenderWindow& window() { return *window_; }
    const ApplicationOptions& options() const { return options_; }
    // The frame: an off-screen buffer of the window's size that camera() renders into,
    // shown in the window (or saved) after renderFrame.
    CFBO& frame() { return *frame_; }
    render::TextureHandle frameColor() const { return frame_->colour(0); }
    // The frame's render target: draw overlays into it after the AO frame (renderFrame).
    render::RenderTargetViewHandle frameRenderTarget() const { return frame_->renderTarget(0); }
    void requestQuit() { quit_ = true; }
    render::ClearColor background{0.62f, 0.72f, 0.85f, 1.0f};

    // Writes the last rendered frame (PNG, JPG, BMP, TGA, ... by extension).
    void saveScreenshot(const std::string& path);
    // Saves this frame once it is drawn (after renderFrame, before it is presented).
    void requestScreenshot(const std::string& path) { pendingShots_.push_back(path); }

private:
    void createFrameTargets(std::uint32_t width, std::uint32_t height);
    void printStatistics(const std::vector<double>& frameMs);
    void saveAndVerify(const std::string& path);

    ApplicationOptions options_;
    render::BackendInstance backend_;
    std::unique_ptr<CRenderWindow> window_;
    std::unique_ptr<CBasicSceneManager> scene_;
    CCamera camera_;
    CViewport viewport_;
    CInputManager input_;
    CTimer timer_;
    CResourceManager resources_;
    std::unique_ptr<CFBO> frame_;
    FrameStatistics stats_;
    std::optional<CInputScript> script_;
    std::vector<std::string> pendingShots_;
    bool quit_ = false;
};

} // namespace rtgi
