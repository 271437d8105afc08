# Checks of the source tree itself: include directions between layers.
add_test(NAME Layers.IncludesPointDown
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layers_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(Layers.IncludesPointDown PROPERTIES LABELS unit)
