# What more than one backend uses: row reversal (RowOrder.h) and a headless surface.
add_library(rtgi_backend_common RowOrder.cpp)
target_include_directories(rtgi_backend_common PUBLIC ${PROJECT_SOURCE_DIR}/backends)
target_link_libraries(rtgi_backend_common PUBLIC rtgi_render)
rtgi_warnings(rtgi_backend_common)
