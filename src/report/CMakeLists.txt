target_sources(hump PRIVATE
  hand_samples.cpp
  paper_results.cpp
  report.cpp
  report_figures.cpp
  report_write.cpp
  svg_plot.cpp
  viewer_page.cpp)
# The viewer page (viewer_page.hpp): the bundle scripts/setup builds into viewer/dist, found by
# this compiled-in path unless HUMP_VIEWER_DIST says otherwise (docs/viewer.md).
target_compile_definitions(hump PRIVATE HUMP_VIEWER_DIST_DIR="${PROJECT_SOURCE_DIR}/viewer/dist")
