// A 6-DOF arm built in code as a chain of URDF-style joints (a UR-like layout: base yaw,
// shoulder and elbow pitch, three wrist joints), with spheres on every link and a parallel
// gripper, for tests of chain robots that need no URDF file.
#pragma once

#include <Eigen/Geometry>
#include <numbers>

#include <string>

#include "hump/plan/problem.hpp"
#include "hump/robot/robot_model.hpp"

namespace hump::test {

inline RobotModel chain_arm(bool with_prismatic = false) {
  RobotModel m;
  m.name = "chain_arm";
  m.hand_kind = HandKind::kParallelGripper;
  m.gripper = {0.06, 0.10};
  auto add = [&](const char* link, int parent, Eigen::Vector3d xyz, Eigen::Vector3d rpy,
                 Eigen::Vector3d axis, JointType type) {
    ChainFrame f;
    f.link = link;
    f.joint = std::string(link) + "_joint";
    f.parent = parent;
    f.origin.translation() = xyz;
    f.origin.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                         Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                         Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                            .toRotationMatrix();
    f.axis = axis.normalized();
    f.type = type;
    if (type != JointType::kFixed) f.variable = m.arm_dof();
    m.chain.push_back(f);
    return static_cast<int>(m.chain.size()) - 1;
  };
  const double h = std::numbers::pi / 2.0;
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ(), y = Eigen::Vector3d::UnitY();
  const int base = add("base_link", -1, {0, 0, 0}, {0, 0, 0}, z, JointType::kFixed);
  const int shoulder = add("shoulder", base, {0, 0, 0.09}, {0, 0, 0}, z, JointType::kRevolute);
  const int upper = add("upper_arm", shoulder, {0, 0.13, 0}, {0, h, 0}, y, JointType::kRevolute);
  const int fore = add("forearm", upper, {0, -0.12, 0.42}, {0, 0, 0}, y, JointType::kRevolute);
  int wrist1 = add("wrist_1", fore, {0, 0, 0.39}, {0, h, 0}, y, JointType::kRevolute);
  if (with_prismatic)
    wrist1 = add("slide", wrist1, {0, 0, 0}, {0, 0, 0}, Eigen::Vector3d(0, 1, 1), JointType::kPrismatic);
  const int wrist2 = add("wrist_2", wrist1, {0, 0.09, 0}, {0, 0, 0}, z, JointType::kRevolute);
  const int wrist3 = add("wrist_3", wrist2, {0, 0, 0.09}, {0, 0, 0}, y, JointType::kRevolute);
  const int tool = add("tool", wrist3, {0, 0.08, 0}, {-h, 0, 0}, z, JointType::kFixed);
  add("hand", tool, {0, 0, 0.10}, {0, 0, 0}, z, JointType::kFixed);  // the hand frame
  const int n = m.arm_dof();
  m.q_min = Eigen::VectorXd::Constant(n, -2.0 * std::numbers::pi);
  m.q_max = Eigen::VectorXd::Constant(n, 2.0 * std::numbers::pi);
  if (with_prismatic) {
    m.q_min[4] = -0.05;
    m.q_max[4] = 0.05;
  }
  m.omega_max = Eigen::VectorXd::Constant(n, 1.0);
  m.alpha_max = Eigen::VectorXd::Constant(n, 2.0);
  m.home = Eigen::VectorXd::Zero(n);
  // Spheres along each link, in its frame; the link is frame 1 + its chain index.
  auto spheres = [&](int link, Eigen::Vector3d from, Eigen::Vector3d to, double r, int count) {
    for (int i = 0; i < count; ++i) {
      const double u = count > 1 ? static_cast<double>(i) / (count - 1) : 0.5;
      m.shapes.spheres.push_back({m.chain[static_cast<std::size_t>(link)].link, link + 1,
                                  from + u * (to - from), r});
    }
  };
  spheres(base, {0, 0, 0.03}, {0, 0, 0.03}, 0.07, 1);
  spheres(upper, {0, 0, 0}, {0, 0, 0.42}, 0.06, 5);
  spheres(fore, {0, 0, 0}, {0, 0, 0.39}, 0.05, 5);
  spheres(wrist2, {0, 0, 0}, {0, 0, 0.06}, 0.045, 2);
  spheres(tool, {0, 0, 0.02}, {0, 0, 0.08}, 0.04, 3);
  for (const LinkSphere& s : m.shapes.spheres) {
    LinkGeometry g;
    g.link = s.link;
    g.frame = s.frame;
    g.X_FG.translation() = s.center_F;
    g.kind = LinkGeometry::Kind::kSphere;
    g.size = Eigen::Vector3d(s.radius * 0.8, 0, 0);  // the true shape inside its sphere
    m.shapes.geometry.push_back(g);
  }
  m.shapes.self_pairs = {{"base_link", "forearm"}, {"base_link", "tool"}, {"upper_arm", "tool"}};
  for (int i = 0; i < n; ++i) m.joint_names.push_back(RobotModel::default_joint_name(n, i));
  return m;
}

// The chain arm with its start posture for planner tests; `source` names the test.
inline Problem chain_problem(const std::string& source) {
  Problem p;
  p.robot = chain_arm();
  p.start_posture = Eigen::VectorXd::Zero(p.robot.dof());
  p.start_posture << 0.3, -0.6, 1.6, -1.0, 0.0, 0.0;
  p.source = source;
  return p;
}

// A goal posture 1.6 rad of base yaw away from chain_problem's start.
inline Eigen::VectorXd chain_goal_posture(const Problem& p) {
  Eigen::VectorXd q = p.start_posture;
  q[0] = -1.3;
  return q;
}

}  // namespace hump::test
