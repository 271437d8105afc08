# rtgi-convert: model information now, format conversion later (see main.cpp).
add_executable(rtgi-convert main.cpp ModelInfo.cpp)
target_link_libraries(rtgi-convert PRIVATE rtgi_model)
rtgi_warnings(rtgi-convert)
install(TARGETS rtgi-convert RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
