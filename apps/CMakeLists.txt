foreach(app demo convert tradeoff)
  add_subdirectory(${app})
endforeach()
