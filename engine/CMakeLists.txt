# Libraries in dependency order: core <- render <- model/scene/ao.
foreach(part core render model scene ao reference app)
  add_subdirectory(${part})
endforeach()
