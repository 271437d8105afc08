# The engine as an installed CMake package: `cmake --install` puts headers in include/rtgi,
# the libraries in lib, and rtgiConfig.cmake, its version file and the exported targets in
# lib/cmake/rtgi, so another project writes
#
#     find_package(rtgi CONFIG REQUIRED)
#     target_link_libraries(app PRIVATE rtgi::rtgi)   # engine, GL backend, EGL/OSMesa/GLFW contexts
#
# and includes headers as the engine does ("render/CRenderDevice.h"). Every library under
# engine/ and backends/ is exported as rtgi::<name without rtgi_, a backend's without
# rtgi_backend_> (rtgi::core, rtgi::ao, rtgi::gl, rtgi::null, rtgi::vulkan where it was built,
# ...); a library added there later is exported without a change here.
# rtgi::rtgi defines RTGI_DATA_DIR, the folder holding the package's shaders and scenes
# (<prefix>/share/rtgi, wherever the prefix was moved; the source tree in this build).
include(CMakePackageConfigHelpers)

set(RTGI_INCLUDE_INSTALL_DIR "${CMAKE_INSTALL_INCLUDEDIR}/rtgi")
set(RTGI_CMAKE_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/rtgi")

# The libraries defined in `dir` and its subdirectories whose sources are in engine/ or backends/.
function(rtgi_collect_engine_libraries dir out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  set(found "")
  foreach(t IN LISTS targets)
    get_target_property(type ${t} TYPE)
    get_target_property(src ${t} SOURCE_DIR)
    if(type MATCHES "^(STATIC|SHARED|INTERFACE)_LIBRARY$" AND src MATCHES "^${PROJECT_SOURCE_DIR}/(engine|backends)(/|$)")
      list(APPEND found ${t})
    endif()
  endforeach()
  foreach(sub IN LISTS subdirs)
    rtgi_collect_engine_libraries(${sub} more)
    list(APPEND found ${more})
  endforeach()
  set(${out} ${found} PARENT_SCOPE)
endfunction()
rtgi_collect_engine_libraries(${PROJECT_SOURCE_DIR} RTGI_ENGINE_LIBRARIES)
list(REMOVE_DUPLICATES RTGI_ENGINE_LIBRARIES)

# Include folders inside this tree hold for the build only; the installed copy of their
# headers is in include/rtgi, with the same relative paths.
set(RTGI_HEADER_FOLDERS "")
foreach(t IN LISTS RTGI_ENGINE_LIBRARIES)
  get_target_property(dirs ${t} INTERFACE_INCLUDE_DIRECTORIES)
  set(mapped "")
  foreach(d IN LISTS dirs)
    if(d MATCHES "^(${PROJECT_SOURCE_DIR}|${PROJECT_BINARY_DIR})(/|$)")
      list(APPEND mapped "$<BUILD_INTERFACE:${d}>")
      list(APPEND RTGI_HEADER_FOLDERS ${d})
    elseif(d)
      list(APPEND mapped "${d}")
    endif()
  endforeach()
  list(APPEND mapped "$<INSTALL_INTERFACE:${RTGI_INCLUDE_INSTALL_DIR}>")
  set_target_properties(${t} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${mapped}")
  target_compile_features(${t} INTERFACE cxx_std_20)
  string(REGEX REPLACE "^rtgi_(backend_)?" "" name ${t})
  set_target_properties(${t} PROPERTIES EXPORT_NAME ${name})
endforeach()
list(REMOVE_DUPLICATES RTGI_HEADER_FOLDERS)
foreach(d IN LISTS RTGI_HEADER_FOLDERS)
  # slots.glsl: the binding slots the C++ headers and the shaders share (shaders/include).
  install(DIRECTORY ${d}/ DESTINATION ${RTGI_INCLUDE_INSTALL_DIR} FILES_MATCHING PATTERN "*.h" PATTERN "slots.glsl")
endforeach()

add_library(rtgi_package INTERFACE)
target_link_libraries(rtgi_package INTERFACE ${RTGI_ENGINE_LIBRARIES})
target_compile_definitions(rtgi_package INTERFACE
  "$<BUILD_INTERFACE:RTGI_DATA_DIR=\"${PROJECT_SOURCE_DIR}\">"
  "$<INSTALL_INTERFACE:RTGI_DATA_DIR=\"$<INSTALL_PREFIX>/${RTGI_DATA_INSTALL_DIR}\">")
set_target_properties(rtgi_package PROPERTIES EXPORT_NAME rtgi)
add_library(rtgi::rtgi ALIAS rtgi_package)

install(TARGETS ${RTGI_ENGINE_LIBRARIES} rtgi_package EXPORT rtgiTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT rtgiTargets NAMESPACE rtgi:: DESTINATION ${RTGI_CMAKE_INSTALL_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/rtgiConfig.cmake.in
  ${PROJECT_BINARY_DIR}/rtgiConfig.cmake INSTALL_DESTINATION ${RTGI_CMAKE_INSTALL_DIR})
# 0.x: a minor version may break the interface.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rtgiConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/rtgiConfig.cmake ${PROJECT_BINARY_DIR}/rtgiConfigVersion.cmake
  ${CMAKE_CURRENT_LIST_DIR}/EngineDependencies.cmake DESTINATION ${RTGI_CMAKE_INSTALL_DIR})
# A build with the Vulkan backend (rtgi::vulkan) hands its packages on too.
if(TARGET rtgi_backend_vulkan)
  install(FILES ${CMAKE_CURRENT_LIST_DIR}/VulkanDependencies.cmake DESTINATION ${RTGI_CMAKE_INSTALL_DIR})
endif()
