# Sources of the io module.
target_sources(hump PRIVATE)
