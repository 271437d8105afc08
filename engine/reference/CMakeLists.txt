# rtgi_reference: ray-traced ground-truth AO (Embree 3) and the metrics that compare an
# estimate with it. Embree and OpenImageIO stay private: no public header includes them.
add_library(rtgi_reference
  Hash.cpp
  ReferenceScene.cpp
  ReferenceAO.cpp
  ReferenceCache.cpp
  ScreenSpaceLimit.cpp
  DeepScreen.cpp
  Metrics.cpp
  HeatMap.cpp
)
target_include_directories(rtgi_reference PUBLIC ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(rtgi_reference PUBLIC rtgi_core glm::glm PRIVATE embree OpenImageIO::OpenImageIO)
rtgi_warnings(rtgi_reference)
