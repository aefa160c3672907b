#include "robot_option.hpp"

#include "hump/io/robot_file.hpp"
#include "hump/robot/aros.hpp"

namespace hump::cli {

void add_robot_options(CLI::App& app, RobotChoice& choice) {
  app.add_option("--robot", choice.file, "Robot file (YAML, docs/robot-file.md); default: built-in ARoS");
  app.add_option("--arm", choice.arm, "Which arm of the robot file: right or left")
      ->check(CLI::IsMember({"right", "left"}));
}

RobotModel load_robot(const RobotChoice& choice) {
  if (!choice.file.empty()) return read_robot_file(choice.file, choice.arm);
  return make_aros(choice.arm == "left" ? ArmSide::kLeft : ArmSide::kRight);
}

}  // namespace hump::cli
