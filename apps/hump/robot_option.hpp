// The --robot / --arm options shared by subcommands: ARoS built in, or a robot file.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "hump/robot/robot_model.hpp"

namespace hump::cli {

struct RobotChoice {
  std::string file;           ///< empty: the built-in ARoS model
  std::string arm = "right";  ///< "right" or "left"
};

void add_robot_options(CLI::App& app, RobotChoice& choice);
RobotModel load_robot(const RobotChoice& choice);

}  // namespace hump::cli
