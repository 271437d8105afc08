# rtgi-convert end to end: the tool is spawned as a user runs it, its outputs read back
# with our loaders (and OpenMesh's, through rtgi_export); scene JSON outputs parsed with
# the demo's SceneFile parser (rtgi_scene), PLY/OFF/STL read with OpenMesh directly.
rtgi_add_gtest(rtgi_convert_tests SOURCES test_convert_tool.cpp test_scene_and_writers.cpp test_convert_limits.cpp
  LIBS rtgi_model rtgi_export rtgi_scene rtgi::openmesh)
target_include_directories(rtgi_convert_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../model)
target_compile_definitions(rtgi_convert_tests PRIVATE RTGI_CONVERT_EXE="$<TARGET_FILE:rtgi-convert>")
add_dependencies(rtgi_convert_tests rtgi-convert)
