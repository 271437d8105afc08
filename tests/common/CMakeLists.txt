# rtgi_image_compare: golden-image comparison for render tests (ImageCompare.h).
#
# (Debian's OpenImageIO include-path quirk is handled in cmake/Dependencies.cmake.)

add_library(rtgi_image_compare ImageCompare.cpp)
target_include_directories(rtgi_image_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(rtgi_image_compare PRIVATE RTGI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(rtgi_image_compare PUBLIC OpenImageIO::OpenImageIO)
rtgi_warnings(rtgi_image_compare)

# rtgi_logged_error_main: gtest's main with the logged-error check around every test
# (LoggedErrorCheck.h); rtgi_add_gtest(... CHECK_LOGGED_ERRORS) links it instead of gtest_main.
add_library(rtgi_logged_error_main STATIC LoggedErrorCheck.cpp LoggedErrorMain.cpp)
target_include_directories(rtgi_logged_error_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rtgi_logged_error_main PUBLIC GTest::gtest rtgi_core)
rtgi_warnings(rtgi_logged_error_main)
