# Checks of the source tree itself: include directions between layers (LayerCheck.h), with
# the layers read from the build (cmake/Layers.cmake writes layers.tsv at configure).
add_library(rtgi_layer_check STATIC LayerCheck.cpp)
target_include_directories(rtgi_layer_check PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rtgi_layer_check PUBLIC rtgi_core)
rtgi_warnings(rtgi_layer_check)
add_executable(rtgi-layers-check layers_check_main.cpp)
target_link_libraries(rtgi-layers-check PRIVATE rtgi_layer_check)
rtgi_warnings(rtgi-layers-check)
add_test(NAME Layers.IncludesPointDown
  COMMAND rtgi-layers-check ${CMAKE_BINARY_DIR}/layers.tsv ${PROJECT_SOURCE_DIR})
set_tests_properties(Layers.IncludesPointDown PROPERTIES LABELS unit)
rtgi_add_gtest(rtgi_structure_tests SOURCES layers_check_test.cpp LIBS rtgi_layer_check)
# The mutation list (tests/mutations/README.md): every entry applies to today's code, and bad
# entries are refused. The mutation run itself is ./run.sh mutations, after the suite.
add_test(NAME Mutations.EntriesApplyAndBadOnesAreRefused
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/mutations/entries_test.sh ${PROJECT_SOURCE_DIR}
    ${CMAKE_BINARY_DIR}/test-output/mutations)
set_tests_properties(Mutations.EntriesApplyAndBadOnesAreRefused PROPERTIES LABELS unit)
