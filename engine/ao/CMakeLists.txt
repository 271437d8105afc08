# Multipass ambient occlusion, written against the backend interface only. Each technique
# is a module under techniques/ with one row in techniques/TechniqueList.h.
add_library(rtgi_ao
  AOSettings.cpp
  AOOverrides.cpp
  CFrameGraph.cpp
  CAORenderer.cpp
  FullscreenPass.cpp
  techniques/TechniqueRegistry.cpp
  techniques/SSAOTechnique.cpp
  techniques/HAAOTechnique.cpp
)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(rtgi_ao PUBLIC rtgi_scene rtgi_render nlohmann_json::nlohmann_json)
rtgi_warnings(rtgi_ao)
