# The frame graph: passes declare what they read and write, the graph culls, orders and
# allocates (transient targets shared where lifetimes allow). Knows the backend
# interface only; the AO frame is one graph built on it.
add_library(rtgi_framegraph CFrameGraph.cpp)
target_link_libraries(rtgi_framegraph PUBLIC rtgi_render)
rtgi_warnings(rtgi_framegraph)
