# Every dependency comes from a Debian package (see packages.txt), found here once.
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL OpenGL)
find_package(GLEW REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(OpenImageIO REQUIRED)
find_package(OpenMesh REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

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
# missing include path. Keep only the paths that exist.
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
