# The GPU-layout BVH (bench_bvh.cpp): the md2-crowd scene's per-frame refit and top-level
# build, and a mesh tree's build on Sponza.
target_link_libraries(rtgi-bench PRIVATE rtgi_bvh rtgi_model rtgi_scene)
