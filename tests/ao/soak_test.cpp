// Soak: the demo's dynamic default scene (a circling light, an orbiting box) rendered at
// 64x64 through EGL, and again on Vulkan (lavapipe here, under the validation layer), for
// RTGI_SOAK_FRAMES frames (2,000 unless set), switching AO method,
// blur and resolution every 100 frames. Each configuration must hold exactly the same
// resources every time it runs (nothing left behind by the rebuilds between), no frame
// within a configuration may allocate, the renderer must give back everything when it
// goes, and resident memory may grow by less than 2 MiB from after warm-up to the end.
//
//     RTGI_SOAK_FRAMES=50000 build/tests/ao/rtgi_soak_tests
#include <gtest/gtest.h>

#include <charconv>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "AOTestCases.h"
#include "DefaultScene.h"
#include "DeviceCounts.h"
#include "ResidentMemory.h"
#include "TestData.h"

namespace rtgi::test {
namespace {
using namespace rtgi::ao;

constexpr int kFramesPerConfiguration = 100;
constexpr int kDefaultFrames = 2000;
constexpr int kWarmupFramesPerConfiguration = 3;
constexpr std::size_t kMaxResidentGrowth = 2u << 20;
constexpr std::uint32_t kSize = 64;

// Frames to run: RTGI_SOAK_FRAMES, a positive whole number, or the default.
std::optional<int> soakFrames(std::string& error) {
    const char* env = std::getenv("RTGI_SOAK_FRAMES");
    if (!env || !*env) return kDefaultFrames;
    const std::string_view text(env);
    int frames = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), frames);
    if (ec != std::errc() || end != text.data() + text.size() || frames <= 0) {
        error = "RTGI_SOAK_FRAMES=\"" + std::string(text) + "\" is not a positive whole number of frames";
        return std::nullopt;
    }
    return frames;
}

struct Configuration {
    std::string name;
    AOSettings settings;
};

// Twelve configurations that change method, blur and resolution from each one to the
// next: every method (and no AO) twice, once with each blur setting and each resolution.
std::vector<Configuration> configurations() {
    std::vector<MethodCase> methods{{"None", AOSettings{.method = AOMethod::None}}};
    methods.insert(methods.end(), methodCases().begin(), methodCases().end());
    const std::size_t n = methods.size();
    std::vector<Configuration> out;
    for (std::size_t i = 0; i < 2 * n; ++i) {
        const MethodCase& m = methods[i % n];
        const bool blur = (i + i / n) % 2 == 1;
        const bool half = (i / 2) % 2 == 1;
        AOSettings s = m.applied({.blur = blur, .halfResolution = half});
        out.push_back({std::string(m.name) + (blur ? " blur" : "") + (half ? " half" : " full"), s});
    }
    return out;
}

// The default scene, a renderer and a frame target on one device.
struct SoakRig {
    explicit SoakRig(render::CRenderDevice& device) : dev(device) {
        frame = dev.createTexture({.width = kSize, .height = kSize, .format = render::Format::RGBA8,
                                   .bind = render::Bind::RenderTarget | render::Bind::ShaderResource,
                                   .label = "soak.frame"});
        frameRtv = dev.createRenderTargetView({.texture = frame});
        onlyFrame = DeviceCounts::of(dev);
        scene = std::make_unique<CDefaultSceneManager>(dev);
        demo::buildDefaultScene(dev, *scene, camera);
        camera.setPerspective(glm::radians(60.0f), 0.1f, 100.0f);
        renderer = std::make_unique<CAORenderer>(dev, resources);
        // A method that traces the scene has its whole BVH from its first frame: a tree arriving
        // from the background a few frames later is an allocation the soak would count.
        renderer->waitForSceneBuild = true;
    }
    ~SoakRig() {
        renderer.reset();
        scene.reset();
        dev.destroyRenderTargetView(frameRtv);
        dev.destroyTexture(frame);
    }
    SoakRig(const SoakRig&) = delete;
    SoakRig& operator=(const SoakRig&) = delete;

    // Frame `index` of the headless demo: scene time advances 1/60 s a frame.
    void render(const AOSettings& settings, long index) {
        const double time = double(index) / 60.0;
        renderer->setSettings(settings);
        scene->update(time);
        CViewport vp{0, 0, kSize, kSize, &camera};
        renderer->render(dev.context(), *scene, camera, vp, {frame, frameRtv}, time);
    }

