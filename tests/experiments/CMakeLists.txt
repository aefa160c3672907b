# The paper's findings on our reruns of its experiments (docs/experiments.md): plans every
# experiment's scenario, some with the independent verifier.
hump_add_test(NAME experiments_findings_test LABEL unit SOURCES findings_test.cpp)
# The same findings with the known disagreements run for real (they fail until fixed):
# `ctest -L disagreement`; not part of scripts/test.
# Its own test-name prefix: the same test names in two binaries would collide in CTest.
add_executable(experiments_disagreements_test findings_test.cpp)
target_link_libraries(experiments_disagreements_test PRIVATE hump::hump hump_warnings GTest::gtest GTest::gtest_main)
target_compile_definitions(experiments_disagreements_test PRIVATE HUMP_RUN_DISAGREEMENTS
  HUMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" HUMP_CLI_PATH="$<TARGET_FILE:hump_cli>")
gtest_discover_tests(experiments_disagreements_test TEST_PREFIX "disagreement/"
  PROPERTIES LABELS disagreement DISCOVERY_TIMEOUT 60)
