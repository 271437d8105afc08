# Scene description files (engine/scene/SceneFile, and their "ao" section through
# ao/AOOverrides): the shipped scenes and every kind of bad file; scene framing
# (engine/scene/SceneFraming).
rtgi_add_gtest(rtgi_scene_tests
  SOURCES scene_file_test.cpp scene_framing_test.cpp
  LIBS rtgi_scene rtgi_ao)
# Culling (scene/Frustum) and the G-buffer's draws: frustum boxes on the CPU; what the scene
# manager issues, counted by a recording null driver (RecordingDriver.h) under the AO frame.
rtgi_add_gtest(rtgi_culling_tests
  SOURCES frustum_test.cpp culling_test.cpp
  LIBS rtgi_scene rtgi_app rtgi_backend_null)
target_include_directories(rtgi_culling_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/model)   # Writers.h: a made-up MD2
# The same pictures with culling and sorting on and off, through GL on EGL.
rtgi_add_gtest(rtgi_culling_render_tests
  SOURCES culling_render_test.cpp
  LIBS rtgi_app rtgi_backends rtgi_model LABELS render CHECK_LOGGED_ERRORS)
