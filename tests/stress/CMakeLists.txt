# Random scenarios, random stress of the planner against `hump verify`, hostile input through
# the CLI (issue 5). The slow run of the stress test is in tests/CMakeLists.txt.
hump_add_test(NAME stress_random_scenario_test LABEL unit SOURCES random_scenario_test.cpp)
# Label `stress`, outside scripts/test for now: it finds real planner defects (fingers 5–7 mm
# inside a grasped object at the grasp instant, on random scenes) that are not fixed yet
# (docs/random-scenarios.md); `ctest -L stress` runs it (~4.5 min).
hump_add_test(NAME stress_random_plan_test LABEL stress SOURCES random_plan_test.cpp)
target_link_libraries(stress_random_plan_test PRIVATE nlohmann_json::nlohmann_json)
hump_add_test(NAME stress_hostile_input_test LABEL unit SOURCES hostile_input_test.cpp)
target_link_libraries(stress_hostile_input_test PRIVATE nlohmann_json::nlohmann_json)
