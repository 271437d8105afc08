# The GPU-layout BVH (engine/bvh): tree invariants, refit, two levels, bad input, and the
# CPU walk of the layout against Embree (ReferenceScene) on Sponza and the MD2 models.
# CPU only; about 15 s on two cores in Release.
rtgi_add_gtest(rtgi_bvh_tests
  SOURCES
    bvh_build_test.cpp
    bvh_refit_test.cpp
    bvh_scene_test.cpp
    bvh_sponza_test.cpp
  LIBS rtgi_bvh rtgi_reference rtgi_model rtgi_scene
  LABELS bvh)
target_include_directories(rtgi_bvh_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/md2)
# The same layout walked on the GPU (shaders/include/bvh.glsl) through the GL backend's storage
# buffers and compute, against Embree and the CPU walk: EGL (llvmpipe in CI).
rtgi_add_gtest(rtgi_bvh_gpu_tests
  SOURCES bvh_gpu_test.cpp
  LIBS rtgi_bvh rtgi_reference rtgi_model rtgi_scene rtgi_backends
  LABELS bvh render CHECK_LOGGED_ERRORS)
