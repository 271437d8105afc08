# rtgi_reference: ray-traced ground-truth AO (Embree 3) and the metrics that compare an
# estimate with it. Embree and OpenImageIO stay private: no public header includes them.
find_package(embree 3 REQUIRED)
# The imported target must be visible wherever rtgi_reference's static link interface is
# evaluated (tests, benchmarks live in other directories).
if(NOT TARGET embree)
  message(FATAL_ERROR "embree 3 config found but it defines no 'embree' target")
endif()
get_target_property(_rtgi_embree_global embree IMPORTED_GLOBAL)
if(NOT _rtgi_embree_global)
  set_target_properties(embree PROPERTIES IMPORTED_GLOBAL TRUE)
endif()

add_library(rtgi_reference
  Hash.cpp
  ReferenceScene.cpp
  ReferenceAO.cpp
  ReferenceCache.cpp
  Metrics.cpp
  HeatMap.cpp
)
target_include_directories(rtgi_reference PUBLIC ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(rtgi_reference PUBLIC rtgi_core glm::glm PRIVATE embree OpenImageIO::OpenImageIO)
rtgi_warnings(rtgi_reference)
