#include "vulkan/VulkanInstance.h"

#include <dlfcn.h>

#include <cstdlib>
#include <cstring>
#include <string_view>
#include <vector>

#include "core/Error.h"
#include "core/Log.h"
#include "render/BackendRegistry.h"

namespace rtgi::vulkan {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

// The other backends a user could pick instead, for the end of every error message here.
std::string otherBackends() {
    std::string names;
    for (const auto& e : render::registeredBackends())
        if (e.name != "vulkan") names += (names.empty() ? "" : ", ") + e.name;
    return "backends available instead: " + (names.empty() ? std::string("none") : names);
}

[[noreturn]] void fail(const std::string& what) { throw Error("vulkan", what + "; " + otherBackends()); }

VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                         VkDebugUtilsMessageTypeFlagsEXT type,
                                         const VkDebugUtilsMessengerCallbackDataEXT* data, void*) {
    // Warnings of the validation layer are misuse too (a missing barrier, a wrong layout), so
    // they fail tests like errors; the loader's and driver's chatter is only debug output.
    const bool validation = type & VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT;
    const std::string text = std::string(validation ? "Vulkan validation: " : "Vulkan: ") +
                             (data->pMessage ? data->pMessage : "(no message)");
    if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) logError(text);
    else if (validation && (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT)) logError(text);
    else log(LogLevel::Debug, text);
    return VK_FALSE;   // the call that caused it goes on, as a GL call with an error does
}

// Opens the loader and points volk's global functions at it. The library stays open for the
// process's life: function pointers taken from it may outlive any one backend.
void openLoader() {
    const char* env = std::getenv("RTGI_VULKAN_LOADER");
    const std::string path = env && *env ? env : "libvulkan.so.1";
    void* lib = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!lib) fail("the Vulkan loader " + path + " could not be opened (" + dlerror() + "; Debian: libvulkan1)");
    auto getInstanceProcAddr = reinterpret_cast<PFN_vkGetInstanceProcAddr>(dlsym(lib, "vkGetInstanceProcAddr"));
    if (!getInstanceProcAddr) fail("the Vulkan loader " + path + " has no vkGetInstanceProcAddr");
    volkInitializeCustom(getInstanceProcAddr);
    if (volkGetInstanceVersion() < VK_API_VERSION_1_3) fail("the Vulkan loader " + path + " is older than Vulkan 1.3");
}

bool layerInstalled(const char* name) {
    std::uint32_t n = 0;
    vkEnumerateInstanceLayerProperties(&n, nullptr);
    std::vector<VkLayerProperties> layers(n);
    vkEnumerateInstanceLayerProperties(&n, layers.data());
    for (const auto& l : layers)
        if (std::strcmp(l.layerName, name) == 0) return true;
    return false;
}

bool hasExtension(VkPhysicalDevice d, const char* name) {
    std::uint32_t n = 0;
    vkEnumerateDeviceExtensionProperties(d, nullptr, &n, nullptr);
    std::vector<VkExtensionProperties> ext(n);
    vkEnumerateDeviceExtensionProperties(d, nullptr, &n, ext.data());
    for (const auto& e : ext)
        if (std::strcmp(e.extensionName, name) == 0) return true;
    return false;
}

std::optional<std::uint32_t> graphicsComputeFamily(VkPhysicalDevice d) {
    std::uint32_t n = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(d, &n, nullptr);
    std::vector<VkQueueFamilyProperties> families(n);
    vkGetPhysicalDeviceQueueFamilyProperties(d, &n, families.data());
    for (std::uint32_t i = 0; i < n; ++i)
        if ((families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) && (families[i].queueFlags & VK_QUEUE_COMPUTE_BIT))
            return i;
    return std::nullopt;
}

