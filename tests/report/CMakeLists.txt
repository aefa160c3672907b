# Tests of the report module (HTML page, SVG figures) and of `hump plan --report` and
# `hump experiments`. The layout property is seeded (HUMP_PROPERTY_CASES / HUMP_PROPERTY_SEED).
hump_add_test(NAME report_svg_plot_test LABEL unit SOURCES svg_plot_test.cpp)
hump_add_test(NAME report_test LABEL unit SOURCES report_test.cpp)
add_dependencies(report_test hump_cli)
