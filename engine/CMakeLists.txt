# Libraries in dependency order: core <- render <- model/scene/framegraph <- ao.
foreach(part core render model scene framegraph ao reference app)
  add_subdirectory(${part})
endforeach()