// Empty when the device can run the driver, else what it lacks.
std::string whatItLacks(VkPhysicalDevice d) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(d, &p);
    if (p.apiVersion < VK_API_VERSION_1_3) return "Vulkan " + std::to_string(VK_API_VERSION_MAJOR(p.apiVersion)) + "." +
                                                  std::to_string(VK_API_VERSION_MINOR(p.apiVersion)) + " (needs 1.3)";
    if (!graphicsComputeFamily(d)) return "no queue that does graphics and compute";
    if (!hasExtension(d, VK_EXT_DEPTH_CLIP_CONTROL_EXTENSION_NAME)) return VK_EXT_DEPTH_CLIP_CONTROL_EXTENSION_NAME;
    VkPhysicalDeviceDepthClipControlFeaturesEXT clip{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DEPTH_CLIP_CONTROL_FEATURES_EXT};
    VkPhysicalDeviceVulkan12Features v12{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, .pNext = &clip};
    VkPhysicalDeviceVulkan13Features v13{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES, .pNext = &v12};
    VkPhysicalDeviceFeatures2 f{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, .pNext = &v13};
    vkGetPhysicalDeviceFeatures2(d, &f);
    if (!v13.dynamicRendering) return "dynamicRendering";
    if (!v13.synchronization2) return "synchronization2";
    if (!v12.hostQueryReset) return "hostQueryReset";
    if (!clip.depthClipControl) return "depthClipControl";
    return {};
}

std::optional<std::uint32_t> indexFromEnvironment() {
    const char* env = std::getenv("RTGI_VULKAN_DEVICE");
    if (!env || !*env) return std::nullopt;
    char* end = nullptr;
    const unsigned long v = std::strtoul(env, &end, 10);
    if (*end != '\0' || v > 0xFFFFu) fail(std::string("RTGI_VULKAN_DEVICE='") + env + "' is not a device number");
    return std::uint32_t(v);
}

std::optional<bool> validationFromEnvironment() {
    const char* env = std::getenv("RTGI_VULKAN_VALIDATION");
    if (!env || !*env) return std::nullopt;
    return std::string_view(env) != "0";
}

} // namespace

const char* resultName(VkResult r) {
    switch (r) {
    case VK_SUCCESS: return "VK_SUCCESS";
    case VK_NOT_READY: return "VK_NOT_READY";
    case VK_TIMEOUT: return "VK_TIMEOUT";
    case VK_ERROR_OUT_OF_HOST_MEMORY: return "VK_ERROR_OUT_OF_HOST_MEMORY";
    case VK_ERROR_OUT_OF_DEVICE_MEMORY: return "VK_ERROR_OUT_OF_DEVICE_MEMORY";
    case VK_ERROR_INITIALIZATION_FAILED: return "VK_ERROR_INITIALIZATION_FAILED";
    case VK_ERROR_DEVICE_LOST: return "VK_ERROR_DEVICE_LOST";
    case VK_ERROR_LAYER_NOT_PRESENT: return "VK_ERROR_LAYER_NOT_PRESENT";
    case VK_ERROR_EXTENSION_NOT_PRESENT: return "VK_ERROR_EXTENSION_NOT_PRESENT";
    case VK_ERROR_FEATURE_NOT_PRESENT: return "VK_ERROR_FEATURE_NOT_PRESENT";
    case VK_ERROR_INCOMPATIBLE_DRIVER: return "VK_ERROR_INCOMPATIBLE_DRIVER";
    case VK_ERROR_FORMAT_NOT_SUPPORTED: return "VK_ERROR_FORMAT_NOT_SUPPORTED";
    case VK_ERROR_OUT_OF_POOL_MEMORY: return "VK_ERROR_OUT_OF_POOL_MEMORY";
    default: return "VkResult error";
    }
}

VulkanInstance::VulkanInstance(const InstanceOptions& options) {
    openLoader();
    createInstance(validationFromEnvironment().value_or(options.validation));
    const auto fromEnv = indexFromEnvironment();
    pickPhysicalDevice(fromEnv ? fromEnv : options.deviceIndex);
    createDevice();
}

