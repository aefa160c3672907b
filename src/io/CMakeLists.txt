# Sources of the io module.
target_sources(hump PRIVATE)
target_sources(hump PRIVATE atomic_file.cpp)
