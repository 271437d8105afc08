# rtgi_image_compare: golden-image comparison for render tests (ImageCompare.h).
#
# Debian's OpenImageIO config lists /usr/include/opencv4 among its include directories,
# but libopenimageio-dev does not pull in OpenCV, and CMake refuses a target with a
# missing include path. Drop the paths that do not exist.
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

add_library(rtgi_image_compare ImageCompare.cpp)
target_include_directories(rtgi_image_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(rtgi_image_compare PRIVATE RTGI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(rtgi_image_compare PUBLIC OpenImageIO::OpenImageIO)
rtgi_warnings(rtgi_image_compare)
