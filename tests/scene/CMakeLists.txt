# Scene description files (engine/scene/SceneFile, and their "ao" section through
# ao/AOOverrides): the shipped scenes and every kind of bad file; scene framing
# (engine/scene/SceneFraming).
rtgi_add_gtest(rtgi_scene_tests
  SOURCES scene_file_test.cpp scene_framing_test.cpp
  LIBS rtgi_scene rtgi_ao)
