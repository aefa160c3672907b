// The repository's example scenarios and a posture's palm pose, for tests.
#pragma once

#include <string>

#include "hump/io/scenario_file.hpp"
#include "hump/robot/kinematics.hpp"

namespace hump::test {

/// examples/scenarios/<name> (name with its .yaml), read as `hump plan` reads it.
inline Problem load_example(const std::string& name) {
  return read_scenario_file(std::string(HUMP_SOURCE_DIR) + "/examples/scenarios/" + name);
}

/// X_WP: the palm frame's pose in the world at arm–hand posture q.
inline Eigen::Isometry3d palm_pose(const RobotModel& robot, const Eigen::VectorXd& q) {
  const Kinematics kin(robot);
  KinematicsData data = kin.make_data();
  kin.forward(q, data);
  return data.X_WF[static_cast<size_t>(kin.palm_frame())];
}

}  // namespace hump::test
