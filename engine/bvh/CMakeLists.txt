# rtgi_bvh: the scene's triangles in a BVH the GPU can trace (a tree per mesh, a top level
# over the instances), built with Embree's rtcBuildBVH, and the CPU walk of that layout.
# Embree stays private: no public header includes it.
add_library(rtgi_bvh
  TreeBuilder.cpp
  MeshBvh.cpp
  BvhScene.cpp
  BvhTraversal.cpp
)
target_include_directories(rtgi_bvh PUBLIC ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(rtgi_bvh PUBLIC rtgi_core glm::glm PRIVATE embree)
rtgi_warnings(rtgi_bvh)
