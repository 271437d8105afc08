# rtgi-convert: model information and format conversion (see main.cpp).
add_executable(rtgi-convert main.cpp ModelInfo.cpp)
target_link_libraries(rtgi-convert PRIVATE rtgi_model rtgi_export rtgi_cli)
rtgi_warnings(rtgi-convert)
install(TARGETS rtgi-convert RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(rtgi-convert PRIVATE nlohmann_json::nlohmann_json)
