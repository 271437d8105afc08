# docs/engine.md shows examples/minimal as it is: fails naming the file whose text it lacks.
#   cmake -DPAGE=docs/engine.md -DEXAMPLE=examples/minimal -P doc_example_test.cmake
file(READ ${PAGE} page)
foreach(name CMakeLists.txt main.cpp)
  file(READ ${EXAMPLE}/${name} text)
  string(FIND "${page}" "${text}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${PAGE} does not show ${EXAMPLE}/${name} as it is: copy the file into its code block")
  endif()
endforeach()
