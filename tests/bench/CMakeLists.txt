# Tests of the bench module and `hump bench`: the statistics, the option checks, and issue 6's
# smoke run (move_free, 2 trials, hump and RRTConnect) with its four output files.
hump_add_test(NAME bench_test LABEL unit SOURCES bench_test.cpp)
target_link_libraries(bench_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(bench_test hump_cli)
hump_add_test(NAME bench_mbm_test LABEL unit SOURCES mbm_test.cpp)
add_dependencies(bench_mbm_test hump_cli)
