# libFuzzer targets (clang; not part of the default build): configured with HUMP_BUILD_FUZZ=ON
# and the sanitizer flags by scripts/fuzz, in its own build folder (docs/hostile-input.md).
add_executable(hump_fuzz_scenario scenario_reader_fuzz.cpp)
target_link_libraries(hump_fuzz_scenario PRIVATE hump::hump hump_warnings)
target_compile_definitions(hump_fuzz_scenario PRIVATE HUMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(hump_fuzz_scenario PRIVATE -fsanitize=fuzzer)
target_link_options(hump_fuzz_scenario PRIVATE -fsanitize=fuzzer)
