// The robot: a serial arm — from modified (Craig) Denavit–Hartenberg parameters with a
// Barrett hand at its last frame (ARoS), or a chain of joints read from a URDF with a parallel
// gripper — with joint limits, speed limits and the collision description.
// Immutable model data only; kinematic results live in KinematicsData (kinematics.hpp).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <utility>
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

/// How a chain joint moves its child frame: about `axis` (revolute), along it (prismatic), or
/// not at all (fixed).
enum class JointType { kRevolute, kPrismatic, kFixed };

/// One frame of a chain read from a URDF: its pose in its parent frame at q = 0 (`origin`),
/// then a motion q·axis (axis a unit vector in this frame). Chain frames are ordered so that a
/// parent comes before its children; every link of the robot below the base is one frame.
struct ChainFrame {
  std::string link;            ///< the URDF link this frame is the origin of
  std::string joint;           ///< the URDF joint that carries it ("" for the hand frame)
  int parent = -1;             ///< index into RobotModel::chain; −1: the arm base
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  JointType type = JointType::kFixed;
  int variable = -1;           ///< posture index of its joint (−1: fixed)
};

/// A sphere fixed in a link's frame (the planner's model of a URDF robot).
struct LinkSphere {
  std::string link;
  int frame = 0;  ///< kinematic frame (Kinematics: 0 = base, 1 + i = chain[i])
  Eigen::Vector3d center_F = Eigen::Vector3d::Zero();
  double radius = 0.0;  ///< m
};

/// A triangle mesh in its link's frame (m), as read from a collision mesh file.
struct TriangleMesh {
  std::string file;
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;
};

/// One true collision shape of a URDF link, for exact checking.
struct LinkGeometry {
  enum class Kind { kBox, kCylinder, kSphere, kMesh };
  std::string link;
  int frame = 0;  ///< kinematic frame, as LinkSphere::frame
  Eigen::Isometry3d X_FG = Eigen::Isometry3d::Identity();  ///< shape centre in the frame
  Kind kind = Kind::kBox;
  /// Box: full side lengths; cylinder: (radius, length along z, 0); sphere: (radius, 0, 0).
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  TriangleMesh mesh;  ///< kMesh only
};

/// A parallel gripper at the hand frame: two fingers `width` apart (m) — fixed fingers, as the
/// MotionBenchMaker robots have — and the depth from the hand frame to the fingertips' middle.
struct ParallelGripper {
  double width = 0.0;  ///< finger separation, m (with moving fingers: open, as planned)
  double depth = 0.0;  ///< m along the hand frame's z (the approach axis)
  /// With finger joints (a URDF's prismatic or revolute finger joints, mimics followed): the
  /// separation at their closing limits (m); an object narrower than this cannot be held.
  /// Unset for fixed fingers.
  std::optional<double> closed_width;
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
  /// URDF robots: the planner's spheres (from a spherized URDF, or covering `geometry`), the
  /// true shapes, and the pairs of links that may collide with each other.
  std::vector<LinkSphere> spheres;
  std::vector<LinkGeometry> geometry;
  std::vector<std::pair<std::string, std::string>> self_pairs;
  /// Postures known free of self-collision on the true shapes, besides `home` (a benchmark's
  /// start and goal): two spheres of a self pair that overlap at one of them overlap by the
  /// spheres' error, and the planner leaves that sphere pair out (verify checks the shapes).
  std::vector<Eigen::VectorXd> clear_postures;
};

/// The hand at the end of the arm.
enum class HandKind { kBarrett, kParallelGripper };

/// A complete arm–hand robot. Postures are vectors of `dof()` values: the arm joints first
/// (rad, or m for a prismatic joint), then the hand's (Barrett: spread, finger 1, finger 2,
/// finger 3 proximal flexions, rad; a gripper with fixed fingers has none).
struct RobotModel {
  std::string name;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  ///< world → arm base
  std::vector<DhRow> arm;      ///< D-H arms: one row per arm joint
  std::vector<ChainFrame> chain;  ///< URDF arms (then `arm` is empty); the last is the hand
  HandKind hand_kind = HandKind::kBarrett;
  BarrettHand hand;
  ParallelGripper gripper;
  /// Named postures (SRDF group states), full dof() vectors.
  std::vector<std::pair<std::string, Eigen::VectorXd>> named_postures;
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

  static constexpr int kHandJoints = 4;  ///< the Barrett hand's
  bool is_chain() const { return !chain.empty(); }
  int arm_dof() const {
    if (chain.empty()) return static_cast<int>(arm.size());
    int n = 0;
    for (const ChainFrame& f : chain) n += f.variable >= 0 ? 1 : 0;
    return n;
  }
  int hand_dof() const { return hand_kind == HandKind::kBarrett ? kHandJoints : 0; }
  int dof() const { return arm_dof() + hand_dof(); }
  int spread_index() const { return arm_dof(); }
  int finger_index(int finger) const { return arm_dof() + 1 + finger; }
  /// The name of posture entry i: joint_names[i] when given, else the default above.
  std::string joint_name(int i) const {
    if (i >= 0 && static_cast<std::size_t>(i) < joint_names.size())
      return joint_names[static_cast<std::size_t>(i)];
    return default_joint_name(arm_dof(), i);
  }
  /// A named posture, or null.
  const Eigen::VectorXd* find_posture(const std::string& posture_name) const {
    for (const auto& [n, q] : named_postures)
      if (n == posture_name) return &q;
    return nullptr;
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
