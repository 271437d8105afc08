# Ground-truth AO and metrics: analytic scenes, convergence, numerical extremes, cache,
# cancellation. CPU only (Embree); well under a minute on two cores in Release.
rtgi_add_gtest(rtgi_reference_tests
  SOURCES
    sampler_test.cpp
    reference_ao_test.cpp
    reference_image_test.cpp
    metrics_test.cpp
    intersect_test.cpp
    screen_space_limit_test.cpp
    deep_screen_test.cpp
  LIBS rtgi_reference
  LABELS reference)
