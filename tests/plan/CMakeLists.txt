# Tests of the plan module.
hump_add_test(NAME plan_collision_set_test LABEL unit SOURCES collision_set_test.cpp)
