// What only the Vulkan backend has to prove: the validation layer's messages fail tests as
// GL errors do, device selection fails with errors that say what there is, its pictures
// are GL's, and frames in flight give back what they held.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <optional>

#include "BackendFixture.h"
#include "LoggedErrorCheck.h"
#include "core/Log.h"
#include "gl/GLBackend.h"
#include "vulkan/VulkanBackend.h"
#include "vulkan/VulkanDriver.h"

namespace rtgi::test {
namespace {
using namespace render;

// Sets an environment variable for one scope, then restores it.
class ScopedEnv {
public:
    ScopedEnv(const char* name, const char* value) : name_(name) {
        if (const char* old = std::getenv(name)) old_ = old;
        setenv(name, value, 1);
    }
    ~ScopedEnv() {
        if (old_) setenv(name_, old_->c_str(), 1);
        else unsetenv(name_);
    }

private:
    const char* name_;
    std::optional<std::string> old_;
};

std::string creationError(const BackendOptions& options = {.width = 8, .height = 8}) {
    registerBuiltinBackends();
    try {
        createBackend("vulkan", options);
    } catch (const Error& e) {
        return e.what();
    }
    return {};
}

// A Vulkan call the validation layer refuses: a buffer of size 0.
void createBufferOfSizeZero(VkDevice device) {
    const VkBufferCreateInfo info{.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO, .size = 0,
                                  .usage = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, .sharingMode = VK_SHARING_MODE_EXCLUSIVE};
    VkBuffer buffer = VK_NULL_HANDLE;
    if (vkCreateBuffer(device, &info, nullptr, &buffer) == VK_SUCCESS) vkDestroyBuffer(device, buffer, nullptr);
}

TEST(VulkanValidation, IsOnInTestsAndSaysSo) {
    registerBuiltinBackends();
    auto b = createBackend("vulkan", {.width = 8, .height = 8});
    EXPECT_NE(b.device->info().version.find("validation on"), std::string::npos) << b.device->info().version;
}

TEST(VulkanValidation, AMisuseIsLoggedAsAnErrorAndFailsTheTest) {
    vulkan::VulkanInstance vk({.validation = true});
    ASSERT_TRUE(vk.validation());
    LoggedErrorCheck* check = LoggedErrorCheck::active();
    ASSERT_NE(check, nullptr);
    // Unexpected, the validation message is a test failure naming the rule broken...
    EXPECT_NONFATAL_FAILURE(
        {
            createBufferOfSizeZero(vk.device());
            check->report("by the probe");
        },
        "VUID-VkBufferCreateInfo-size");
    // ...and expected, it is allowed (and must come).
    ExpectLoggedErrors expected{"VUID-VkBufferCreateInfo-size"};
    createBufferOfSizeZero(vk.device());
}

TEST(VulkanDevice, ABadDeviceNumberNamesTheDevicesThereAre) {
    {
        ScopedEnv env("RTGI_VULKAN_DEVICE", "97");
        const std::string e = creationError();
        EXPECT_NE(e.find("device 97"), std::string::npos) << e;
        EXPECT_NE(e.find("0: "), std::string::npos) << "the list of devices: " << e;
        EXPECT_NE(e.find("backends available instead: null, gl"), std::string::npos) << e;
    }
    {
        ScopedEnv env("RTGI_VULKAN_DEVICE", "first");
        const std::string e = creationError();
        EXPECT_NE(e.find("RTGI_VULKAN_DEVICE='first' is not a device number"), std::string::npos) << e;
    }
    // The option does the same as the variable; device 0 exists wherever this test runs.
    EXPECT_EQ(creationError({.width = 8, .height = 8, .specific = vulkan::VulkanOptions{.device = 0}}), "");
    EXPECT_NE(creationError({.width = 8, .height = 8, .specific = vulkan::VulkanOptions{.device = 97}}).find("device 97"),
              std::string::npos);
}

TEST(VulkanDevice, NoDriverIsAClearErrorThatNamesTheOtherBackends) {
    // The loader finds drivers through these; pointing them at nothing leaves it none.
    ScopedEnv icd("VK_ICD_FILENAMES", "/nonexistent/rtgi-no-driver.json");
    ScopedEnv driverFiles("VK_DRIVER_FILES", "/nonexistent/rtgi-no-driver.json");
    // Without validation: with it, the loader's own complaint would reach the log as an error.
    const std::string e = creationError({.width = 8, .height = 8, .debug = false});
    ASSERT_FALSE(e.empty()) << "a backend was made without a driver";
    EXPECT_TRUE(e.find("no Vulkan device found") != std::string::npos ||
                e.find("VK_ERROR_INCOMPATIBLE_DRIVER") != std::string::npos) << e;
    EXPECT_NE(e.find("backends available instead: null, gl"), std::string::npos) << e;
}

TEST(VulkanDevice, NoLoaderIsAClearErrorThatNamesTheOtherBackends) {
    ScopedEnv loader("RTGI_VULKAN_LOADER", "/nonexistent/libvulkan.so.1");
    const std::string e = creationError();
    EXPECT_NE(e.find("the Vulkan loader /nonexistent/libvulkan.so.1 could not be opened"), std::string::npos) << e;
    EXPECT_NE(e.find("Debian: libvulkan1"), std::string::npos) << e;
    EXPECT_NE(e.find("backends available instead: null, gl"), std::string::npos) << e;
}

TEST(VulkanDevice, AWindowIsRefusedWithAReason) {
    const std::string e = creationError({.width = 8, .height = 8, .window = true});
    EXPECT_NE(e.find("windows are not implemented yet"), std::string::npos) << e;
}

// ---- the same draw on GL and on Vulkan ---------------------------------------------------

// Varyings declared in another order than the vertex shader writes them (matched by name),
// gl_InstanceID with a first instance, a depth test where the two instances overlap,
// back faces culled, and gl_FragCoord: everything in which the two APIs count differently.
const char* kSceneVS = R"(#version 450 core
layout(location = 0) in vec2 position;
layout(location = 1) in vec4 offsetDepth;   // per instance: xy offset, z depth
out vec3 tint;
out float shade;
void main() {
    tint = vec3(gl_InstanceID == 0 ? 1.0 : 0.0, gl_InstanceID == 1 ? 1.0 : 0.0, 0.25);
    shade = 0.5 + 0.5 * position.y;
    gl_Position = vec4(position * 0.6 + offsetDepth.xy, offsetDepth.z, 1.0);
}
)";
const char* kSceneFS = R"(#version 450 core
in float shade;
in vec3 tint;
out vec4 color;
void main() { color = vec4(tint * shade, gl_FragCoord.y < 8.0 ? 1.0 : 0.5); }
)";

