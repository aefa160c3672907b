# Sources of the robot module.
target_sources(hump PRIVATE aros.cpp collision.cpp hand.cpp kinematics.cpp)
