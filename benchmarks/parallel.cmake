# parallelFor against oneTBB (bench_parallel.cpp): TBB is a benchmark-only dependency here
# (Embree links it too, for its own use).
find_package(TBB CONFIG REQUIRED)
target_link_libraries(rtgi-bench PRIVATE rtgi_model TBB::tbb)
