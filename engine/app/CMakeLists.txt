# The application frame: CBasicApplication (main loop, backend, window) and image output.
add_library(rtgi_app
  CBasicApplication.cpp
  ImageFile.cpp
)
target_link_libraries(rtgi_app PUBLIC rtgi_ao rtgi_scene rtgi_render PRIVATE OpenImageIO::OpenImageIO)
rtgi_warnings(rtgi_app)