std::vector<std::byte> drawScene(const std::string& backend) {
    registerBuiltinBackends();
    BackendInstance b = backend == "gl" ? createBackend("gl", {.width = 24, .height = 16, .specific = gl::GLOptions{.context = "egl"}})
                                        : createBackend("vulkan", {.width = 24, .height = 16});
    CRenderDevice& dev = *b.device;
    CRenderContext& ctx = dev.context();
    auto color = dev.createTexture({.width = 24, .height = 16, .bind = Bind::RenderTarget | Bind::ShaderResource});
    auto depth = dev.createTexture({.width = 24, .height = 16, .format = Format::Depth24, .bind = Bind::DepthStencil});
    auto rtv = dev.createRenderTargetView({.texture = color});
    auto dsv = dev.createDepthStencilView({.texture = depth});
    auto program = dev.createProgram({.vertexSource = kSceneVS, .fragmentSource = kSceneFS, .vertexName = "scene.vert",
                                      .fragmentName = "scene.frag"});
    PipelineDesc d{.program = program};
    d.layout.attributes[0] = {VertexFormat::Float2, 0, 0, 0};
    d.layout.attributes[1] = {VertexFormat::Float4, 1, 0, 1};
    d.layout.buffers[0] = {8, false};
    d.layout.buffers[1] = {16, true};
    auto pipeline = dev.createPipeline(d);   // culls back faces: the second triangle is clockwise
    const float triangles[] = {-1, -1, 1, -1, -0.5f, 1,     // counter-clockwise: drawn
                               -1, 1, 1, 1, 0, -1};         // clockwise: culled
    const float instances[] = {9, 9, 0, 0,                  // skipped by firstInstance = 1
                               -0.3f, 0, 0.5f, 0, 0.3f, 0.1f, -0.5f, 0};
    auto vb = dev.createBuffer({.size = sizeof triangles, .initialData = triangles});
    auto ib = dev.createBuffer({.size = sizeof instances, .initialData = instances});
    ctx.beginRenderPass({.colors = {{.view = rtv, .load = LoadAction::Clear, .clear = {0, 0, 1, 1}}},
                         .depth = {.view = dsv, .load = LoadAction::Clear}});
    ctx.setPipeline(pipeline);
    ctx.setVertexBuffer(0, vb);
    ctx.setVertexBuffer(1, ib);
    ctx.draw(6, 0, 2, 1);
    ctx.endRenderPass();
    std::vector<std::byte> px;
    EXPECT_TRUE(ctx.readPixels(color, px));
    EXPECT_EQ(dev.validation().count(), 0u);
    return px;
}

