// Seeded random postures inside a robot's joint limits, for property tests.
#pragma once

#include <random>

#include "hump/robot/robot_model.hpp"

namespace hump::test {

inline Eigen::VectorXd random_posture(const RobotModel& model, std::mt19937& rng) {
  Eigen::VectorXd q(model.dof());
  for (int i = 0; i < model.dof(); ++i)
    q[i] = std::uniform_real_distribution<double>(model.q_min[i], model.q_max[i])(rng);
  return q;
}

}  // namespace hump::test
