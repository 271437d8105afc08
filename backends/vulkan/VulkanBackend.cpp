#include "vulkan/VulkanBackend.h"

#include <any>

#include "common/HeadlessSurface.h"
#include "core/Error.h"
#include "core/Log.h"
#include "render/BackendRegistry.h"
#include "vulkan/VulkanDriver.h"

namespace rtgi::vulkan {
namespace {

render::BackendInstance createVulkan(const render::BackendOptions& o) {
    VulkanOptions vo;
    if (o.specific.has_value()) {
        const auto* given = std::any_cast<VulkanOptions>(&o.specific);
        if (!given) throw Error("vulkan", std::string("backend options of another backend (") + o.specific.type().name() + ")");
        vo = *given;
    }
    if (o.window) throw Error("vulkan", "windows are not implemented yet: run headless, or pick --backend gl for a window");
    const std::uint32_t w = o.width ? o.width : 640, h = o.height ? o.height : 480;
    auto driver = std::make_unique<VulkanDriver>(
        VulkanDriverOptions{.instance = {.validation = o.debug, .deviceIndex = vo.device}, .width = w, .height = h});
    const render::DeviceInfo info = driver->info();
    logInfo("vulkan: " + info.renderer + ", " + info.version + ", headless");
    render::BackendInstance b;
    b.surface = std::make_unique<backends::HeadlessSurface>(w, h, "headless");
    b.device = std::make_unique<render::CRenderDevice>(std::move(driver));
    return b;
}

} // namespace

void registerVulkanBackend() {
    render::registerBackend({"vulkan", "Vulkan 1.3 (headless; lavapipe or any GPU; RTGI_VULKAN_DEVICE=N picks one)",
                             createVulkan});
}

} // namespace rtgi::vulkan
