# The packages a program that links the engine needs as well: the engine's libraries are
# static, so even their private dependencies come along at link time. Read twice: by
# Dependencies.cmake for this build and by the installed rtgiConfig.cmake for a consumer.
# The reader defines rtgi_require(<package> [version] [COMPONENTS ...]) first: a required
# find_package here, find_dependency in the package config.
rtgi_require(Threads)
rtgi_require(OpenGL COMPONENTS EGL OpenGL)
rtgi_require(GLEW)
rtgi_require(glfw3 3.3)
rtgi_require(glm)
rtgi_require(PkgConfig)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
rtgi_require(OpenImageIO)
rtgi_require(OpenMesh)
rtgi_require(meshoptimizer)
rtgi_require(Freetype)
rtgi_require(embree 3)
rtgi_require(nlohmann_json 3)

# OpenMesh's Debian config exports plain library names; wrap them in one target.
if(NOT TARGET rtgi::openmesh)
  add_library(rtgi::openmesh INTERFACE IMPORTED)
  if(TARGET OpenMeshCore)
    target_link_libraries(rtgi::openmesh INTERFACE OpenMeshCore OpenMeshTools)
  else()
    target_link_libraries(rtgi::openmesh INTERFACE ${OPENMESH_LIBRARIES})
    target_include_directories(rtgi::openmesh SYSTEM INTERFACE ${OPENMESH_INCLUDE_DIRS})
  endif()
endif()

# Debian's OpenImageIO config lists /usr/include/opencv4 among its include directories,
# but libopenimageio-dev does not pull in OpenCV, and CMake refuses a target with a
# missing include path. Keep only the paths that exist (this is a filter of OIIO's list,
# not a guard on one of ours).
get_target_property(_rtgi_oiio_inc OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
if(_rtgi_oiio_inc)
  set(_rtgi_oiio_kept "")
  foreach(_dir IN LISTS _rtgi_oiio_inc)
    if(EXISTS "${_dir}" OR _dir MATCHES "^\\$<")
      list(APPEND _rtgi_oiio_kept "${_dir}")
    endif()
  endforeach()
  set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_rtgi_oiio_kept}")
endif()
