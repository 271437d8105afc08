# Multipass ambient occlusion, written against the backend interface only. Each technique
# is a module, techniques/<Name>Technique.cpp, with one row in techniques/TechniqueList.h;
# the modules are collected here by name, so a new one needs no line in this file.
file(GLOB RTGI_AO_TECHNIQUE_MODULES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/techniques/*Technique.cpp)
if(NOT RTGI_AO_TECHNIQUE_MODULES)
  message(FATAL_ERROR "engine/ao/techniques: no technique modules (*Technique.cpp) found")
endif()
add_library(rtgi_ao
  AOSettings.cpp
  AOOverrides.cpp
  CAORenderer.cpp
  CSceneRays.cpp
  DepthMipChain.cpp
  NearestSurfaceChain.cpp
  Deinterleave.cpp
  CAODenoiser.cpp
  FullscreenPass.cpp
  techniques/TechniqueRegistry.cpp
  techniques/OnePass.cpp
  ${RTGI_AO_TECHNIQUE_MODULES}
)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(rtgi_ao PUBLIC rtgi_framegraph rtgi_scene rtgi_render rtgi_bvh nlohmann_json::nlohmann_json)
rtgi_warnings(rtgi_ao)
