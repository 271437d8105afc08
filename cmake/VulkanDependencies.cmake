# The packages of the Vulkan backend (backends/vulkan), all optional: without them the build
# has no Vulkan backend. Read twice, like EngineDependencies.cmake: by backends/vulkan for this
# build, and by the installed rtgiConfig.cmake of a build that has the backend (its static
# library brings shaderc, glslang and SPIRV-Tools to the consumer's link). Sets
# RTGI_VULKAN_DEPENDENCIES_FOUND.
find_package(Vulkan QUIET)                         # the headers (libvulkan-dev); the loader opens at run time
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  # shaderc's static library (Debian's libshaderc_combined.a holds shaderc alone), with the
  # static glslang and SPIRV-Tools it was built against. Debian's libshaderc.so is not used:
  # it carries part of glslang and leaves the rest unresolved, and linking the rest beside it
  # crashes inside glslang (two copies, one ABI apart).
  pkg_check_modules(SHADERC QUIET IMPORTED_TARGET shaderc_combined)
endif()
find_package(glslang CONFIG QUIET)
find_package(SPIRV-Tools-opt CONFIG QUIET)
# volk (libvulkan-volk-dev: a header and its one source file) opens the loader at run time.
find_path(VOLK_INCLUDE_DIR volk.h)
find_file(VOLK_SOURCE volk.c HINTS ${VOLK_INCLUDE_DIR})
if(Vulkan_FOUND AND SHADERC_FOUND AND glslang_FOUND AND SPIRV-Tools-opt_FOUND AND VOLK_SOURCE)
  set(RTGI_VULKAN_DEPENDENCIES_FOUND TRUE)
else()
  set(RTGI_VULKAN_DEPENDENCIES_FOUND FALSE)
  set(RTGI_VULKAN_DEPENDENCIES_MISSING "found: Vulkan headers ${Vulkan_FOUND}, shaderc ${SHADERC_FOUND}, glslang ${glslang_FOUND}, SPIRV-Tools-opt ${SPIRV-Tools-opt_FOUND}, volk ${VOLK_SOURCE}")
endif()
