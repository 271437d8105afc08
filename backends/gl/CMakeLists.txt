include(api.cmake)
add_subdirectory(context)