VulkanInstance::~VulkanInstance() {
    if (device_) vkDestroyDevice(device_, nullptr);
    if (messenger_) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy) destroy(instance_, messenger_, nullptr);
    }
    if (instance_) vkDestroyInstance(instance_, nullptr);
}

void VulkanInstance::createInstance(bool validation) {
    if (validation && !layerInstalled(kValidationLayer))
        fail(std::string("validation asked for but ") + kValidationLayer +
             " is not installed (Debian: vulkan-validationlayers; RTGI_VULKAN_VALIDATION=0 runs without it)");
    const VkApplicationInfo app{.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO, .pApplicationName = "rtgi",
                                .pEngineName = "rtgi", .apiVersion = VK_API_VERSION_1_3};
    VkDebugUtilsMessengerCreateInfoEXT messenger{
        .sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT,
        .messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT,
        .messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT,
        .pfnUserCallback = onMessage};
    // Synchronization validation too: a missing barrier is a hazard the layer reports, which
    // on lavapipe (it runs commands in order) would otherwise never show in a picture.
    const VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
    const VkValidationFeaturesEXT features{.sType = VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT, .pNext = &messenger,
                                           .enabledValidationFeatureCount = 1, .pEnabledValidationFeatures = enables};
    const char* layers[] = {kValidationLayer};
    const char* extensions[] = {VK_EXT_DEBUG_UTILS_EXTENSION_NAME};
    // Chained into the instance's own create info, the messenger also hears about
    // vkCreateInstance and vkDestroyInstance.
    const VkInstanceCreateInfo info{.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO,
                                    .pNext = validation ? &features : nullptr,
                                    .pApplicationInfo = &app,
                                    .enabledLayerCount = validation ? 1u : 0u,
                                    .ppEnabledLayerNames = layers,
                                    .enabledExtensionCount = validation ? 1u : 0u,
                                    .ppEnabledExtensionNames = extensions};
    const VkResult r = vkCreateInstance(&info, nullptr, &instance_);
    if (r != VK_SUCCESS)
        fail(std::string("vkCreateInstance failed: ") + resultName(r) +
             (r == VK_ERROR_INCOMPATIBLE_DRIVER ? " (no Vulkan 1.3 driver: Debian's mesa-vulkan-drivers has lavapipe)" : ""));
    volkLoadInstance(instance_);
    if (!validation) return;
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
    if (!create || create(instance_, &messenger, nullptr, &messenger_) != VK_SUCCESS)
        fail("the validation layer is loaded but its debug messenger could not be made");
}

void VulkanInstance::pickPhysicalDevice(std::optional<std::uint32_t> index) {
    std::uint32_t n = 0;
    vkEnumeratePhysicalDevices(instance_, &n, nullptr);
    std::vector<VkPhysicalDevice> devices(n);
    vkEnumeratePhysicalDevices(instance_, &n, devices.data());
    if (devices.empty())
        fail("no Vulkan device found (the loader lists none: is a driver installed? Debian: mesa-vulkan-drivers)");
    std::string seen;
    std::optional<std::uint32_t> chosen;
    bool chosenDiscrete = false;
    for (std::uint32_t i = 0; i < n; ++i) {
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(devices[i], &p);
        const std::string lacks = whatItLacks(devices[i]);
        seen += (seen.empty() ? "" : ", ") + std::to_string(i) + ": " + p.deviceName +
                (lacks.empty() ? std::string() : " (lacks " + lacks + ")");
        const bool discrete = p.deviceType == VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU;
        if (lacks.empty() && (!chosen || (discrete && !chosenDiscrete))) {
            chosen = i;
            chosenDiscrete = discrete;
        }
    }
    if (index) {
        if (*index >= n) fail("device " + std::to_string(*index) + " asked for (RTGI_VULKAN_DEVICE or the device option), but the devices are " + seen);
        if (const std::string lacks = whatItLacks(devices[*index]); !lacks.empty())
            fail("device " + std::to_string(*index) + " cannot run rtgi, it lacks " + lacks + "; the devices are " + seen);
        chosen = index;
    }
    if (!chosen) fail("no Vulkan device can run rtgi; the devices are " + seen);
    physical_ = devices[*chosen];
    vkGetPhysicalDeviceProperties(physical_, &properties_);
    queueFamily_ = *graphicsComputeFamily(physical_);
}

