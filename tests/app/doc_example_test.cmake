# README.md shows examples/minimal as it is: fails naming the file whose text it lacks.
#   cmake -DREADME=README.md -DEXAMPLE=examples/minimal -P readme_example_test.cmake
file(READ ${README} readme)
foreach(name CMakeLists.txt main.cpp)
  file(READ ${EXAMPLE}/${name} text)
  string(FIND "${readme}" "${text}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${README} does not show ${EXAMPLE}/${name} as it is: copy the file into its code block")
  endif()
endforeach()
