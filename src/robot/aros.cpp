#include "hump/robot/aros.hpp"

#include <numbers>

#include "hump/robot/kinematics.hpp"

namespace hump {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::VectorXd degrees(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x * kDeg;
  return v;
}
}  // namespace

LinkShapes aros_link_shapes() {
  LinkShapes s;
  s.capsules = {
      {"upper_arm", kShoulder, kElbow, 0.0, 1.0, 0.060},
      {"forearm", kElbow, kWrist, 0.0, 1.0, 0.050},
      // Wrist flange and hand body, up to where the palm box begins.
      {"hand_body", kWrist, kPalm, 0.0, 0.75, 0.045},
  };
  const char* names[3] = {"f1", "f2", "f3"};
  for (int k = 0; k < 3; ++k) {
    const std::string f = names[k];
    s.capsules.push_back({f + "_spread_link", finger_point(k, kBase), finger_point(k, kKnuckle),
                          0.0, 1.0, 0.012});
    s.capsules.push_back({f + "_proximal", finger_point(k, kKnuckle), finger_point(k, kDistal),
                          0.0, 1.0, 0.012});
    s.capsules.push_back(
        {f + "_distal", finger_point(k, kDistal), finger_point(k, kTip), 0.0, 1.0, 0.010});
  }
  // Barrett palm: 90 × 90 × 70 mm behind the palm point (the approach axis is +z).
  s.palm.center_P = {0.0, 0.0, -0.035};
  s.palm.half_extents = {0.045, 0.045, 0.035};
  BodyBox torso;
  torso.name = "torso";
  torso.X_WB.translation() = Eigen::Vector3d(0.0, 0.0, 1.203);
  torso.half_extents = Eigen::Vector3d(0.1565, 0.5060, 0.7501) / 2.0;
  s.body.push_back(torso);
  return s;
}

RobotModel make_aros(ArmSide side) {
  const bool right = side == ArmSide::kRight;
  RobotModel m;
  m.name = right ? "aros_right" : "aros_left";
  Eigen::Matrix4d base;
  if (right)
    base << -1, 0, 0, 0, 0, -1, 0, 0.050, 0, 0, 1, 1.500, 0, 0, 0, 1;
  else
    base << -1, 0, 0, 0, 0, 1, 0, -0.050, 0, 0, -1, 1.500, 0, 0, 0, 1;
  m.X_WB.matrix() = base;
  m.arm = {
      {90 * kDeg, 0.0, 0.340, 0.0},  {90 * kDeg, 0.0, 0.0, 0.0},
      {-90 * kDeg, 0.0, 0.390, 0.0}, {90 * kDeg, 0.0, 0.0, 0.0},
      {-90 * kDeg, 0.0, 0.374, 0.0}, {90 * kDeg, 0.0, 0.0, 0.0},
      {-90 * kDeg, 0.0, 0.280, 0.0},
  };
  if (right) {
    m.q_min = degrees({-150, -95, -90, -165, -165, -120, -90, 0, 0, 0, 0});
    m.q_max = degrees({90, 45, 140, 10, 165, 120, 165, 180, 140, 140, 140});
    m.home = degrees({-137.50, -77.94, 106.59, -95.42, -43.28, -64.00, 47.97, 0, 69.96, 69.96,
                      69.96});
  } else {
    m.q_min = degrees({-90, -95, -140, -165, -165, -120, 90, 0, 0, 0, 0});
    m.q_max = degrees({150, 45, 90, 10, 165, 120, 330, 180, 140, 140, 140});
    m.home = degrees({137.50, -77.94, -106.59, -95.42, 43.28, -64.00, 132.03, 0, 69.96, 69.96,
                      69.96});
  }
  m.omega_max = Eigen::VectorXd::Constant(m.dof(), 50 * kDeg);
  m.alpha_max = Eigen::VectorXd::Constant(m.dof(), 10 * kDeg);
  m.shapes = aros_link_shapes();
  // robots/aros.yaml names no joint: the defaults, as the file reader gives them.
  for (int i = 0; i < m.dof(); ++i)
    m.joint_names.push_back(RobotModel::default_joint_name(m.arm_dof(), i));
  return m;
}

}  // namespace hump
