# The layers the include check enforces (tests/structure), derived from the build, never
# listed: every library target defined under engine/ and backends/, with its folder, the
# targets it links and the include path its sources are compiled with. A folder that gains a
# library is a layer from its first configure; what a layer may include is what it links.
#
# rtgi_write_layers(FILE): one line a target, tab-separated:
#   target  source-folder  linked;targets  include;dirs
function(rtgi_collect_targets dir out)
  get_property(here DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub ${subdirs})
    rtgi_collect_targets(${sub} more)
    list(APPEND here ${more})
  endforeach()
  set(${out} ${here} PARENT_SCOPE)
endfunction()

function(rtgi_write_layers file)
  set(content "")
  foreach(top engine backends)
    rtgi_collect_targets(${PROJECT_SOURCE_DIR}/${top} targets)
    foreach(t ${targets})
      get_target_property(type ${t} TYPE)
      if(NOT type MATCHES "^(STATIC|SHARED|OBJECT|MODULE)_LIBRARY$")
        continue()
      endif()
      get_target_property(folder ${t} SOURCE_DIR)
      string(APPEND content "${t}\t${folder}\t$<TARGET_PROPERTY:${t},LINK_LIBRARIES>\t$<TARGET_PROPERTY:${t},INCLUDE_DIRECTORIES>\n")
    endforeach()
  endforeach()
  file(GENERATE OUTPUT ${file} CONTENT "${content}")
endfunction()
