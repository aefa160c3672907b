// Barrett hand closure: the proximal flexion that closes the fingers on an object of a given
// width (power grip), and the resulting palm-to-object distance.
#pragma once

#include "hump/robot/robot_model.hpp"

namespace hump {

/// Opposite-finger distance for proximal flexion theta (rad):
/// d = 2A1 + 2A2 cos(θ+φ2) + 2A3 cos(θ(1+c)+φ2+φ3) − 2D3 sin(θ(1+c)+φ2+φ3), c the coupling (m).
double barrett_grip_width(const BarrettHand& hand, double theta);

/// Proximal flexion theta (rad) in [0, theta_max] with barrett_grip_width(theta) = width, found
/// by bisection on the decreasing branch. Throws std::domain_error when no such theta exists.
double barrett_closure_angle(const BarrettHand& hand, double width, double theta_max);

/// Palm-to-object distance at flexion theta (m):
/// A3 sin(θ(1+c)+φ2+φ3) + D3 cos(θ(1+c)+φ2+φ3) + A2 sin(θ+φ2).
double barrett_palm_distance(const BarrettHand& hand, double theta);

}  // namespace hump
