# Sources of the scene module.
target_sources(hump PRIVATE clearance.cpp scene.cpp)
