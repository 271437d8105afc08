# rtgi-convert: model information and format conversion (see main.cpp).
add_executable(rtgi-convert main.cpp ModelInfo.cpp)
target_link_libraries(rtgi-convert PRIVATE rtgi_model rtgi_export)
rtgi_warnings(rtgi-convert)
install(TARGETS rtgi-convert RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
