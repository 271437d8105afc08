# MD2 keyframe animation on the GPU: shader interpolation against the CPU reference,
# animation state, renders of the assimp test models (goldens in tests/golden/md2).
rtgi_add_gtest(rtgi_md2_tests SOURCES md2_gpu_test.cpp md2_animation_test.cpp
  LIBS rtgi_app rtgi_backends rtgi_image_compare LABELS render CHECK_LOGGED_ERRORS)
target_include_directories(rtgi_md2_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/model)
# The MD2 loader on the CPU: header and frame decoding, animations, hostile files.
rtgi_add_gtest(rtgi_md2_loader_tests SOURCES md2_loader_test.cpp LIBS rtgi_model)
target_include_directories(rtgi_md2_loader_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/model)
