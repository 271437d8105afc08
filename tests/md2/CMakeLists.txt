# MD2 keyframe animation on the GPU: shader interpolation against the CPU reference,
# animation state, renders of the assimp test models (goldens in tests/golden/md2).
rtgi_add_gtest(rtgi_md2_tests SOURCES test_md2_gpu.cpp test_md2_animation.cpp
  LIBS rtgi_app rtgi_backends rtgi_image_compare LABELS render CHECK_LOGGED_ERRORS)
target_include_directories(rtgi_md2_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/model)
