# rtgi-tradeoff: AO error versus GPU time against the ray-traced reference.
# rtgi_tradeoff is the reusable part (a frame's reference: ViewReference.h, the plot, the
# off-screen renderer the tool and its tests share: OffscreenFrame.h).
find_package(nlohmann_json 3 REQUIRED)
add_library(rtgi_tradeoff ViewReference.cpp Plot.cpp OffscreenFrame.cpp)
target_include_directories(rtgi_tradeoff PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rtgi_tradeoff PUBLIC rtgi_ao rtgi_reference rtgi_scene rtgi_render rtgi_backends)
rtgi_warnings(rtgi_tradeoff)

add_executable(rtgi-tradeoff main.cpp)
target_link_libraries(rtgi-tradeoff PRIVATE rtgi_tradeoff rtgi_backends rtgi_model nlohmann_json::nlohmann_json)
target_compile_definitions(rtgi-tradeoff PRIVATE
  RTGI_TRADEOFF_VIEWS="${CMAKE_CURRENT_SOURCE_DIR}/views.json"
  RTGI_DEFAULT_SCENES="${PROJECT_SOURCE_DIR}/../shared/scenes")
rtgi_warnings(rtgi-tradeoff)
