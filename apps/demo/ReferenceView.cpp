#include "ReferenceView.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "ViewReference.h"
#include "core/Error.h"
#include "core/ParallelFor.h"
#include "reference/HeatMap.h"
#include "reference/ReferenceAO.h"
#include "render/CRenderContext.h"

namespace fs = std::filesystem;

namespace rtgi::demo {

struct ReferenceView::Outcome {
    std::string error;                   // the worker's exception, if any
    bool cancelled = false;
    bool fromCache = false;
    double seconds = 0;
    std::uint64_t rays = 0;
    reference::AoMetrics metrics;
    std::vector<std::uint8_t> pictures[2];   // RGBA8, rows top first: reference, error
};

namespace {

std::string format(const char* f, auto... v) {
    char buf[256];
    std::snprintf(buf, sizeof buf, f, v...);
    return buf;
}

} // namespace

ReferenceView::ReferenceView(render::CRenderDevice& device, const CResourceManager& resources)
    : device_(device), resources_(resources) {}

ReferenceView::~ReferenceView() {
    cancel();
    wait();
}

fs::path ReferenceView::cacheDir() {
    if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return fs::path(x) / "rtgi" / "reference";
    if (const char* h = std::getenv("HOME"); h && *h) return fs::path(h) / ".cache" / "rtgi" / "reference";
    return "/tmp/rtgi-cache";
}

void ReferenceView::start(ao::CAORenderer& renderer, const CBasicSceneManager& scene, const CCamera& camera, int width,
                          int height) {
    if (running()) throw Error("reference AO", "already running");
    // The GL half, here: everything the worker needs, copied out of the frame just drawn.
    tradeoff::ViewReferenceInputs inputs = tradeoff::gatherViewReference(device_, renderer, scene, camera, width, height);
    std::vector<float> gpu = tradeoff::readOcclusion(device_, renderer, width, height);

    reference::ReferenceOptions o;
    o.radius = renderer.settings().radius;
    o.minRays = 64;
    o.maxRays = 256;
    o.threads = int(std::max(1u, parallelThreads() - 1));   // leave one core to the frame
    o.progress = [this](float f) {
        progress_ = f;
        return !cancel_.load();
    };
    std::error_code ec;
    fs::create_directories(cacheDir(), ec);
    if (!ec) o.cacheDir = cacheDir();

    view_ = camera.viewDouble();
    width_ = width;
    height_ = height;
    radius_ = o.radius;
    ready_ = false;
    freePictures();
    progress_ = 0;
    cancel_ = false;
    finished_ = false;
    outcome_.reset();
    pending_ = true;
    status_ = "reference AO 0%  (F9 cancels)";
    std::printf("rtgi-demo: reference AO started: %dx%d, radius %.4g, %d-%d rays a pixel, cache %s\n", width, height,
                double(o.radius), o.minRays, o.maxRays, o.cacheDir.empty() ? "none" : o.cacheDir.c_str());
    std::fflush(stdout);

    worker_ = std::thread([this, inputs = std::move(inputs), gpu = std::move(gpu), o, width, height]() mutable {
        auto out = std::make_unique<Outcome>();
        try {
            tradeoff::ViewReference v = tradeoff::computeViewReference(std::move(inputs), o);
            out->cancelled = v.result.status == reference::ReferenceStatus::Cancelled;
            out->fromCache = v.result.fromCache;
            out->seconds = v.result.seconds;
            out->rays = v.result.totalRays;
            if (!out->cancelled) {
                const auto& mask = v.samples.covered;
                out->metrics = reference::compareAO(gpu, v.result.ao, mask, width, height);
                const std::vector<std::uint8_t> heat = reference::errorHeatMapRGB8(gpu, v.result.ao, mask, width, height);
                const std::size_t n = std::size_t(width) * std::size_t(height);
                auto& ref = out->pictures[0];
                auto& err = out->pictures[1];
                ref.assign(4 * n, 255);
                err.assign(4 * n, 255);
                for (std::size_t i = 0; i < n; ++i) {
                    // As writeVisibilityImage: visibility 1 - AO, sRGB-encoded; background black.
                    const double vis = mask[i] ? reference::srgbEncode(std::clamp(1.0 - double(v.result.ao[i]), 0.0, 1.0)) : 0.0;
                    const auto g = std::uint8_t(std::lround(vis * 255.0));
                    ref[4 * i] = ref[4 * i + 1] = ref[4 * i + 2] = g;
                    for (int c = 0; c < 3; ++c) err[4 * i + std::size_t(c)] = heat[3 * i + std::size_t(c)];
                }
                // The reference's rows go upwards; textures take them top first.
                ref = tradeoff::flipRows(ref, width, height, 4);
                err = tradeoff::flipRows(err, width, height, 4);
            }
        } catch (const std::exception& e) {
            out->error = e.what();
        }
        outcome_ = std::move(out);
        finished_.store(true, std::memory_order_release);
    });
}

void ReferenceView::cancel() {
    if (running()) cancel_ = true;
}

void ReferenceView::wait() {
    if (worker_.joinable()) worker_.join();
}

void ReferenceView::poll(const CCamera& camera, int width, int height) {
    const bool moved = camera.viewDouble() != view_ || width != width_ || height != height_;
    if (running()) {
        if (!finished_.load(std::memory_order_acquire)) {
            if (moved && !cancel_) {
                cancel_ = true;   // the view it is for is gone
                std::printf("rtgi-demo: reference AO cancelled: the camera moved\n");
                std::fflush(stdout);
            }
            status_ = cancel_ ? "reference AO: cancelling" : format("reference AO %.0f%%  (F9 cancels)", 100.0 * progress_.load());
            return;
        }
        wait();
        pending_ = false;
        const std::unique_ptr<Outcome> out = std::move(outcome_);
        if (!out->error.empty()) {
            status_ = "reference AO failed: " + out->error;
            std::fprintf(stderr, "rtgi-demo: reference AO failed: %s\n", out->error.c_str());
        } else if (out->cancelled || cancel_) {
            status_ = moved ? "reference AO cancelled: the camera moved (F9 recomputes)" : "reference AO cancelled (F9 restarts)";
            if (!moved) std::printf("rtgi-demo: reference AO cancelled\n");
        } else {
            metrics_ = out->metrics;
            for (int p = 0; p < 2; ++p) {
                textures_[p] = device_.createTexture({.width = std::uint32_t(width_), .height = std::uint32_t(height_),
                                                      .format = render::Format::RGBA8,
                                                      .initialData = out->pictures[p].data(),
                                                      .label = p ? "demo.reference-error" : "demo.reference-ao"});
                if (textures_[p]) views_[p] = device_.createShaderResourceView({.texture = textures_[p]});
            }
            ready_ = views_[0] && views_[1];
            const std::string line = format("reference AO %dx%d radius %.4g: PSNR %.2f dB (sRGB visibility), MAE %.4f, bias %+.4f",
                                            width_, height_, double(radius_), metrics_.psnrSrgbVisibility, metrics_.mae,
                                            metrics_.bias);
            status_ = line + "  (6 reference, 7 error)";
            std::printf("rtgi-demo: %s; %llu rays, %.2f s%s\n", line.c_str(), static_cast<unsigned long long>(out->rays),
                        out->seconds, out->fromCache ? " (from the cache)" : "");
        }
        std::fflush(stdout);
        return;
    }
    if (ready_ && moved) {
        ready_ = false;
        freePictures();
        status_ = "reference AO dropped: the camera moved (F9 recomputes)";
    }
}

void ReferenceView::draw(render::CRenderContext& ctx, render::RenderTargetViewHandle target, Picture picture) {
    const int p = int(picture);
    if (!ready_ || !views_[p]) return;
    if (!image_) image_ = std::make_unique<FullScreenImage>(device_, resources_, render::Filter::Nearest, "demo.image");
    image_->draw(ctx, target, views_[p]);
}

void ReferenceView::freePictures() {
    for (int p = 0; p < 2; ++p) {
        if (views_[p]) device_.destroyShaderResourceView(views_[p]);
        if (textures_[p]) device_.destroyTexture(textures_[p]);
        views_[p] = {};
        textures_[p] = {};
    }
}

void ReferenceView::release() {
    cancel();
    wait();
    pending_ = false;
    ready_ = false;
    freePictures();
    image_.reset();
}

} // namespace rtgi::demo