TEST(VulkanPictures, TheSameDrawReadsBackAsOnGL) {
    std::vector<std::byte> gl;
    try {
        gl = drawScene("gl");
    } catch (const Error& e) {
        RTGI_SKIP_MISSING() << "GL on EGL unavailable here: " << e.what();
    }
    const std::vector<std::byte> vk = drawScene("vulkan");
    ASSERT_EQ(gl.size(), vk.size());
    std::size_t differing = 0, red = 0, green = 0;
    for (std::size_t i = 0; i < gl.size(); i += 4) {
        bool same = true;
        for (int c = 0; c < 4; ++c) same &= std::abs(int(gl[i + c]) - int(vk[i + c])) <= 1;
        differing += !same;
        red += int(vk[i]) > 32;
        green += int(vk[i + 1]) > 32;
    }
    // Both instances are visible (the nearer green one in front), or the comparison proves little.
    EXPECT_GT(red, 10u);
    EXPECT_GT(green, 10u);
    EXPECT_EQ(differing, 0u) << "of " << gl.size() / 4 << " pixels";
}

// ---- frames in flight --------------------------------------------------------------------

TEST(VulkanFrames, WhatFramesCreateAndDestroyIsGivenBack) {
    auto driver = std::make_unique<vulkan::VulkanDriver>(vulkan::VulkanDriverOptions{.width = 16, .height = 16});
    vulkan::VulkanDriver* vk = driver.get();
    CRenderDevice dev(std::move(driver));
    CRenderContext& ctx = dev.context();
    const SwapChainHandle sc = dev.swapChain();
    auto frame = [&](float shade) {
        ctx.beginFrame(sc);
        auto t = dev.createTexture({.width = 64, .height = 64, .bind = Bind::RenderTarget | Bind::ShaderResource});
        auto v = dev.createRenderTargetView({.texture = t});
        auto b = dev.createBuffer({.size = 4096, .bind = Bind::Uniform});
        ctx.updateBuffer(b, &shade, sizeof shade);
        ctx.beginRenderPass({.colors = {{.view = v, .load = LoadAction::Clear, .clear = {shade, 0, 0, 1}}}});
        ctx.endRenderPass();
        ctx.blitToSwapChain(sc, t);
        dev.destroyRenderTargetView(v);
        dev.destroyTexture(t);
        dev.destroyBuffer(b);
        ctx.present(sc);
    };
    for (int i = 0; i < 4; ++i) frame(0.5f);   // staging chunks, the swap chain: made once
    ctx.finish();                              // the GPU idle: every frame's releases ran
    const std::size_t steady = vk->deviceMemoryBytes();
    for (int i = 0; i < 40; ++i) frame(float(i % 2));
    EXPECT_GT(vk->deviceMemoryBytes(), steady) << "the last frame's resources wait for its fence";
    ctx.finish();
    EXPECT_EQ(vk->deviceMemoryBytes(), steady);
    EXPECT_EQ(dev.validation().count(), 0u);
}

} // namespace
} // namespace rtgi::test
