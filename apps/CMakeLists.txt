add_subdirectory(cli)   # the programs' shared command-line parsing
foreach(app demo convert tradeoff)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${app}/CMakeLists.txt)
    add_subdirectory(${app})
  endif()
endforeach()
