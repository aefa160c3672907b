// Kinematics of chain (URDF-style) robots: forward kinematics against a product of joint
// transforms written here, and the analytic Jacobians against central finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "../support/chain_arm.hpp"
#include "../support/property_env.hpp"
#include "../support/random_posture.hpp"
#include "hump/robot/kinematics.hpp"

namespace hump {
namespace {

// Rodrigues' rotation about a unit axis, independent of Eigen::AngleAxis.
Eigen::Matrix4d motion(const ChainFrame& f, double q) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  const Eigen::Vector3d a = f.axis.normalized();
  if (f.type == JointType::kPrismatic) {
    T.block<3, 1>(0, 3) = q * a;
  } else if (f.type == JointType::kRevolute) {
    Eigen::Matrix3d K;
    K << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
    T.block<3, 3>(0, 0) = Eigen::Matrix3d::Identity() + std::sin(q) * K + (1 - std::cos(q)) * K * K;
  }
  return T;
}

TEST(ChainKinematics, ForwardKinematicsIsTheProductOfTheJointTransforms) {
  for (bool prismatic : {false, true}) {
    const RobotModel m = test::chain_arm(prismatic);
    const Kinematics kin(m);
    ASSERT_EQ(kin.frame_count(), static_cast<int>(m.chain.size()) + 1);
    KinematicsData data = kin.make_data();
    std::mt19937 rng(test::property_seed(11));
    for (int c = 0; c < test::property_cases(1000); ++c) {
      const Eigen::VectorXd q = test::random_posture(m, rng);
      kin.forward(q, data);
      std::vector<Eigen::Matrix4d> X(m.chain.size());
      for (std::size_t i = 0; i < m.chain.size(); ++i) {
        const ChainFrame& f = m.chain[i];
        const Eigen::Matrix4d parent =
            f.parent < 0 ? m.X_WB.matrix() : X[static_cast<std::size_t>(f.parent)];
        X[i] = parent * f.origin.matrix() * motion(f, f.variable >= 0 ? q[f.variable] : 0.0);
        ASSERT_LT((X[i] - data.X_WF[i + 1].matrix()).cwiseAbs().maxCoeff(), 1e-12)
            << "frame " << f.link << ", case " << c;
      }
    }
  }
}

TEST(ChainKinematics, JacobiansMatchCentralFiniteDifferences) {
  for (bool prismatic : {false, true}) {
    const RobotModel m = test::chain_arm(prismatic);
    const Kinematics kin(m);
    KinematicsData data = kin.make_data(), plus = kin.make_data(), minus = kin.make_data();
    std::mt19937 rng(test::property_seed(12));
    std::uniform_real_distribution<double> offset(-0.1, 0.1);
    const double h = 1e-6;
    Eigen::Matrix3Xd J(3, m.dof()), Ju(3, m.dof());
    for (int c = 0; c < test::property_cases(1000); ++c) {
      const Eigen::VectorXd q = test::random_posture(m, rng);
      kin.forward(q, data);
      for (int f = 1; f < kin.frame_count(); ++f) {
        const Eigen::Vector3d p_F(offset(rng), offset(rng), offset(rng));
        const Eigen::Vector3d u_F = Eigen::Vector3d(offset(rng), offset(rng), 1.0).normalized();
        kin.point_jacobian(data, f, data.X_WF[f] * p_F, J);
        kin.axis_jacobian(data, f, data.X_WF[f].linear() * u_F, Ju);
        for (int k = 0; k < m.dof(); ++k) {
          Eigen::VectorXd qp = q, qm = q;
          qp[k] += h;
          qm[k] -= h;
          kin.forward(qp, plus);
          kin.forward(qm, minus);
          const Eigen::Vector3d dp = (plus.X_WF[f] * p_F - minus.X_WF[f] * p_F) / (2 * h);
          const Eigen::Vector3d du =
              (plus.X_WF[f].linear() * u_F - minus.X_WF[f].linear() * u_F) / (2 * h);
          ASSERT_LT((dp - J.col(k)).norm(), 1e-7) << "frame " << f << " joint " << k;
          ASSERT_LT((du - Ju.col(k)).norm(), 1e-7) << "frame " << f << " joint " << k;
        }
      }
    }
  }
}

TEST(ChainKinematics, ThePalmIsTheLastFrameAndTheHandIsWhatTheLastJointCarries) {
  const RobotModel m = test::chain_arm();
  const Kinematics kin(m);
  EXPECT_EQ(kin.palm_frame(), kin.frame_count() - 1);
  for (std::size_t i = 0; i < m.chain.size(); ++i) {
    const std::string& link = m.chain[i].link;
    const bool hand = link == "wrist_3" || link == "tool" || link == "hand";
    EXPECT_EQ(kin.is_hand_frame(static_cast<int>(i) + 1), hand) << link;
  }
  EXPECT_FALSE(kin.is_hand_frame(0));
  // The shoulder is the first joint's frame: no joint moves it.
  KinematicsData a = kin.make_data(), b = kin.make_data();
  std::mt19937 rng(3);
  kin.forward(test::random_posture(m, rng), a);
  kin.forward(test::random_posture(m, rng), b);
  EXPECT_LT((kin.point(a, kShoulder) - kin.point(b, kShoulder)).norm(), 1e-15);
  EXPECT_GT((kin.point(a, kPalm) - kin.point(b, kPalm)).norm(), 1e-3);
}

TEST(ChainKinematics, AChildBeforeItsParentIsRefused) {
  RobotModel m = test::chain_arm();
  m.chain[1].parent = 3;
  EXPECT_THROW(Kinematics{m}, std::invalid_argument);
}

}  // namespace
}  // namespace hump
