# MD2 animation benchmark (bench_md2.cpp): GPU against CPU keyframe interpolation, on the
# frame benchmarks' GL device (frames/FrameRig, from frames.cmake), through app/COffscreenRenderer.
target_link_libraries(rtgi-bench PRIVATE rtgi_app rtgi_backends rtgi_model)
target_include_directories(rtgi-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
