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
