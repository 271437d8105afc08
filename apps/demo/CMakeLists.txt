# The built-in dynamic scene on its own, for the demo and the soak test (tests/ao).
add_library(rtgi_demo_scene DefaultScene.cpp)
target_include_directories(rtgi_demo_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rtgi_demo_scene PUBLIC rtgi_scene)
rtgi_warnings(rtgi_demo_scene)

# The anisotropic-filtering probe and choice (AnisotropyProbe.h), for the demo and its test.
add_library(rtgi_demo_anisotropy AnisotropyProbe.cpp)
target_include_directories(rtgi_demo_anisotropy PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rtgi_demo_anisotropy PUBLIC rtgi_app)
rtgi_warnings(rtgi_demo_anisotropy)

add_executable(rtgi-demo main.cpp CApp.cpp CommandLine.cpp ReferenceView.cpp ScaledFrame.cpp FullScreenImage.cpp)
target_link_libraries(rtgi-demo PRIVATE rtgi_app rtgi_backends rtgi_tradeoff rtgi_demo_scene rtgi_demo_anisotropy rtgi_cli)
rtgi_warnings(rtgi-demo)
install(TARGETS rtgi-demo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
