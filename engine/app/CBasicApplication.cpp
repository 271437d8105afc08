#include "app/CBasicApplication.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numeric>

#include "app/ImageFile.h"
#include "app/TextureReadback.h"
#include "core/Error.h"
#include "core/Log.h"
#include "render/CRenderContext.h"

namespace rtgi {
using namespace render;

namespace {
bool haveDisplay() {
    const char* x = std::getenv("DISPLAY");
    const char* w = std::getenv("WAYLAND_DISPLAY");
    return (x && *x) || (w && *w);
}
} // namespace

CBasicApplication::CBasicApplication() = default;

CBasicApplication::~CBasicApplication() {
    frame_.reset();   // before the device it lives on
}

void CBasicApplication::createFrameTargets(std::uint32_t w, std::uint32_t h) {
    frame_ = std::make_unique<CFBO>(device(), FBODesc{.width = w, .height = h, .label = "frame"});
    frame_->setCamera(&camera_);
}

void CBasicApplication::renderFrame(CRenderContext& ctx) {
    frame_->beginPass(ctx, background);
    ctx.endRenderPass();
}

void CBasicApplication::saveScreenshot(const std::string& path) {
    CImage frame;
    try {
        frame = readRGBA8Image(device(), frameColor());
    } catch (const Error&) {
        throw Error(path, "cannot read the frame back for the screenshot");
    }
    // Opaque: the frame's alpha is whatever the last pass wrote, not coverage.
    for (std::size_t i = 3; i < frame.pixels.size(); i += 4) frame.pixels[i] = 255;
    writeImage(path, frame.width, frame.height, 4, frame.pixels.data());
}

void CBasicApplication::saveAndVerify(const std::string& path) {
    saveScreenshot(path);
    if (!options_.verifyScreenshot) return;
    // Read the file back and compare it with what is on screen: the window's swap chain
    // (the frame was just blitted there) while a frame is open, else the frame target.
    int fw = 0, fh = 0;
    std::vector<std::uint8_t> file;
    readImageRGBA8(path, fw, fh, file);
    std::vector<std::byte> px;
    auto& ctx = device().context();
    const SwapChainHandle swapChain = device().swapChain();
    const bool windowed = window_->windowed() && ctx.insideFrame();
    const SwapChainRecord screen = device().swapChainSize(swapChain);
    const std::uint32_t w = windowed ? screen.width : viewport_.width, h = windowed ? screen.height : viewport_.height;
    if (windowed ? !ctx.readSwapChain(swapChain, px) : !ctx.readPixels(frameColor(), px, ReadFormat::RGBA8))
        throw Error(path, "cannot read the framebuffer back to verify the screenshot");
    if (std::uint32_t(fw) != w || std::uint32_t(fh) != h)
        throw Error(path, "saved " + std::to_string(fw) + "x" + std::to_string(fh) + " but the framebuffer is " +
                              std::to_string(w) + "x" + std::to_string(h));
    std::size_t differing = 0, firstX = 0, firstY = 0;
    for (std::uint32_t y = 0; y < h; ++y)
        for (std::uint32_t x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c) {
                const auto a = std::uint8_t(px[(std::size_t(y) * w + x) * 4 + std::size_t(c)]);
                const auto b = file[(std::size_t(y) * w + x) * 4 + std::size_t(c)];
                if (a != b) {
                    if (!differing) firstX = x, firstY = y;
                    ++differing;
                    break;
                }
            }
    if (differing)
        throw Error(path, std::to_string(differing) + " pixels differ from the " + (windowed ? "window framebuffer" : "frame target") +
                              " (first at " + std::to_string(firstX) + "," + std::to_string(firstY) + ")");
    if (!options_.quiet)
        std::printf("%s: screenshot verified: %s matches the %s (%ux%u)\n", options_.title.c_str(), path.c_str(),
                    windowed ? "window framebuffer" : "frame target", w, h);
}

void CBasicApplication::printStatistics(const std::vector<double>& ms) {
    if (ms.empty()) return;
    std::vector<double> sorted = ms;
    std::sort(sorted.begin(), sorted.end());
    stats_.frames = ms.size();
    stats_.meanMs = std::accumulate(ms.begin(), ms.end(), 0.0) / double(ms.size());
    stats_.medianMs = sorted[sorted.size() / 2];
    stats_.minMs = sorted.front();
    stats_.maxMs = sorted.back();
    if (options_.quiet) return;
    const DeviceInfo info = device().info();
    std::printf("%s: %llu frames %ux%u, %s/%s (%s): mean %.2f ms (%.1f fps), median %.2f, min %.2f, max %.2f ms, "
                "%zu triangles%s\n",
                options_.title.c_str(), static_cast<unsigned long long>(stats_.frames), viewport_.width,
                viewport_.height, info.backend.c_str(), window().provider().c_str(), info.renderer.c_str(),
                stats_.meanMs, 1000.0 / std::max(stats_.meanMs, 1e-6), stats_.medianMs, stats_.minMs, stats_.maxMs,
                scene().triangleCount(), statisticsSuffix().c_str());
    std::fflush(stdout);
}

int CBasicApplication::run(const ApplicationOptions& opts) {
    options_ = opts;
    try {
        BackendOptions bo;
        bo.window = !options_.headless && haveDisplay();
        bo.specific = options_.backendOptions;
        bo.width = options_.width;
        bo.height = options_.height;
        bo.title = options_.title;
        bo.debug = true;
        backend_ = createBackend(options_.backend, bo);
        window_ = std::make_unique<CRenderWindow>(*backend_.surface);
        window_->setTitle(options_.title);
        backend_.surface->attachInput(input_);
        scene_ = std::make_unique<CDefaultSceneManager>(device());

        const bool headless = !window_->windowed();
        if (headless && options_.fixedStep == 0) options_.fixedStep = 1.0 / 60.0;
        if (headless && options_.frames == 0) options_.frames = 60;
        if (!options_.script.empty()) script_ = CInputScript::load(options_.script);
        timer_.setFixedStep(options_.fixedStep);
        if (!headless) timer_.setFrameCap(options_.frameCap);

        // Headless frames have the requested size; a window's framebuffer may differ (HiDPI).
        viewport_ = {0, 0, headless ? options_.width : window_->width(), headless ? options_.height : window_->height(), &camera_};
        camera_.setPerspective(1.0471976f, 0.1f, 500.0f);
        createFrameTargets(viewport_.width, viewport_.height);
        createScene();

        std::vector<double> frameMs;
        auto& ctx = device().context();
        const SwapChainHandle swapChain = device().swapChain();
        bool finalShotSaved = false;
        while (!quit_) {
            if (options_.frames && timer_.frame() >= options_.frames) break;
            if (window_->shouldClose()) break;
            const auto start = std::chrono::steady_clock::now();
            backend_.surface->pollEvents();
            // A script's events for this frame (0-based) arrive as if from the window.
            if (script_)
                for (auto& shot : script_->apply(timer_.frame(), input_)) pendingShots_.push_back(shot);
            timer_.tick();
            input_.beginFrame();
            update(timer_.deltaSeconds());
            scene_->update(timer_.timeSeconds());
            ctx.beginFrame(swapChain);
            renderFrame(ctx);
            if (window_->windowed()) ctx.blitToSwapChain(swapChain, frameColor());
            // Saved before present: the back buffer still holds this frame to verify against.
            if (options_.frames && timer_.frame() == options_.frames && !options_.screenshot.empty()) {
                pendingShots_.push_back(options_.screenshot);
                finalShotSaved = true;
            }
            const auto shotStart = std::chrono::steady_clock::now();
            for (const auto& shot : pendingShots_) saveAndVerify(shot);
            const auto shotTime = std::chrono::steady_clock::now() - shotStart;   // not the frame's cost
            pendingShots_.clear();
            ctx.present(swapChain);
            // Closing each frame with finish() makes the measured time the frame's real cost.
            ctx.finish();
            frameMs.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start - shotTime).count());
        }
        shutdown();
        if (!options_.screenshot.empty() && !finalShotSaved) saveAndVerify(options_.screenshot);
        printStatistics(frameMs);
        const std::size_t errors = device().validation().count();
        if (errors) {
            std::fprintf(stderr, "%s: %zu validation errors (first: %s)\n", options_.title.c_str(), errors,
                         std::string(id(device().validation().errors().front())).c_str());
            return 1;
        }
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: error: %s\n", options_.title.c_str(), e.what());
        return 1;
    }
}

} // namespace rtgi
