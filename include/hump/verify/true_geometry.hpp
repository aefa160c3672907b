// The robot and its scene as their true shapes, for exact distance queries with FCL 0.7: the
// link capsules, the palm box and the body boxes of RobotModel::LinkShapes posed by forward
// kinematics, the scene's boxes, cylinders and spheres, and an object carried in the hand.
// Independent of the planner's collision model (no covering spheres, no smooth clearances):
// this is what `hump verify` measures, and what sampling-based baselines can check against.
// Pairs, accuracy and timings: docs/verify.md.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "hump/robot/kinematics.hpp"
#include "hump/robot/robot_model.hpp"
#include "hump/scene/scene.hpp"

namespace hump {

/// The closest approach of one pair of parts.
struct DistanceRecord {
  /// m. ≥ 0: the exact separation (FCL, ~1e-6 m). < 0: the shapes overlap by about −distance
  /// (see depth_exact).
  double distance = std::numeric_limits<double>::infinity();
  /// The robot-side part: a link name ("forearm", "f1_distal"), "palm", or "held:<object>".
  std::string part;
  /// The other part: a scene object, a body part ("torso"), or a robot link (self pairs).
  std::string other;
  int pair = -1;  ///< TrueGeometry pair index; −1 when no pair was evaluated
  /// For an overlap: true when the depth is exact (a sphere against anything, a capsule against
  /// a box or a capsule or with its axis still clear, two boxes), false when it is FCL's
  /// contact estimate (clamped to what the bounding spheres allow).
  bool depth_exact = true;
  /// Nearest points (m, world), when distance ≥ 0.
  Eigen::Vector3d p_part_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_other_W = Eigen::Vector3d::Zero();
};

/// What a pair of parts is.
enum class PairKind {
  kRobotObject,  ///< a robot link or the palm against a scene object
  kRobotBody,    ///< a robot link or the palm against a body part (torso)
  kRobotSelf,    ///< two robot parts that are not neighbours (see docs/verify.md)
  kObjectObject, ///< two scene objects: evaluated only while one of them is held
  kObjectBody,   ///< a scene object against a body part: only while it is held
};

/// One pair of parts. Robot parts are the capsules of LinkShapes in order, then "palm".
struct GeometryPair {
  PairKind kind = PairKind::kRobotObject;
  int a = 0;  ///< robot part (kRobot*) or scene object index (kObject*)
  int b = 0;  ///< scene object, body part or robot part index
  std::string a_name, b_name;
  /// a is part of the hand (the palm or a capsule between finger key points): its contacts
  /// with a grasped object are the grasp.
  bool a_hand = false;
};

/// The true geometry. FCL objects are built once; a query updates their poses only and
/// allocates nothing itself (FCL's GJK allocates its own small work objects per distance call).
/// For ARoS among six objects (133 pairs): min_distance ≈ 19 µs, collision_free ≈ 12 µs per
/// posture (docs/verify.md). Not
/// thread-safe (each thread needs its own instance); cheap to move, not copyable.
class TrueGeometry {
 public:
  /// Throws std::invalid_argument for shapes FCL cannot take (non-positive sizes).
  TrueGeometry(const RobotModel& robot, const Scene& scene);
  ~TrueGeometry();
  TrueGeometry(TrueGeometry&&) noexcept;
  TrueGeometry& operator=(TrueGeometry&&) noexcept;
  TrueGeometry(const TrueGeometry&) = delete;
  TrueGeometry& operator=(const TrueGeometry&) = delete;

  // ---- Parts ------------------------------------------------------------------------------
  int robot_part_count() const;
  const std::string& robot_part_name(int part) const;
  bool is_hand_part(int part) const;
  int object_count() const;
  /// Index of a scene object by name, −1 if none.
  int object_index(const std::string& name) const;
  const std::string& object_name(int object) const;
  bool is_support(int object) const;
  int body_count() const;

  // ---- The scene's state ------------------------------------------------------------------
  /// `object` is now carried: it moves with the palm frame P at X_PO (its pose in P) and is no
  /// longer an obstacle of the robot's hand. Replaces any object held before. Throws
  /// std::invalid_argument for an unknown object.
  void set_held(const std::string& object, const Eigen::Isometry3d& X_PO);
  /// Nothing is carried; the object that was stays where it is now (its last world pose).
  void clear_held();
  /// Index of the held object, −1 if none.
  int held() const;
  /// Moves a scene object (m, world). Throws std::invalid_argument for an unknown object.
  void set_object_pose(const std::string& object, const Eigen::Isometry3d& X_WO);
  /// World pose of a scene object at the current posture (the hand's pose for a held one).
  Eigen::Isometry3d object_pose(int object) const;

  // ---- Queries ------------------------------------------------------------------------------
  /// Forward kinematics of q (rad, size dof) and the world pose of every part.
  void set_posture(const Eigen::VectorXd& q);
  const Kinematics& kinematics() const;
  /// Frame poses after set_posture().
  const KinematicsData& kinematics_data() const;

  int pair_count() const;
  const GeometryPair& pair(int i) const;
  /// Whether pair i means anything in the current state: object–object and object–body pairs
  /// only while one object of the pair is held; every robot pair always.
  bool pair_active(int i) const;
  /// Pair i is a hand part against the held object: the grasp itself (active, but left out of
  /// min_distance() and collision_free()).
  bool pair_is_grasp(int i) const;

  /// Distance of pair i at the current posture (m; < 0 overlap, see DistanceRecord). When a
  /// cheap lower bound (bounding spheres, point–shape distances) already exceeds `skip_above`,
  /// returns that bound (> skip_above) without asking FCL, and leaves `record` untouched.
  /// Evaluates inactive pairs too (the caller decides what they mean).
  double pair_distance(int i, double skip_above = std::numeric_limits<double>::infinity(),
                       DistanceRecord* record = nullptr);

  /// Smallest distance over the active pairs but the grasp pairs, at posture q (m; +∞ when
  /// there are none). `worst` receives the closest pair.
  double min_distance(const Eigen::VectorXd& q, DistanceRecord* worst = nullptr);
  /// min_distance(q) ≥ margin (m), stopping at the first pair closer than margin.
  bool collision_free(const Eigen::VectorXd& q, double margin = 0.0);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hump
