# The application frame: CBasicApplication (main loop, backend, window), COffscreenRenderer
# (headless rendering and readbacks), CFont (FreeType text), recorded input scripts and
# image files.
find_package(Freetype REQUIRED)
add_library(rtgi_app
  CBasicApplication.cpp
  CDynamicResolution.cpp
  CFont.cpp
  CInputScript.cpp
  ImageFile.cpp
  COffscreenRenderer.cpp
  TextureReadback.cpp
)
target_link_libraries(rtgi_app PUBLIC rtgi_ao rtgi_scene rtgi_render PRIVATE OpenImageIO::OpenImageIO Freetype::Freetype)
rtgi_warnings(rtgi_app)
