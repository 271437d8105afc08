# rtgi_export: writing models (OBJ+MTL, PLY, OFF, STL and rtgi-demo scene JSON ourselves;
# OM through OpenMesh IO), reading OpenMesh's formats, the clean-up steps a converter
# offers, and all-or-nothing output files. Used by rtgi-convert.
add_library(rtgi_export
  AtomicOutput.cpp
  JsonText.cpp
  MeshWriters.cpp
  ObjWriter.cpp
  OpenMeshIO.cpp
  Processing.cpp
  RawWriter.cpp
  SceneWriter.cpp
)
target_link_libraries(rtgi_export PUBLIC rtgi_model PRIVATE rtgi::openmesh)
rtgi_warnings(rtgi_export)
