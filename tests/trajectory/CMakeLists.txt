# Tests of the trajectory module.
hump_add_test(NAME trajectory_phase_test LABEL unit SOURCES phase_test.cpp)
hump_add_test(NAME trajectory_timing_test LABEL unit SOURCES timing_test.cpp)
hump_add_test(NAME trajectory_property_test LABEL property SOURCES property_test.cpp)
hump_add_test(NAME trajectory_via_phase_test LABEL property SOURCES via_phase_test.cpp)
