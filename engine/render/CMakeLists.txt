# The backend interface: handles, descriptions, validation, device and context fronts.
# Includes no GL header; backends implement IBackendDriver.
add_library(rtgi_render
  Formats.cpp
  Validation.cpp
  ValidateDesc.cpp
  CRenderDevice.cpp
  CRenderContext.cpp
  BackendRegistry.cpp
  CShaderSource.cpp
)
target_link_libraries(rtgi_render PUBLIC rtgi_core)
rtgi_warnings(rtgi_render)
