# rtgi-tradeoff: AO error versus GPU time against the ray-traced reference.
# rtgi_tradeoff is the reusable part (a frame's reference: ViewReference.h, the views and their
# fit/test split, the fitted defaults, the comparison with a baseline run, and the plot with
# FreeType text);
# the tool renders through the engine's offscreen renderer (app/COffscreenRenderer.h).
find_package(nlohmann_json 3 REQUIRED)
find_package(Freetype REQUIRED)
add_library(rtgi_tradeoff ViewReference.cpp ViewSet.cpp FittedDefaults.cpp Baseline.cpp Plot.cpp TextRaster.cpp)
target_include_directories(rtgi_tradeoff PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rtgi_tradeoff PUBLIC rtgi_app rtgi_ao rtgi_reference rtgi_scene rtgi_render rtgi_backends nlohmann_json::nlohmann_json
                                    PRIVATE Freetype::Freetype)
rtgi_warnings(rtgi_tradeoff)

# The tool itself, a file a stage (main.cpp calls them in order) and a file for each type the
# stages share.
add_executable(rtgi-tradeoff main.cpp CommandLine.cpp
  Prepare.cpp Integrate.cpp Layers.cpp Fit.cpp Sweep.cpp TargetCells.cpp Temporal.cpp JsonReport.cpp PlotReport.cpp MarkdownReport.cpp
  Families.cpp Bench.cpp ViewData.cpp Evaluate.cpp Aggregate.cpp RunRecord.cpp)
target_link_libraries(rtgi-tradeoff PRIVATE rtgi_tradeoff rtgi_app rtgi_backends rtgi_model rtgi_cli nlohmann_json::nlohmann_json)
target_compile_definitions(rtgi-tradeoff PRIVATE
  RTGI_TRADEOFF_VIEWS="${CMAKE_CURRENT_SOURCE_DIR}/views.json"
  RTGI_DEFAULT_SCENES="${PROJECT_SOURCE_DIR}/../shared/scenes")
rtgi_warnings(rtgi-tradeoff)
