find_package(benchmark REQUIRED)
# Benchmarks are programs, not tests: run them by hand (see docs/performance.md).
add_executable(hump_bench_kinematics kinematics_bench.cpp)
target_link_libraries(hump_bench_kinematics PRIVATE hump::hump hump_warnings benchmark::benchmark benchmark::benchmark_main)
add_executable(hump_bench_trajectory trajectory_bench.cpp)
target_link_libraries(hump_bench_trajectory PRIVATE hump::hump hump_warnings benchmark::benchmark benchmark::benchmark_main)
add_executable(hump_bench_solve solve_bench.cpp)
target_include_directories(hump_bench_solve PRIVATE ${PROJECT_SOURCE_DIR}/tests/solve)  # test_problems.hpp
target_link_libraries(hump_bench_solve PRIVATE hump::hump hump_warnings benchmark::benchmark benchmark::benchmark_main)
