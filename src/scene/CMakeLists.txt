# Sources of the scene module.
target_sources(hump PRIVATE scene.cpp)
