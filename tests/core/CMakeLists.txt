rtgi_add_gtest(rtgi_core_tests SOURCES core_test.cpp parallel_for_test.cpp LIBS rtgi_scene LABELS unit)
