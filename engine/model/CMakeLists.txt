# rtgi_model: the model-format registry and its readers (3DS, OBJ/MTL, MD2; OFF, PLY, STL,
# OM through OpenMesh), normals, textures, background loading, and the rasterizer order of
# GPU meshes (meshoptimizer).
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
  MeshOptimization.cpp
  Image.cpp
  TexturePaths.cpp
  ModelFormat.cpp
  ModelFactory.cpp
  OpenMeshReader.cpp
  CLoader.cpp
  detail/Text.cpp
  detail/ObjChunks.cpp
  detail/OpenMeshErrors.cpp
)
target_link_libraries(rtgi_model PUBLIC rtgi_core PRIVATE OpenImageIO::OpenImageIO rtgi::openmesh
                      meshoptimizer::meshoptimizer)
rtgi_warnings(rtgi_model)

# The writers rtgi-convert uses (model/export/).
add_subdirectory(export)