void VulkanInstance::createDevice() {
    VkPhysicalDeviceFeatures available;
    vkGetPhysicalDeviceFeatures(physical_, &available);
    features_.fillModeNonSolid = available.fillModeNonSolid;
    features_.samplerAnisotropy = available.samplerAnisotropy;
    features_.customBorderColor = hasExtension(physical_, VK_EXT_CUSTOM_BORDER_COLOR_EXTENSION_NAME);

    VkPhysicalDeviceVulkan13Features v13Available{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 query{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, .pNext = &v13Available};
    vkGetPhysicalDeviceFeatures2(physical_, &query);

    std::vector<const char*> extensions = {VK_EXT_DEPTH_CLIP_CONTROL_EXTENSION_NAME};
    if (features_.customBorderColor) extensions.push_back(VK_EXT_CUSTOM_BORDER_COLOR_EXTENSION_NAME);
    VkPhysicalDeviceCustomBorderColorFeaturesEXT border{
        .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_CUSTOM_BORDER_COLOR_FEATURES_EXT,
        .customBorderColors = VK_TRUE, .customBorderColorWithoutFormat = VK_TRUE};
    VkPhysicalDeviceDepthClipControlFeaturesEXT clip{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DEPTH_CLIP_CONTROL_FEATURES_EXT,
                                                     .pNext = features_.customBorderColor ? &border : nullptr,
                                                     .depthClipControl = VK_TRUE};
    VkPhysicalDeviceVulkan12Features v12{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, .pNext = &clip,
                                         .hostQueryReset = VK_TRUE};
    VkPhysicalDeviceVulkan13Features v13{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES, .pNext = &v12,
                                         .robustImageAccess = v13Available.robustImageAccess,
                                         .synchronization2 = VK_TRUE, .dynamicRendering = VK_TRUE,
                                         .maintenance4 = VK_TRUE};   // SPIR-V 1.6 work-group sizes (LocalSizeId)
    VkPhysicalDeviceFeatures2 features{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, .pNext = &v13};
    // Out-of-range buffer and image reads (robustImageAccess below: a texelFetch outside the
    // level) give zeros or a texel, as Mesa's GL does, instead of undefined behaviour (on
    // lavapipe: a crash in its worker thread).
    features.features.robustBufferAccess = available.robustBufferAccess;
    features.features.fillModeNonSolid = available.fillModeNonSolid;
    features.features.samplerAnisotropy = available.samplerAnisotropy;
    features.features.fragmentStoresAndAtomics = available.fragmentStoresAndAtomics;
    features.features.vertexPipelineStoresAndAtomics = available.vertexPipelineStoresAndAtomics;
    const float priority = 1.0f;
    const VkDeviceQueueCreateInfo queue{.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO,
                                        .queueFamilyIndex = queueFamily_, .queueCount = 1, .pQueuePriorities = &priority};
    const VkDeviceCreateInfo info{.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, .pNext = &features,
                                  .queueCreateInfoCount = 1, .pQueueCreateInfos = &queue,
                                  .enabledExtensionCount = std::uint32_t(extensions.size()),
                                  .ppEnabledExtensionNames = extensions.data()};
    const VkResult r = vkCreateDevice(physical_, &info, nullptr, &device_);
    if (r != VK_SUCCESS) fail(std::string("vkCreateDevice failed: ") + resultName(r));
    vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);

    std::uint32_t n = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &n, nullptr);
    std::vector<VkQueueFamilyProperties> families(n);
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &n, families.data());
    timestampBits_ = families[queueFamily_].timestampValidBits;
}

} // namespace rtgi::vulkan
