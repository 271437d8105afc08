# The Vulkan driver behind the backend interface, registered as "vulkan". Built only where
# the Vulkan loader (libvulkan-dev) and shaderc (libshaderc-dev) are found; without them the
# build goes on with gl and null, and the backend table simply has no "vulkan" row.
find_package(Vulkan QUIET)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(SHADERC QUIET IMPORTED_TARGET shaderc_combined)
endif()
# shaderc's static library (libshaderc_combined.a, Debian's holds shaderc alone) with the
# static glslang and SPIRV-Tools it was built against (glslang-dev, spirv-tools). Debian's
# libshaderc.so is not used: it carries part of glslang and leaves the rest unresolved, and
# linking the rest beside it crashes inside glslang (two copies, one ABI apart).
find_package(glslang CONFIG QUIET)
find_package(SPIRV-Tools-opt CONFIG QUIET)
if(NOT Vulkan_FOUND OR NOT SHADERC_FOUND OR NOT glslang_FOUND OR NOT SPIRV-Tools-opt_FOUND)
  message(STATUS "rtgi: no Vulkan backend (found: Vulkan loader ${Vulkan_FOUND}, shaderc ${SHADERC_FOUND}, "
                 "glslang ${glslang_FOUND}, SPIRV-Tools-opt ${SPIRV-Tools-opt_FOUND})")
  set(RTGI_HAVE_VULKAN_BACKEND OFF PARENT_SCOPE)
  return()
endif()
set(RTGI_HAVE_VULKAN_BACKEND ON PARENT_SCOPE)

add_library(rtgi_backend_vulkan
  VulkanBackend.cpp
  VulkanInstance.cpp
  VulkanShaderCompiler.cpp
  SpirvInterface.cpp
  VulkanFormats.cpp
  VulkanMemory.cpp
  VulkanFrames.cpp
  VulkanDriver.cpp
  VulkanPipelines.cpp
  VulkanTransfers.cpp
)
target_include_directories(rtgi_backend_vulkan PUBLIC ${PROJECT_SOURCE_DIR}/backends)
target_link_libraries(rtgi_backend_vulkan PUBLIC rtgi_render Vulkan::Vulkan PRIVATE PkgConfig::SHADERC glslang::glslang glslang::SPIRV
  SPIRV-Tools-opt SPIRV-Tools-static)
rtgi_warnings(rtgi_backend_vulkan)
