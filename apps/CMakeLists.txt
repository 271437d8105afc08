add_subdirectory(cli)   # the programs' shared command-line parsing
foreach(app demo convert tradeoff)
  add_subdirectory(${app})
endforeach()
