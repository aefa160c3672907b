# Sources of the trajectory module.
target_sources(hump PRIVATE)
