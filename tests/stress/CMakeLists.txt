# Random scenarios, random stress of the planner against `hump verify`, hostile input through
# the CLI (issue 5). The slow run of the stress test is in tests/CMakeLists.txt.
hump_add_test(NAME stress_random_scenario_test LABEL unit SOURCES random_scenario_test.cpp)
# In the default run (label property): 100 scenarios, whole task, ~3.6 min of CPU. It found
# the planner defects fixed in session 3 (fingers inside grasped objects, joints past a limit
# between samples); docs/random-scenarios.md has its numbers.
# Its own timeout: beside other tests on 2 cores it ran 11 min of wall time.
hump_add_test(NAME stress_random_plan_test LABEL property TIMEOUT 2400 SOURCES random_plan_test.cpp)
target_link_libraries(stress_random_plan_test PRIVATE nlohmann_json::nlohmann_json)
hump_add_test(NAME stress_hostile_input_test LABEL unit SOURCES hostile_input_test.cpp)
target_link_libraries(stress_hostile_input_test PRIVATE nlohmann_json::nlohmann_json)
hump_add_test(NAME stress_reproducers_test LABEL unit SOURCES reproducers_test.cpp)
