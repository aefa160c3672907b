// Clearance between a sphere and an object: the signed distance from the sphere's centre to
// the object's true shape, minus the sphere's radius, with its gradient with respect to the
// centre. Exact for box, cylinder and sphere, so it is conservative by construction: where it
// reports a clearance ε, the true shape is at least ε from the sphere (see docs/scene-file.md).
#pragma once

#include <Eigen/Core>

#include "hump/scene/scene.hpp"

namespace hump {

/// Signed distance (m; negative inside) from a world point to a shape placed at X_WO, and its
/// gradient d distance / d p_W (a unit vector wherever it is defined).
struct SignedDistance {
  double distance = 0.0;
  Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
};

SignedDistance signed_distance(const Shape& shape, const Eigen::Isometry3d& X_WO,
                               const Eigen::Vector3d& p_W);

inline SignedDistance signed_distance(const Object& object, const Eigen::Vector3d& p_W) {
  return signed_distance(object.shape, object.X_WO, p_W);
}

/// Clearance of a sphere (centre c_W, radius r) from an object: signed_distance − r (m).
inline SignedDistance sphere_clearance(const Object& object, const Eigen::Vector3d& c_W,
                                       double radius) {
  SignedDistance sd = signed_distance(object, c_W);
  sd.distance -= radius;
  return sd;
}

}  // namespace hump
