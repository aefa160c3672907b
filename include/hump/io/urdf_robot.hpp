// A robot from a URDF (and optionally an SRDF): the arm group's chain of joints, every link
// below the group's base, named postures, the collision shapes, the planner's spheres and the
// self-collision pairs (docs/robot-urdf.md).
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <optional>
#include <string>

#include "hump/robot/robot_model.hpp"

namespace hump {

/// Where the planner's spheres come from.
enum class SphereSource {
  kUrdfSpheres,  ///< the URDF's own sphere collision elements (a `*_spherized.urdf`)
  kCover,        ///< a conservative cover of each link's collision shapes (sphere_cover.hpp)
  kNone,         ///< none: the caller sets shapes.spheres (e.g. from a spherized URDF)
};

struct UrdfRobotOptions {
  std::string urdf;  ///< path of the URDF file
  std::string srdf;  ///< path of the SRDF file; "" for none (then give base_link and tip_link)
  /// The SRDF group to plan for; "" picks the first group that has a <chain>.
  std::string group;
  /// Without an SRDF: the chain's base link ("" : the URDF's root link).
  std::string base_link;
  /// The chain's tip link: overrides the group's tip; required without an SRDF.
  std::string tip_link;
  /// The hand frame in the tip link's frame.
  Eigen::Isometry3d hand_offset = Eigen::Isometry3d::Identity();
  SphereSource spheres = SphereSource::kCover;
  /// kCover: most spheres per link (all its collision shapes together), at least 1.
  int sphere_budget = 32;
  /// read_urdf_robot_spherized: grow the spherized URDF's spheres until they hold every point
  /// of the true shapes (grow_spheres_to_cover: a spherized URDF approximates; grown, the
  /// planner's check is conservative, and coarse). false: its spheres as they are.
  bool grow_spheres = false;
  /// Finger separation (m); unset: the gap between the fingers' geometry (docs/robot-urdf.md).
  std::optional<double> gripper_width;
  /// rad/s (m/s for a prismatic joint), where the URDF gives no velocity limit (> 0).
  double omega_max = 1.0;
  /// rad/s² (m/s²) for every joint: a URDF has no acceleration limits.
  double alpha_max = 2.0;
  /// package://NAME/... → folder of package NAME. Without an entry, NAME/... and ... are looked
  /// up next to the URDF, then one folder above it.
  std::map<std::string, std::string> package_dirs;
};

/// Reads the robot. Every problem with the files (missing or unreadable file, XML syntax, no
/// such group or link, a joint that is not a chain joint, a group state naming an unknown
/// joint, a mesh assimp cannot read, a zero-size shape, a number that is not finite) is an
/// InputError naming the file, and the line where the XML gives one.
RobotModel read_urdf_robot(const UrdfRobotOptions& options);

/// The robot of `options.urdf` (its true shapes for verify) with the planner's spheres of
/// `spherized`, a spherized URDF of the same robot (options.spheres is ignored), grown to hold
/// the true shapes when options.grow_spheres (grow_spheres_to_cover). An InputError names
/// `spherized` when its links are not the URDF's.
RobotModel read_urdf_robot_spherized(UrdfRobotOptions options, const std::string& spherized);

/// Continuous joints get these limits (rad): two turns, so that a path can wrap once either way.
inline constexpr double kContinuousJointLimit = 2.0 * 3.14159265358979323846;

}  // namespace hump
