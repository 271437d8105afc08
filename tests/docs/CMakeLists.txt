# The front page and the pages under docs/ as a reader meets them (docs_test.cpp), and the
# command that makes the front page's pictures, run small (pictures_test.cpp). Both run
# programs as processes (tests/app/RunProgram).
rtgi_add_gtest(rtgi_docs_tests
  SOURCES docs_test.cpp pictures_test.cpp ../app/RunProgram.cpp
  LIBS rtgi_image_compare
  LABELS app)
target_include_directories(rtgi_docs_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../app)   # RunProgram.h
add_dependencies(rtgi_docs_tests rtgi-demo)
