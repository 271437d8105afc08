# AO tests: frame-graph allocations on the null backend; numerical stability,
# invariants, golden images and GPU timing through the GL backend on EGL.
rtgi_add_gtest(rtgi_ao_tests SOURCES
    framegraph_test.cpp
    fused_passes_test.cpp
    stability_test.cpp
    invariants_test.cpp
    golden_test.cpp
    golden_sensitivity_test.cpp
    horizon_test.cpp
    cfbo_test.cpp
    offscreen_renderer_test.cpp
    temporal_test.cpp
    mesh_order_test.cpp
    deinterleave_test.cpp
    bent_normals_test.cpp
    vulkan_ao_test.cpp
  LIBS rtgi_app rtgi_backends rtgi_image_compare LABELS render CHECK_LOGGED_ERRORS)
# Accuracy against ground truth, over every registry method: the analytic profile of a floor
# near a wall, and a PSNR floor against the ray-traced reference on the Cornell box.
rtgi_add_gtest(rtgi_ao_accuracy_tests SOURCES wall_profile_test.cpp cornell_psnr_test.cpp deinterleave_accuracy_test.cpp
    ssrt_test.cpp rtao_test.cpp
  LIBS rtgi_tradeoff rtgi_app rtgi_backends LABELS render CHECK_LOGGED_ERRORS)
target_include_directories(rtgi_ao_accuracy_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../reference   # TestScenes.h
                           ${CMAKE_CURRENT_SOURCE_DIR}/../md2)                                          # Md2Models.h
# The technique registry (techniques/TechniqueRegistry.h): names, parameter tables, scene-file keys; CPU only.
rtgi_add_gtest(rtgi_technique_registry_tests SOURCES technique_registry_test.cpp LIBS rtgi_ao)
# Soak: the demo's default scene for 2,000 frames switching method, blur and resolution
# (RTGI_SOAK_FRAMES=50000 for the long run); under a minute on two cores.
rtgi_add_gtest(rtgi_soak_tests SOURCES soak_test.cpp
  LIBS rtgi_app rtgi_backends rtgi_demo_scene rtgi_image_compare LABELS soak CHECK_LOGGED_ERRORS)
