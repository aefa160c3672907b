add_executable(hump_cli)
set_target_properties(hump_cli PROPERTIES OUTPUT_NAME hump)
target_link_libraries(hump_cli PRIVATE hump::hump hump_warnings CLI11::CLI11 nlohmann_json::nlohmann_json)
target_sources(hump_cli PRIVATE main.cpp cmd_demo.cpp cmd_metrics.cpp cmd_plan.cpp cmd_robot.cpp robot_option.cpp)
target_sources(hump_cli PRIVATE cmd_random.cpp)
# `hump verify`: a result checked on the true geometry (docs/verify.md).
target_sources(hump_cli PRIVATE cmd_verify.cpp)
# `hump view`: the page bundle built by scripts/setup (viewer/dist of the data folder, found at run
# time: include/hump/io/data_paths.hpp).
target_sources(hump_cli PRIVATE cmd_view.cpp)
# `hump experiments`: reruns the paper's experiments from examples/ (docs/experiments.md).
target_sources(hump_cli PRIVATE cmd_experiments.cpp)
# `hump bench`: hump side by side with the OMPL baselines (docs/bench.md).
target_sources(hump_cli PRIVATE cmd_bench.cpp)
# `hump mbm`: the MotionBenchMaker problems of a URDF robot (docs/mbm.md).
target_sources(hump_cli PRIVATE cmd_mbm.cpp)

# `cmake --install build --prefix PREFIX`: PREFIX/bin/hump and its data in PREFIX/share/hump
# (robots/, examples/, viewer/dist when built), where hump looks for it next to its executable
# (include/hump/io/data_paths.hpp).
install(TARGETS hump_cli RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/robots ${PROJECT_SOURCE_DIR}/examples DESTINATION share/hump)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/viewer/dist DESTINATION share/hump/viewer OPTIONAL)
