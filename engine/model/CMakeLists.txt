# rtgi_model: scene loading (3DS, OBJ/MTL, MD2), normals, textures, background loading.
add_library(rtgi_model
  C3DModel.cpp
  C3dsModel.cpp
  CObjModel.cpp
  MtlParser.cpp
  CMd2Model.cpp
  Md2Normals.cpp
  Normals.cpp
  Polygon.cpp
  MeshProcessing.cpp
  Image.cpp
  TexturePaths.cpp
  ModelFactory.cpp
  CLoader.cpp
  detail/Text.cpp
  detail/ObjChunks.cpp
)
target_link_libraries(rtgi_model PUBLIC rtgi_core PRIVATE OpenImageIO::OpenImageIO rtgi::openmesh)
rtgi_warnings(rtgi_model)

# The writers and OpenMesh readers rtgi-convert uses (model/export/).
add_subdirectory(export)
