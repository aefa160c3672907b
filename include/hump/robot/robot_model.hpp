// The robot: a serial arm from modified (Craig) Denavit–Hartenberg parameters with a
// Barrett hand at its last frame, joint limits, speed limits and the collision description.
// Immutable model data only; kinematic results live in KinematicsData (kinematics.hpp).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

namespace hump {

/// One row of modified (Craig) D-H parameters:
/// T(i-1,i) = RotX(alpha) * TransX(a) * RotZ(theta_offset + q_i) * TransZ(d).
struct DhRow {
  double alpha = 0.0;         ///< rad
  double a = 0.0;             ///< m
  double d = 0.0;             ///< m
  double theta_offset = 0.0;  ///< rad
};

/// Barrett hand geometry (three fingers, four joints: spread + one flexion per finger; the
/// distal joint follows the proximal one at `distal_coupling`). Lengths in m, angles in rad.
struct BarrettHand {
  double Aw = 0.025;
  double A1 = 0.050;
  double A2 = 0.070;
  double A3 = 0.050;
  double D3 = 0.0095;
  double phi2 = 0.04;
  double phi3 = 0.87;
  double max_aperture = 0.300;
  double distal_coupling = 1.0 / 3.0;
  std::array<double, 3> r{-1.0, 1.0, 0.0};  ///< spread sign and lateral offset sign per finger
  std::array<double, 3> j{-1.0, -1.0, 1.0};  ///< base orientation sign per finger
};

/// A solid capsule: the points within `radius` of the segment from
/// a + start·(b − a) to a + end·(b − a), a and b two key points (kinematics.hpp).
struct CapsuleLink {
  std::string name;
  int point_a = 0;      ///< KeyPoint index
  int point_b = 0;      ///< KeyPoint index
  double start = 0.0;   ///< fraction of a→b where the segment starts, in [0, 1]
  double end = 1.0;     ///< fraction of a→b where the segment ends, in [start, 1]
  double radius = 0.0;  ///< m
};

/// A solid box fixed in the palm frame: centre offset and half extents in that frame (m).
struct PalmBox {
  Eigen::Vector3d center_P = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();
};

/// A box fixed in the world (the torso): pose of its centre and half extents (m).
struct BodyBox {
  std::string name;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();
};

/// The true shapes of the robot, for exact checking; the planner's spheres are derived from
/// these (collision.hpp) so that they cover them.
struct LinkShapes {
  std::vector<CapsuleLink> capsules;  ///< arm links and phalanges
  PalmBox palm;
  std::vector<BodyBox> body;  ///< static parts (torso)
};

/// A complete arm–hand robot. Postures are vectors of `dof()` angles: the arm joints first,
/// then the hand (spread, finger 1, finger 2, finger 3 proximal flexions), all in rad.
struct RobotModel {
  std::string name;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  ///< world → arm base
  std::vector<DhRow> arm;                                   ///< one row per arm joint
  BarrettHand hand;
  Eigen::VectorXd q_min;      ///< rad, size dof()
  Eigen::VectorXd q_max;      ///< rad, size dof()
  Eigen::VectorXd omega_max;  ///< rad/s, size dof()
  Eigen::VectorXd alpha_max;  ///< rad/s², size dof()
  Eigen::VectorXd home;       ///< rad, size dof()
  LinkShapes shapes;
  /// Radius of a covering sphere relative to the capsule it covers (> 1; see collision.hpp).
  double sphere_inflation = 1.25;
  /// Largest radius of the spheres that cover the palm box (m).
  double palm_sphere_radius = 0.03;
  /// One name per posture entry (dof()), for exported trajectories: the robot file's `name`
  /// of each joint, else `joint_1` … `joint_n` for the arm and `spread`, `f1`, `f2`, `f3`
  /// for the hand. May be empty in a model built in code: joint_name() gives the defaults.
  std::vector<std::string> joint_names;

  static constexpr int kHandJoints = 4;
  int arm_dof() const { return static_cast<int>(arm.size()); }
  int dof() const { return arm_dof() + kHandJoints; }
  int spread_index() const { return arm_dof(); }
  int finger_index(int finger) const { return arm_dof() + 1 + finger; }
  /// The name of posture entry i: joint_names[i] when given, else the default above.
  std::string joint_name(int i) const {
    if (i >= 0 && static_cast<std::size_t>(i) < joint_names.size())
      return joint_names[static_cast<std::size_t>(i)];
    return default_joint_name(arm_dof(), i);
  }
  /// `joint_<i+1>` for an arm joint (i < arm_dof), `spread`, `f1`, `f2`, `f3` for the hand.
  static std::string default_joint_name(int arm_dof, int i) {
    static constexpr std::array<const char*, kHandJoints> kHand = {"spread", "f1", "f2", "f3"};
    if (i >= arm_dof && i < arm_dof + kHandJoints)
      return kHand[static_cast<std::size_t>(i - arm_dof)];
    return "joint_" + std::to_string(i + 1);
  }
};

}  // namespace hump
