# rtgi-convert against `assimp export`, whole processes: the benchmark spawns the tool it
# measures (BenchPaths.cpp knows where the build put it).
add_dependencies(rtgi-bench rtgi-convert)
