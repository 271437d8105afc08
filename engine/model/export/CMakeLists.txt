# rtgi_export: writing models (OBJ+MTL, PLY, OFF, STL and rtgi-demo scene JSON ourselves;
# OM through OpenMesh IO), the clean-up steps a converter offers, and all-or-nothing
# output files. Used by rtgi-convert.
add_library(rtgi_export
  AtomicOutput.cpp
  MeshWriters.cpp
  ObjWriter.cpp
  OpenMeshWriter.cpp
  OutputTarget.cpp
  Processing.cpp
  RawWriter.cpp
  SceneWriter.cpp
)
target_link_libraries(rtgi_export PUBLIC rtgi_model PRIVATE rtgi::openmesh)
rtgi_warnings(rtgi_export)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(rtgi_export PRIVATE nlohmann_json::nlohmann_json)
