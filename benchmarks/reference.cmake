# Ground-truth AO (Embree): bench_reference.cpp.
target_link_libraries(rtgi-bench PRIVATE rtgi_reference)
