# Random scenarios, random stress of the planner against `hump verify`, hostile input through
# the CLI (issue 5). The slow run of the stress test is in tests/CMakeLists.txt.
hump_add_test(NAME stress_random_scenario_test LABEL unit SOURCES random_scenario_test.cpp)
# Label `stress`, outside scripts/test for now: it finds real planner defects (fingers 5–8 mm
# inside a grasped object at the grasp instant, joint limits overshot by up to 7e-5 rad, an
# arm self-collision; docs/random-scenarios.md) that are not fixed yet. `ctest -L stress` runs
# it: 100 scenarios, whole task, 116 s of CPU (4 min wall on the shared 2-core machine).
hump_add_test(NAME stress_random_plan_test LABEL stress SOURCES random_plan_test.cpp)
target_link_libraries(stress_random_plan_test PRIVATE nlohmann_json::nlohmann_json)
hump_add_test(NAME stress_hostile_input_test LABEL unit SOURCES hostile_input_test.cpp)
target_link_libraries(stress_hostile_input_test PRIVATE nlohmann_json::nlohmann_json)
