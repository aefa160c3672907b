// The --robot / --arm options shared by subcommands: ARoS built in, or a robot file.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "hump/robot/robot_model.hpp"

namespace hump::cli {

struct RobotChoice {
  std::string file;           ///< empty: the built-in ARoS model
  /// Arm of a multi-arm robot file ("right", "left"); empty: the built-in model's right arm,
  /// or a robot file without `arms:`.
  std::string arm;
};

void add_robot_options(CLI::App& app, RobotChoice& choice);
RobotModel load_robot(const RobotChoice& choice);

}  // namespace hump::cli
