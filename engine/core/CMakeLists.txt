add_library(rtgi_core
  Log.cpp
  CTimer.cpp
  CResourceManager.cpp
  CInputManager.cpp
)
target_include_directories(rtgi_core PUBLIC ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(rtgi_core PUBLIC Threads::Threads glm::glm)
rtgi_warnings(rtgi_core)
# The build tree finds shaders and fonts in the sources; an installed tree in share/rtgi.
target_compile_definitions(rtgi_core PRIVATE RTGI_SOURCE_TREE="${PROJECT_SOURCE_DIR}")
