# Frame-rate benchmarks (bench_frames.cpp), the --thesis-table, --backend-table, --culling-ab and --deinterleave-ab reports: the AO renderer
# on a headless backend (GL on EGL by default; --backend-table also Vulkan), scenes from rtgi_model, helpers in benchmarks/frames/
target_sources(rtgi-bench PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/frames/FrameRig.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/frames/PassRecord.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/frames/PassTable.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/frames/ThesisTable.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/frames/BackendTable.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/frames/CullingAB.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/frames/DeinterleaveAB.cpp)
target_include_directories(rtgi-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rtgi-bench PRIVATE rtgi_app rtgi_backends rtgi_model rtgi_cli)
