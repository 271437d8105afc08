# rtgi: real-time global illumination after Zigo (2008). One project; the layout is
# apps -> engine -> render interface <- backends (see docs/engine.md).
cmake_minimum_required(VERSION 3.20)
project(rtgi VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RTGI_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RTGI_BUILD_BENCHMARKS "Build rtgi-bench (Google Benchmark)" ON)
option(RTGI_BUILD_FUZZERS "Build libFuzzer harnesses (needs clang)" OFF)
option(RTGI_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RTGI_SANITIZE_THREAD "Build with ThreadSanitizer (not with RTGI_SANITIZE)" OFF)

include(GNUInstallDirs)

# ccache, when installed (packages.txt lists it), lets the test, sanitizer and fuzz builds
# share the objects they have in common and makes a rebuild on the same machine cheap.
find_program(RTGI_CCACHE ccache)
if(RTGI_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${RTGI_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${RTGI_CCACHE})
endif()
include(cmake/Dependencies.cmake)
include(cmake/Warnings.cmake)

if(RTGI_SANITIZE AND RTGI_SANITIZE_THREAD)
  message(FATAL_ERROR "RTGI_SANITIZE and RTGI_SANITIZE_THREAD exclude each other: configure two build folders")
endif()
if(RTGI_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(RTGI_SANITIZE_THREAD)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

# Where the installed programs find their shaders and fonts; the build tree uses the
# source tree's copy so no install step is needed to run from build/.
set(RTGI_DATA_INSTALL_DIR "${CMAKE_INSTALL_DATADIR}/rtgi")

add_subdirectory(engine)
add_subdirectory(backends)
add_subdirectory(apps)
if(RTGI_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(RTGI_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  include(cmake/Layers.cmake)
  rtgi_write_layers(${CMAKE_BINARY_DIR}/layers.tsv)   # read by Layers.IncludesPointDown
endif()
if(RTGI_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
include(cmake/Package.cmake)

install(DIRECTORY shaders/ DESTINATION ${RTGI_DATA_INSTALL_DIR}/shaders)
install(DIRECTORY scenes/ DESTINATION ${RTGI_DATA_INSTALL_DIR}/scenes)

# The installer (thesis 4.1.2): `cpack` in a build folder makes rtgi_<version>_<arch>.deb
# and a .tar.gz of the same tree. Installed programs find their shaders and scenes in
# <prefix>/share/rtgi (CResourceManager::installDataDir), fonts in fonts-dejavu-core.
set(CPACK_GENERATOR "DEB;TGZ")
set(CPACK_PACKAGE_NAME "rtgi")
set(CPACK_PACKAGE_VENDOR "rtgi project")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Real-time ambient occlusion demo after Zigo (2008): SSAO and HAAO")
set(CPACK_PACKAGE_CONTACT "rtgi maintainers <rtgi@localhost>")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "rtgi maintainers <rtgi@localhost>")
set(CPACK_DEBIAN_PACKAGE_SECTION "graphics")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-dejavu-core")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "assimp-testmodels")
set(CPACK_STRIP_FILES ON)
include(CPack)
