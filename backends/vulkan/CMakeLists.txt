# The Vulkan driver behind the backend interface, registered as "vulkan". Built only where
# its packages are found (cmake/VulkanDependencies.cmake: libvulkan-dev, libshaderc-dev,
# glslang-dev, spirv-tools, libvulkan-volk-dev); without them the build goes on with gl and
# null, and the backend table simply has no "vulkan" row. The loader itself is opened at run
# time (VulkanInstance.h), so no program needs libvulkan.so.1 to start.
include(${PROJECT_SOURCE_DIR}/cmake/VulkanDependencies.cmake)
if(NOT RTGI_VULKAN_DEPENDENCIES_FOUND)
  message(STATUS "rtgi: no Vulkan backend (${RTGI_VULKAN_DEPENDENCIES_MISSING})")
  return()
endif()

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
  ${VOLK_SOURCE}
)
# volk.c is Debian's, compiled as it is: its dlsym casts are what -Wpedantic objects to.
set_source_files_properties(${VOLK_SOURCE} PROPERTIES COMPILE_OPTIONS "-Wno-pedantic")
target_include_directories(rtgi_backend_vulkan PUBLIC ${PROJECT_SOURCE_DIR}/backends)
target_include_directories(rtgi_backend_vulkan SYSTEM PUBLIC ${VOLK_INCLUDE_DIR})
target_compile_definitions(rtgi_backend_vulkan PUBLIC VK_NO_PROTOTYPES)
target_link_libraries(rtgi_backend_vulkan PUBLIC rtgi_render Vulkan::Headers ${CMAKE_DL_LIBS}
  PRIVATE rtgi_backend_common PkgConfig::SHADERC glslang::glslang glslang::SPIRV SPIRV-Tools-opt SPIRV-Tools-static)
rtgi_warnings(rtgi_backend_vulkan)
