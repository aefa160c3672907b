# Tests of the robot module.
hump_add_test(NAME robot_kinematics_test LABEL unit SOURCES kinematics_test.cpp)
hump_add_test(NAME robot_hand_test LABEL unit SOURCES hand_test.cpp)
hump_add_test(NAME robot_collision_test LABEL property SOURCES collision_test.cpp)
hump_add_test(NAME robot_chain_kinematics_test LABEL unit SOURCES chain_kinematics_test.cpp)
