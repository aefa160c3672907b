// ARoS (University of Minho), the robot of the paper, as a built-in sample model: the numbers
// of robots/aros.yaml, so that tests and examples need no file (a test checks they agree).
#pragma once

#include "hump/robot/robot_model.hpp"

namespace hump {

enum class ArmSide { kRight, kLeft };

/// ARoS's right or left arm with the Barrett hand, torso box and default link shapes.
RobotModel make_aros(ArmSide side);

/// The link shapes used for ARoS (radii in m; see docs/collision-model.md).
LinkShapes aros_link_shapes();

}  // namespace hump
