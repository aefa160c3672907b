#include "robot_option.hpp"

#include "hump/io/input_error.hpp"
#include "hump/io/robot_file.hpp"
#include "hump/robot/aros.hpp"

namespace hump::cli {

void add_robot_options(CLI::App& app, RobotChoice& choice) {
  app.add_option("--robot", choice.file, "Robot file (YAML, docs/robot-file.md); default: built-in ARoS");
  app.add_option("--arm", choice.arm,
                 "Arm to use: right or left (built-in ARoS: right by default; a robot file with "
                 "several arms needs it)");
}

RobotModel load_robot(const RobotChoice& choice) {
  if (!choice.file.empty()) return read_robot_file(choice.file, choice.arm);
  if (choice.arm.empty() || choice.arm == "right") return make_aros(ArmSide::kRight);
  if (choice.arm == "left") return make_aros(ArmSide::kLeft);
  throw InputError("--arm", 0, 0, "", "found \"" + choice.arm + "\", expected right or left");
}

}  // namespace hump::cli
