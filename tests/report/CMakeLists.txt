# Tests of the report module (HTML page, SVG figures) and of `hump plan --report` and
# `hump experiments`. The layout property is seeded (HUMP_PROPERTY_CASES / HUMP_PROPERTY_SEED).
hump_add_test(NAME report_svg_plot_test LABEL unit SOURCES svg_plot_test.cpp)
hump_add_test(NAME report_test LABEL unit SOURCES report_test.cpp)
add_dependencies(report_test hump_cli)
# The report's viewer page and its per-movement links (stand-in bundle via HUMP_VIEWER_DIST).
hump_add_test(NAME report_viewer_test LABEL unit SOURCES report_viewer_test.cpp)
target_link_libraries(report_viewer_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(report_viewer_test hump_cli)
