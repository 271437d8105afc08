# Model loading tests. The assimp side-by-side comparison is its own executable so
# assimp is linked there alone.
find_package(nlohmann_json 3 REQUIRED)
rtgi_add_gtest(rtgi_model_tests
  SOURCES test_obj.cpp test_3ds.cpp test_md2.cpp test_scenes.cpp test_robustness.cpp
          test_loader.cpp test_image.cpp test_meshprocessing.cpp test_convert.cpp test_text.cpp
          test_obj_parallel.cpp test_3ds_parallel.cpp test_normals.cpp test_limits.cpp test_formats.cpp
  LIBS rtgi_model nlohmann_json::nlohmann_json)
target_compile_definitions(rtgi_model_tests PRIVATE RTGI_CONVERT_EXE="$<TARGET_FILE:rtgi-convert>")
add_dependencies(rtgi_model_tests rtgi-convert)

find_package(assimp CONFIG)
if(assimp_FOUND)
  rtgi_add_gtest(rtgi_model_assimp_tests SOURCES test_assimp_compare.cpp LIBS rtgi_model assimp::assimp)
endif()
