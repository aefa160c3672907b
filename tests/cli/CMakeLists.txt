# Tests of the hump command line (run the built binary).
hump_add_test(NAME cli_test LABEL unit SOURCES cli_test.cpp)
target_link_libraries(cli_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(cli_test hump_cli)
