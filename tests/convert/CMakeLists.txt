# rtgi-convert end to end: the tool is spawned as a user runs it, its outputs read back
# with our loaders (and OpenMesh's, through rtgi_export); scene JSON outputs parsed with
# the demo's SceneFile parser (rtgi_scene), PLY/OFF/STL read with OpenMesh directly.
find_package(nlohmann_json 3 REQUIRED)
rtgi_add_gtest(rtgi_convert_tests
  SOURCES convert_tool_test.cpp convert_exit_codes_test.cpp scene_and_writers_test.cpp convert_limits_test.cpp
          atomic_output_test.cpp
  LIBS rtgi_model rtgi_export rtgi_scene rtgi::openmesh nlohmann_json::nlohmann_json)
target_include_directories(rtgi_convert_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../model)
add_dependencies(rtgi_convert_tests rtgi-convert)
