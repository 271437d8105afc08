# Libraries in dependency order: core <- render <- model/scene/framegraph <- ao.
foreach(part core render model scene framegraph ao reference app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
