#include "hump/robot/kinematics.hpp"

#include <numbers>
#include <stdexcept>

namespace hump {

namespace {
constexpr std::string_view kFingerPointNames[4] = {"base", "knuckle", "distal", "tip"};
constexpr std::string_view kArmPointNames[4] = {"shoulder", "elbow", "wrist", "palm"};
constexpr std::string_view kFingerNames[3] = {"f1", "f2", "f3"};
}  // namespace

std::string_view key_point_name(int key) {
  if (key >= 0 && key < kFingerBase) return kArmPointNames[key];
  if (key >= kFingerBase && key < kKeyPointCount) {
    // Static storage: names like "f2_tip" are built once.
    static const std::vector<std::string> names = [] {
      std::vector<std::string> out;
      for (auto f : kFingerNames)
        for (auto p : kFingerPointNames) out.push_back(std::string(f) + "_" + std::string(p));
      return out;
    }();
    return names[key - kFingerBase];
  }
  throw std::out_of_range("key_point_name: no key point " + std::to_string(key));
}

Eigen::Isometry3d dh_transform(const DhRow& row, double theta) {
  return dh_transform(row, std::cos(row.alpha), std::sin(row.alpha), theta);
}

Eigen::Isometry3d dh_transform(const DhRow& row, double ca, double sa, double theta) {
  const double ct = std::cos(theta), st = std::sin(theta);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  auto& M = T.matrix();
  M << ct, -st, 0.0, row.a,             //
      st * ca, ct * ca, -sa, -sa * row.d,  //
      st * sa, ct * sa, ca, ca * row.d,    //
      0.0, 0.0, 0.0, 1.0;
  return T;
}

Eigen::Isometry3d joint_motion(const Eigen::Vector3d& axis, bool prismatic, double value) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (prismatic)
    T.translation() = value * axis;
  else
    T.linear() = Eigen::AngleAxisd(value, axis).toRotationMatrix();
  return T;
}

namespace {

// Chain (URDF) layout: frame 0 the base, 1 + i the model's chain[i], the last one the palm.
void build_chain(const RobotModel& model, std::vector<KinematicFrame>& frames,
                 std::vector<int>& key_frames, std::vector<bool>& hand_frames) {
  std::vector<int> joint_frames;  // frame of each posture variable, in order
  for (std::size_t i = 0; i < model.chain.size(); ++i) {
    const ChainFrame& c = model.chain[i];
    if (c.parent >= static_cast<int>(i))
      throw std::invalid_argument("Kinematics: chain frame " + c.link +
                                  " comes before its parent");
    KinematicFrame f;
    f.parent = c.parent + 1;
    f.chain = true;
    f.origin = c.origin;
    f.axis = c.axis;
    f.prismatic = c.type == JointType::kPrismatic;
    f.joint = c.type == JointType::kFixed ? -1 : c.variable;
    if (f.joint >= 0) joint_frames.push_back(static_cast<int>(frames.size()));
    frames.push_back(f);
  }
  const int n = static_cast<int>(joint_frames.size());
  const int palm = static_cast<int>(frames.size()) - 1;
  // Shoulder: the first joint's frame, which no joint moves; elbow and wrist by position in
  // the chain (a 7-DOF arm's 4th and 6th joints, a 6-DOF arm's 3rd and 5th).
  key_frames = {joint_frames[0], joint_frames[static_cast<std::size_t>((n - 1) / 2)],
                joint_frames[static_cast<std::size_t>(n - 2)], palm};
  for (int k = 0; k < 12; ++k) key_frames.push_back(palm);
  // The hand: what the last joint carries (its link, the gripper and the hand frame); the
  // gripper need not hang below the group's tip link (the UR5's hangs off its wrist).
  hand_frames.assign(frames.size(), false);
  const int tip = joint_frames.back();
  for (std::size_t f = 0; f < frames.size(); ++f)
    for (int a = static_cast<int>(f); a > 0; a = frames[static_cast<std::size_t>(a)].parent)
      if (a == tip) hand_frames[f] = true;
}

}  // namespace

Kinematics::Kinematics(const RobotModel& model)
    : arm_dof_(model.arm_dof()), dof_(model.dof()) {
  base_pose_ = model.X_WB;
  frames_.push_back(KinematicFrame{});
  if (model.is_chain()) {
    if (arm_dof_ < 2) throw std::invalid_argument("Kinematics: an arm needs at least 2 joints");
    build_chain(model, frames_, key_frames_, hand_frames_);
    palm_frame_ = frame_count() - 1;
    chains_.resize(frames_.size());
    for (int f = 0; f < frame_count(); ++f)
      for (int a = f; a >= 0; a = frames_[a].parent)
        if (frames_[a].joint >= 0) chains_[f].push_back(a);
    cache_dh_constants();
    return;
  }
  if (arm_dof_ < 5) throw std::invalid_argument("Kinematics: an arm needs at least 5 joints");
  // Frame 0: the arm base, fixed in the world.
  for (int i = 0; i < arm_dof_; ++i)
    frames_.push_back({.parent = i, .row = model.arm[i], .joint = i, .coupling = 1.0});

  // Barrett fingers in the palm frame (see reference rows in docs/robot-file.md).
  const BarrettHand& h = model.hand;
  const int palm = arm_dof_;
  const double half_pi = std::numbers::pi / 2.0;
  for (int k = 0; k < 3; ++k) {
    const int first = frame_count();
    frames_.push_back({.parent = palm,
                       .row = {0.0, h.r[k] * h.Aw, 0.0, -half_pi * h.j[k]},
                       .joint = h.r[k] != 0.0 ? model.spread_index() : -1,
                       .coupling = h.r[k]});
    frames_.push_back({.parent = first,
                       .row = {half_pi, h.A1, 0.0, h.phi2},
                       .joint = model.finger_index(k),
                       .coupling = 1.0});
    frames_.push_back({.parent = first + 1,
                       .row = {0.0, h.A2, 0.0, h.phi3},
                       .joint = model.finger_index(k),
                       .coupling = h.distal_coupling});
    frames_.push_back({.parent = first + 2, .row = {-half_pi, h.A3, h.D3, 0.0}});
  }

  chains_.resize(frames_.size());
  for (int f = 0; f < frame_count(); ++f) {
    for (int a = f; a >= 0; a = frames_[a].parent)
      if (frames_[a].joint >= 0) chains_[f].push_back(a);
  }

  // Anthropomorphic 7-DOF convention: shoulder = frame 1, elbow = 3, wrist = 5, palm = n.
  key_frames_ = {1, 3, 5, palm};
  for (int k = 0; k < 3; ++k)
    for (int p = 0; p < 4; ++p) key_frames_.push_back(arm_dof_ + 1 + 4 * k + p);
  palm_frame_ = palm;
  hand_frames_.assign(frames_.size(), false);
  for (int f = palm; f < frame_count(); ++f) hand_frames_[static_cast<std::size_t>(f)] = true;
  cache_dh_constants();
}

