# Tests of the scene module.
hump_add_test(NAME scene_clearance_test LABEL unit SOURCES clearance_test.cpp)
