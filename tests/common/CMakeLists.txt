# rtgi_image_compare: golden-image comparison for render tests (ImageCompare.h).
#
# (Debian's OpenImageIO include-path quirk is handled in cmake/Dependencies.cmake.)

add_library(rtgi_image_compare ImageCompare.cpp)
target_include_directories(rtgi_image_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(rtgi_image_compare PRIVATE RTGI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(rtgi_image_compare PUBLIC OpenImageIO::OpenImageIO)
rtgi_warnings(rtgi_image_compare)
