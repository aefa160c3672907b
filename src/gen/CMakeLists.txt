# gen: seeded random scenarios for stress tests and `hump random` (docs/random-scenarios.md).
# Uses io (scenario text read back) and plan (the target-posture screens); nothing uses gen
# but the CLI and the tests.
target_sources(hump PRIVATE random_scenario.cpp)