    render::CRenderDevice& dev;
    CResourceManager resources;
    std::unique_ptr<CDefaultSceneManager> scene;
    CCamera camera;
    render::TextureHandle frame;
    render::RenderTargetViewHandle frameRtv;
    DeviceCounts onlyFrame;   // before the scene and the renderer
    std::unique_ptr<CAORenderer> renderer;
};

double mib(std::size_t bytes) { return double(bytes) / double(1u << 20); }

void soak(const std::string& backendName) {
    std::string envError;
    const std::optional<int> frames = soakFrames(envError);
    ASSERT_TRUE(frames) << envError;

    registerBuiltinBackends();
    render::BackendInstance backend;
    try {
        backend = render::createBackend(backendName, {.width = kSize, .height = kSize});
    } catch (const Error& e) {
        RTGI_SKIP_MISSING() << backendName << " unavailable here: " << e.what();
    }
    render::CRenderDevice& dev = *backend.device;
    SoakRig rig(dev);
    const std::vector<Configuration> configs = configurations();

    // Warm-up: every configuration a few frames, so shaders are compiled and the driver's
    // caches are filled before resident memory is first read.
    long frameIndex = 0;
    for (const Configuration& c : configs)
        for (int i = 0; i < kWarmupFramesPerConfiguration; ++i) rig.render(c.settings, frameIndex++);
    dev.context().finish();
    const std::optional<std::size_t> rssStart = residentBytes();
    ASSERT_TRUE(rssStart) << "no VmRSS in /proc/self/status";

    std::map<std::size_t, DeviceCounts> steady;   // configuration index -> counts
    std::size_t revisits = 0;
    const auto t0 = std::chrono::steady_clock::now();
    int done = 0;
    while (done < *frames) {
        const std::size_t ci = std::size_t(done / kFramesPerConfiguration) % configs.size();
        const Configuration& c = configs[ci];
        const int count = std::min(kFramesPerConfiguration, *frames - done);
        rig.render(c.settings, frameIndex++);
        const DeviceCounts first = DeviceCounts::of(dev);
        for (int i = 1; i < count; ++i) rig.render(c.settings, frameIndex++);
        dev.context().finish();
        const DeviceCounts last = DeviceCounts::of(dev);
        done += count;
        EXPECT_EQ(last, first) << c.name << ": frames " << done - count << ".." << done
                               << " allocated or freed while the settings stayed the same";
        auto [it, fresh] = steady.emplace(ci, last);
        if (!fresh) {
            ++revisits;
            EXPECT_EQ(last, it->second) << c.name << " at frame " << done
                                        << " holds other resources than on its first run";
        }
        if (::testing::Test::HasFailure()) break;   // one broken configuration says enough
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::optional<std::size_t> rssEnd = residentBytes();
    ASSERT_TRUE(rssEnd);
    EXPECT_EQ(dev.validation().count(), 0u);

    rig.renderer.reset();
    rig.scene.reset();
    EXPECT_EQ(DeviceCounts::of(dev), rig.onlyFrame) << "the renderer or the scene left resources behind";

    const long long growth = (long long)(*rssEnd) - (long long)(*rssStart);
    std::cout << "[soak] " << backendName << ": " << done << " frames at " << kSize << "x" << kSize << " (+"
              << configs.size() * kWarmupFramesPerConfiguration << " warm-up), " << configs.size()
              << " configurations every " << kFramesPerConfiguration << " frames, " << revisits
              << " revisits; " << seconds * 1000.0 / done << " ms/frame (" << seconds << " s)\n";
    for (const auto& [ci, counts] : steady) std::cout << "[soak]   " << configs[ci].name << ": " << counts.summary() << "\n";
    std::cout << "[soak] after renderer and scene are gone: " << rig.onlyFrame.summary() << "\n"
              << "[soak] RSS after warm-up " << mib(*rssStart) << " MiB, end " << mib(*rssEnd) << " MiB, growth "
              << double(growth) / double(1u << 20) << " MiB (limit " << mib(kMaxResidentGrowth) << ")\n";
    ::testing::Test::RecordProperty("frames", done);
    ::testing::Test::RecordProperty("ms_per_frame", std::to_string(seconds * 1000.0 / done));
    ::testing::Test::RecordProperty("rss_growth_bytes", std::to_string(growth));
    EXPECT_LT(growth, (long long)kMaxResidentGrowth)
        << "resident memory grew by " << double(growth) / double(1u << 20) << " MiB over " << done << " frames";
}

TEST(Soak, DefaultSceneSwitchingSettingsHoldsSteady) { soak("gl"); }
TEST(SoakOnVulkan, DefaultSceneSwitchingSettingsHoldsSteady) { soak("vulkan"); }

} // namespace
} // namespace rtgi::test
