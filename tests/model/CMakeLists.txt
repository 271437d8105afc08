# Model loading tests. The assimp side-by-side comparison is its own executable so
# assimp is linked there alone.
find_package(nlohmann_json 3 REQUIRED)
rtgi_add_gtest(rtgi_model_tests
  SOURCES obj_test.cpp 3ds_test.cpp scenes_test.cpp robustness_test.cpp loader_test.cpp image_test.cpp
          meshprocessing_test.cpp text_test.cpp obj_parallel_test.cpp 3ds_parallel_test.cpp normals_test.cpp
          limits_test.cpp formats_test.cpp meshoptimization_test.cpp
  LIBS rtgi_model nlohmann_json::nlohmann_json)

find_package(assimp CONFIG)
if(assimp_FOUND)
  rtgi_add_gtest(rtgi_model_assimp_tests SOURCES assimp_compare_test.cpp LIBS rtgi_model assimp::assimp)
endif()
