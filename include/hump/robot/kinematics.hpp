// Forward kinematics and analytic Jacobians of the arm–hand tree (Model/Data split: the
// Kinematics object is immutable, KinematicsData is a reusable workspace).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string_view>
#include <vector>

#include "hump/robot/robot_model.hpp"

namespace hump {

/// Named points of the arm and hand. Fingers k = 0, 1, 2 (F1, F2, F3) follow the palm:
/// key index = kFingerBase + 4k + {0 base, 1 knuckle, 2 distal joint, 3 tip}.
enum KeyPoint : int {
  kShoulder = 0,
  kElbow = 1,
  kWrist = 2,
  kPalm = 3,
  kFingerBase = 4,
  kKeyPointCount = 16,
};
constexpr int finger_point(int finger, int which) { return kFingerBase + 4 * finger + which; }
enum FingerPoint : int { kBase = 0, kKnuckle = 1, kDistal = 2, kTip = 3 };

/// Name of a key point ("shoulder", "f2_tip", ...).
std::string_view key_point_name(int key);

/// One frame of the tree. A D-H frame's transform from its parent is the modified D-H row with
/// theta = row.theta_offset + coupling * q[joint]; a chain frame's (URDF) is origin · motion,
/// the motion a turn about or a shift along `axis` by coupling * q[joint]. joint < 0: fixed.
struct KinematicFrame {
  int parent = -1;  ///< -1: the world
  DhRow row;
  int joint = -1;
  double coupling = 1.0;
  bool chain = false;  ///< a URDF chain frame: origin and axis below, not row
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  bool prismatic = false;
};

/// Workspace for one posture: world poses of every frame.
struct KinematicsData {
  std::vector<Eigen::Isometry3d> X_WF;
};

class Kinematics {
 public:
  /// Frame layout, D-H arms: 0 = arm base (fixed, X_WB); 1..n = arm frames; then four frames
  /// per finger (base, knuckle, distal joint, tip) hung on frame n (the palm). Chain (URDF)
  /// arms: 0 = arm base; 1 + i = model.chain[i]; the palm is the last (the hand frame), and
  /// every key point of the arm is a joint's frame (finger key points are the palm).
  explicit Kinematics(const RobotModel& model);

  int dof() const { return dof_; }
  int arm_dof() const { return arm_dof_; }
  int frame_count() const { return static_cast<int>(frames_.size()); }
  const KinematicFrame& frame(int f) const { return frames_[f]; }
  int palm_frame() const { return palm_frame_; }
  /// Whether a frame moves with the hand: the palm and what hangs on it (D-H), or the frames
  /// at or below the hand's link (chain).
  bool is_hand_frame(int f) const { return hand_frames_[static_cast<std::size_t>(f)]; }
  /// Frame whose origin is the key point.
  int key_frame(int key) const { return key_frames_[key]; }

  KinematicsData make_data() const;
  /// World poses of every frame at posture q (rad, size dof()).
  void forward(const Eigen::VectorXd& q, KinematicsData& data) const;
  /// forward() of the flagged frames only (frames_up_to: every flagged frame's parent is
  /// flagged too), with the same values; the others keep theirs. Empty: every frame.
  void forward(const Eigen::VectorXd& q, KinematicsData& data,
               const std::vector<bool>& frames) const;
  /// Flags of the frames `leaves` and their ancestors, for forward().
  std::vector<bool> frames_up_to(const std::vector<int>& leaves) const;

  /// World position of a key point (m) after forward().
  Eigen::Vector3d point(const KinematicsData& data, int key) const {
    return data.X_WF[key_frames_[key]].translation();
  }

  /// d p_W / d q (3 × dof) of a point rigidly attached to `frame`, at world position p_W.
  void point_jacobian(const KinematicsData& data, int frame, const Eigen::Vector3d& p_W,
                      Eigen::Ref<Eigen::Matrix3Xd> J) const;
  /// Jacobian of a key point (3 × dof).
  void key_point_jacobian(const KinematicsData& data, int key,
                          Eigen::Ref<Eigen::Matrix3Xd> J) const {
    point_jacobian(data, key_frames_[key], point(data, key), J);
  }
  /// d u_W / d q (3 × dof) of a unit vector u rigidly attached to `frame` (e.g. a hand axis).
  void axis_jacobian(const KinematicsData& data, int frame, const Eigen::Vector3d& u_W,
                     Eigen::Ref<Eigen::Matrix3Xd> J) const;

 private:
  std::vector<KinematicFrame> frames_;
  std::vector<std::vector<int>> chains_;  ///< per frame: ancestors with a joint, incl. itself
  std::vector<int> key_frames_;
  std::vector<bool> hand_frames_;
  /// Per D-H frame, what does not depend on q: cos α and sin α of its row, and for a frame
  /// without a joint its whole transform (forward() then multiplies only).
  std::vector<double> cos_alpha_, sin_alpha_;
  std::vector<Eigen::Isometry3d> fixed_dh_;
  void cache_dh_constants();
  Eigen::Isometry3d base_pose_ = Eigen::Isometry3d::Identity();
  int palm_frame_ = 0;
  int arm_dof_ = 0;
  int dof_ = 0;
};

/// The modified D-H transform of one row at joint angle theta (rad).
Eigen::Isometry3d dh_transform(const DhRow& row, double theta);
/// The same with cos α and sin α of the row given (the same bits as dh_transform).
Eigen::Isometry3d dh_transform(const DhRow& row, double cos_alpha, double sin_alpha, double theta);

/// A chain frame's motion: a turn by `value` rad about `axis` or a shift by `value` m along it.
Eigen::Isometry3d joint_motion(const Eigen::Vector3d& axis, bool prismatic, double value);

}  // namespace hump
