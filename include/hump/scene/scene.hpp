// The robot's surroundings: objects with a pose and a primitive shape, named target poses and
// support surfaces. SI units; a shape's local frame is centred on the shape.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace hump {

/// Box with full side lengths along its local x, y, z (m).
struct Box {
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
};
/// Cylinder along its local z axis, centred: radius and full height (m).
struct Cylinder {
  double radius = 0.0;
  double height = 0.0;
};
/// Sphere centred on its frame origin (m).
struct Sphere {
  double radius = 0.0;
};
using Shape = std::variant<Box, Cylinder, Sphere>;

/// Name of the shape kind: "box", "cylinder" or "sphere".
const char* shape_kind(const Shape& shape);

/// A rigid object of the scene. X_WO is the pose of the shape's centre frame in the world.
struct Object {
  std::string name;
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  Shape shape;
  bool support = false;  ///< a surface objects rest on (the table): an obstacle that never moves
};

/// A named pose a hand can be sent to (position + orientation of the target frame).
struct Target {
  std::string name;
  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();
};

struct Scene {
  std::vector<Object> objects;
  std::vector<Target> targets;

  const Object* find_object(const std::string& name) const;
  const Target* find_target(const std::string& name) const;
};

}  // namespace hump
