add_executable(hump_cli)
set_target_properties(hump_cli PROPERTIES OUTPUT_NAME hump)
target_link_libraries(hump_cli PRIVATE hump::hump hump_warnings CLI11::CLI11 nlohmann_json::nlohmann_json)
target_sources(hump_cli PRIVATE main.cpp cmd_demo.cpp cmd_metrics.cpp cmd_plan.cpp cmd_robot.cpp robot_option.cpp)
