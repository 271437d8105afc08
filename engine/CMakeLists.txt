# Libraries in dependency order: core <- render <- model/scene/framegraph <- ao; bvh and
# reference stand on core alone.
foreach(part core render model scene framegraph ao bvh reference app)
  add_subdirectory(${part})
endforeach()
