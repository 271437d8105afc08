#pragma once
// The demo's F9: the ray-traced reference AO of the current view, and the GPU AO's error
// against it, computed in the background while the frame keeps rendering.
//
//  - start() (GL thread, after the frame is drawn) reads back what the reference needs:
//    the scene's eye-space triangles, the G-buffer depth and normals, and the GPU's
//    occlusion buffer (rtgi_tradeoff's gatherViewReference, readOcclusion);
//  - a std::thread builds the Embree scene and integrates (computeViewReference), then
//    compares (compareAO) and colours (errorHeatMapRGB8);
//  - poll() (GL thread, each frame) picks the finished result up, uploads the two
//    pictures and prints the metrics line; moving the camera or resizing drops it.
//
// Reference options: the renderer's radius; minRays 64, maxRays 256 a pixel (targetStdError
// 0.005, so most pixels take 256: interactive at demo sizes, about +-0.03 on a mid-grey
// pixel; rtgi-tradeoff uses 256..2048 for its numbers); all hardware threads but one, so
// the frame goes on; results cached in $XDG_CACHE_HOME/rtgi/reference (else
// ~/.cache/rtgi/reference, else /tmp/rtgi-cache).
#include <atomic>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <glm/glm.hpp>

#include "FullScreenImage.h"
#include "ao/CAORenderer.h"
#include "core/CResourceManager.h"
#include "reference/Metrics.h"
#include "render/CRenderDevice.h"
#include "scene/CBasicSceneManager.h"
#include "scene/CCamera.h"

namespace rtgi::demo {

class ReferenceView {
public:
    enum class Picture { Reference = 0, Error = 1 };

    ReferenceView(render::CRenderDevice& device, const CResourceManager& resources);
    ~ReferenceView();   // cancels and joins the worker; call release() first while the device lives
    ReferenceView(const ReferenceView&) = delete;
    ReferenceView& operator=(const ReferenceView&) = delete;

    bool running() const { return pending_; }   // started, result not yet taken by poll()
    bool available() const { return ready_; }
    // Starts for the frame just drawn (throws rtgi::Error when it cannot read it back).
    void start(ao::CAORenderer& renderer, const CBasicSceneManager& scene, const CCamera& camera, int width, int height);
    void cancel();   // asks the worker to stop (its progress callback returns false)
    void wait();     // blocks until the worker is done
    // Each frame on the GL thread: takes a finished result, or drops one the camera left.
    void poll(const CCamera& camera, int width, int height);
    // Draws the picture over the whole target (its size must be the result's).
    void draw(render::CRenderContext& ctx, render::RenderTargetViewHandle target, Picture picture);
    // One overlay line: progress, metrics, or why there is nothing; empty before the first F9.
    const std::string& status() const { return status_; }
    float progress() const { return progress_.load(); }
    void release();  // cancels, joins and frees the GPU resources

    static std::filesystem::path cacheDir();

private:
    struct Outcome;
    void freePictures();

    render::CRenderDevice& device_;
    const CResourceManager& resources_;
    std::thread worker_;
    std::atomic<float> progress_{0.0f};
    std::atomic<bool> cancel_{false}, finished_{false};
    std::unique_ptr<Outcome> outcome_;   // written by the worker before finished_
    // The view the running or shown result belongs to.
    glm::dmat4 view_{1.0};
    int width_ = 0, height_ = 0;
    float radius_ = 0;
    bool ready_ = false;
    bool pending_ = false;
    std::string status_;
    reference::AoMetrics metrics_;

    render::TextureHandle textures_[2];
    render::ShaderResourceViewHandle views_[2];
    std::unique_ptr<FullScreenImage> image_;   // draws them; made on the first draw
};

} // namespace rtgi::demo