void Kinematics::cache_dh_constants() {
  cos_alpha_.assign(frames_.size(), 1.0);
  sin_alpha_.assign(frames_.size(), 0.0);
  fixed_dh_.assign(frames_.size(), Eigen::Isometry3d::Identity());
  for (std::size_t f = 0; f < frames_.size(); ++f) {
    const KinematicFrame& fr = frames_[f];
    if (fr.chain) continue;
    cos_alpha_[f] = std::cos(fr.row.alpha);
    sin_alpha_[f] = std::sin(fr.row.alpha);
    if (fr.joint < 0)
      fixed_dh_[f] = dh_transform(fr.row, cos_alpha_[f], sin_alpha_[f], fr.row.theta_offset);
  }
}

KinematicsData Kinematics::make_data() const {
  KinematicsData d;
  d.X_WF.assign(frames_.size(), Eigen::Isometry3d::Identity());
  return d;
}

void Kinematics::forward(const Eigen::VectorXd& q, KinematicsData& data) const {
  forward(q, data, {});
}

void Kinematics::forward(const Eigen::VectorXd& q, KinematicsData& data,
                         const std::vector<bool>& frames) const {
  if (q.size() != dof_)
    throw std::invalid_argument("Kinematics::forward: posture has " + std::to_string(q.size()) +
                                " values, expected " + std::to_string(dof_));
  if (!frames.empty() && frames.size() != frames_.size())
    throw std::invalid_argument("Kinematics::forward: " + std::to_string(frames.size()) +
                                " frame flags, expected " + std::to_string(frames_.size()));
  if (data.X_WF.size() != frames_.size()) data = make_data();
  data.X_WF[0] = base_pose_;
  for (int f = 1; f < frame_count(); ++f) {
    if (!frames.empty() && !frames[static_cast<std::size_t>(f)]) continue;
    const KinematicFrame& fr = frames_[f];
    if (fr.chain) {
      data.X_WF[f] = data.X_WF[fr.parent] * fr.origin;
      if (fr.joint >= 0)
        data.X_WF[f] = data.X_WF[f] * joint_motion(fr.axis, fr.prismatic, fr.coupling * q[fr.joint]);
      continue;
    }
    if (fr.joint < 0) {
      data.X_WF[f] = data.X_WF[fr.parent] * fixed_dh_[f];
      continue;
    }
    const double theta = fr.row.theta_offset + fr.coupling * q[fr.joint];
    data.X_WF[f] = data.X_WF[fr.parent] * dh_transform(fr.row, cos_alpha_[f], sin_alpha_[f], theta);
  }
}

std::vector<bool> Kinematics::frames_up_to(const std::vector<int>& leaves) const {
  std::vector<bool> out(frames_.size(), false);
  for (int leaf : leaves)
    for (int f = leaf; f >= 0 && !out[static_cast<std::size_t>(f)]; f = frames_[f].parent)
      out[static_cast<std::size_t>(f)] = true;
  return out;
}

void Kinematics::point_jacobian(const KinematicsData& data, int frame, const Eigen::Vector3d& p_W,
                                Eigen::Ref<Eigen::Matrix3Xd> J) const {
  J.setZero();
  // A revolute joint about z_a through o_a moves p with z_a × (p − o_a), scaled by the coupling.
  for (int a : chains_[frame]) {
    const auto& X = data.X_WF[a];
    const KinematicFrame& fr = frames_[a];
    if (fr.chain) {
      const Eigen::Vector3d axis_W = X.linear() * fr.axis;
      J.col(fr.joint) += fr.coupling * (fr.prismatic ? axis_W : axis_W.cross(p_W - X.translation()));
      continue;
    }
    const Eigen::Vector3d z = X.linear().col(2);
    J.col(frames_[a].joint) += frames_[a].coupling * z.cross(p_W - X.translation());
  }
}

void Kinematics::axis_jacobian(const KinematicsData& data, int frame, const Eigen::Vector3d& u_W,
                               Eigen::Ref<Eigen::Matrix3Xd> J) const {
  J.setZero();
  for (int a : chains_[frame]) {
    const KinematicFrame& fr = frames_[a];
    if (fr.chain) {
      if (!fr.prismatic) J.col(fr.joint) += fr.coupling * (data.X_WF[a].linear() * fr.axis).cross(u_W);
      continue;
    }
    const Eigen::Vector3d z = data.X_WF[a].linear().col(2);
    J.col(frames_[a].joint) += frames_[a].coupling * z.cross(u_W);
  }
}

}  // namespace hump
