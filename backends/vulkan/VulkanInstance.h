#pragma once
// Where the Vulkan driver's instance, device and queue come from.
//
//     VulkanInstance vk({.validation = true});            // throws rtgi::Error on failure
//     VkDevice device = vk.device();                        // one graphics+compute queue
//
// Device choice: any physical device with Vulkan 1.3 and the features the driver relies on
// (dynamic rendering, synchronization2, host query reset, VK_EXT_depth_clip_control for GL's
// clip-space depth range). `deviceIndex` (or the environment variable RTGI_VULKAN_DEVICE)
// names one by its position in vkEnumeratePhysicalDevices' list; without it the first
// discrete GPU wins, then any suitable device (lavapipe, Mesa's CPU driver, in CI). Every
// failure is an rtgi::Error that names what is missing and what there is: the devices seen
// with why each was refused, or the loader's result.
//
// The loader: libvulkan.so.1 is opened at run time (through volk), not linked, so every rtgi
// program runs where there is no Vulkan at all, and the Vulkan backend then fails with an
// error naming the loader and its package (RTGI_VULKAN_LOADER=PATH opens another one).
// volk's function pointers are loaded per instance through the loader's trampolines (never
// per device), so several instances and devices in one process each dispatch correctly.
//
// Validation: with `validation` on, the Khronos validation layer is enabled and every message
// it sends arrives in the engine log through a VK_EXT_debug_utils messenger (errors and
// warnings at error level, so the tests' LoggedErrorCheck fails a test on any of them, as it
// does on a GL error). RTGI_VULKAN_VALIDATION=0 or 1 overrides the option; asking for
// validation where the layer is not installed is an error naming the package
// (vulkan-validationlayers), not a silent run without it.
#include <volk.h>

#include <cstdint>
#include <optional>
#include <string>

namespace rtgi::vulkan {

struct InstanceOptions {
    bool validation = true;
    std::optional<std::uint32_t> deviceIndex;   // RTGI_VULKAN_DEVICE overrides
};

// Optional device features the driver uses where the device has them.
struct DeviceFeatures {
    bool fillModeNonSolid = false;   // wireframe
    bool samplerAnisotropy = false;
    bool customBorderColor = false;  // SamplerDesc::borderColor other than black/white
};

class VulkanInstance {
public:
    explicit VulkanInstance(const InstanceOptions& options);
    ~VulkanInstance();
    VulkanInstance(const VulkanInstance&) = delete;
    VulkanInstance& operator=(const VulkanInstance&) = delete;

    VkInstance instance() const { return instance_; }
    VkPhysicalDevice physicalDevice() const { return physical_; }
    VkDevice device() const { return device_; }
    VkQueue queue() const { return queue_; }
    std::uint32_t queueFamily() const { return queueFamily_; }
    const VkPhysicalDeviceProperties& properties() const { return properties_; }
    const DeviceFeatures& features() const { return features_; }
    bool validation() const { return messenger_ != VK_NULL_HANDLE; }
    std::uint32_t timestampValidBits() const { return timestampBits_; }

private:
    void createInstance(bool validation);
    void pickPhysicalDevice(std::optional<std::uint32_t> index);
    void createDevice();

    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties_{};
    DeviceFeatures features_;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    std::uint32_t queueFamily_ = 0;
    std::uint32_t timestampBits_ = 0;
};

// "VK_ERROR_OUT_OF_DEVICE_MEMORY" and friends, for error messages.
const char* resultName(VkResult r);

} // namespace rtgi::vulkan
