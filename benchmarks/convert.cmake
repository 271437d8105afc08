# rtgi-convert against `assimp export`, whole processes: the benchmark spawns the tool it
# measures, so it needs to know where the build put it.
target_compile_definitions(rtgi-bench PRIVATE RTGI_CONVERT_PATH="$<TARGET_FILE:rtgi-convert>")
add_dependencies(rtgi-bench rtgi-convert)
