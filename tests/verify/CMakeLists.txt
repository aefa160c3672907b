# Tests of the verify module (and of the result reader it reads plans with).
# FCL on the primitives against closed-form distances, pair rules, the carried object.
hump_add_test(NAME verify_true_geometry_test LABEL unit SOURCES true_geometry_test.cpp)
# verify_plan on planned examples, with collisions, limit violations, jumps and contacts injected.
hump_add_test(NAME verify_plan_test LABEL unit SOURCES verify_test.cpp)
target_link_libraries(verify_plan_test PRIVATE nlohmann_json::nlohmann_json)
# Reading result documents back: round trip and located errors for malformed files.
hump_add_test(NAME verify_result_reader_test LABEL unit SOURCES result_reader_test.cpp)
target_link_libraries(verify_result_reader_test PRIVATE nlohmann_json::nlohmann_json)
# `hump verify` end to end: exit codes 0 / 4 / 2 and the JSON report.
hump_add_test(NAME verify_cli_test LABEL unit SOURCES verify_cli_test.cpp)
target_link_libraries(verify_cli_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(verify_cli_test hump_cli)
