# Sources of the metrics module.
target_sources(hump PRIVATE)
