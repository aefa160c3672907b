# Tests of the plan module.
hump_add_test(NAME plan_collision_set_test LABEL unit SOURCES collision_set_test.cpp)
hump_add_test(NAME plan_target_posture_test LABEL unit SOURCES target_posture_test.cpp)
hump_add_test(NAME plan_hand_posture_test LABEL unit SOURCES hand_posture_test.cpp)
hump_add_test(NAME plan_bounce_posture_test LABEL unit SOURCES bounce_posture_test.cpp)
hump_add_test(NAME plan_bounce_posture_property_test LABEL property SOURCES bounce_posture_property_test.cpp)
hump_add_test(NAME plan_planner_test LABEL unit SOURCES planner_test.cpp)
hump_add_test(NAME plan_planner_property_test LABEL property SOURCES planner_property_test.cpp)
