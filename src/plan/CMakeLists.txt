# Sources of the plan module.
target_sources(hump PRIVATE collision_set.cpp)
