# The scene side: camera, graph, entities, lights, GPU meshes, and scene managers. Written against the backend interface only.
add_library(rtgi_scene
  CCamera.cpp
  CSceneNode.cpp
  MeshData.cpp
  CMesh.cpp
  Frustum.cpp
  CBasicSceneManager.cpp
  CAnimatedMesh.cpp
  MD2Animation.cpp
  SceneFraming.cpp
  CFBO.cpp
)
target_link_libraries(rtgi_scene PUBLIC rtgi_render rtgi_model glm::glm)
rtgi_warnings(rtgi_scene)

# Scene description files (JSON).
find_package(nlohmann_json 3 REQUIRED)
target_sources(rtgi_scene PRIVATE SceneFile.cpp)
target_link_libraries(rtgi_scene PUBLIC nlohmann_json::nlohmann_json)

# The binding slots shared by the shaders and the C++ that binds them (slots.glsl).
target_include_directories(rtgi_scene PUBLIC ${PROJECT_SOURCE_DIR}/shaders/include)
