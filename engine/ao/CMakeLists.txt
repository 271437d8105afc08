# Multipass ambient occlusion, written against the backend interface only.
add_library(rtgi_ao
  AOSettings.cpp
  CAORenderer.cpp
)
target_link_libraries(rtgi_ao PUBLIC rtgi_framegraph rtgi_scene rtgi_render)
rtgi_warnings(rtgi_ao)
