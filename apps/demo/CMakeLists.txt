add_executable(rtgi-demo main.cpp CApp.cpp CommandLine.cpp DefaultScene.cpp ReferenceView.cpp)
target_link_libraries(rtgi-demo PRIVATE rtgi_app rtgi_backends rtgi_tradeoff)
rtgi_warnings(rtgi-demo)
install(TARGETS rtgi-demo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
