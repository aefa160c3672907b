// ARoS forward kinematics against the published check values, and every analytic Jacobian
// against central finite differences at 1000 seeded random postures.
#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "../support/property_env.hpp"
#include "../support/random_posture.hpp"
#include "hump/robot/aros.hpp"
#include "hump/robot/collision.hpp"
#include "hump/robot/kinematics.hpp"

namespace hump {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(ArosKinematics, ZeroPosturePointsAlongY) {
  for (ArmSide side : {ArmSide::kRight, ArmSide::kLeft}) {
    const RobotModel m = make_aros(side);
    const Kinematics kin(m);
    KinematicsData d = kin.make_data();
    kin.forward(Eigen::VectorXd::Zero(m.dof()), d);
    const double s = side == ArmSide::kRight ? 1.0 : -1.0;
    EXPECT_TRUE(kin.point(d, kShoulder).isApprox(Eigen::Vector3d(0, s * 0.390, 1.5), 1e-12));
    EXPECT_TRUE(kin.point(d, kElbow).isApprox(Eigen::Vector3d(0, s * 0.780, 1.5), 1e-12));
    EXPECT_TRUE(kin.point(d, kWrist).isApprox(Eigen::Vector3d(0, s * 1.154, 1.5), 1e-12));
    EXPECT_TRUE(kin.point(d, kPalm).isApprox(Eigen::Vector3d(0, s * 1.434, 1.5), 1e-12));
  }
}

TEST(ArosKinematics, RightHomePalmMatchesPublishedValue) {
  const RobotModel m = make_aros(ArmSide::kRight);
  const Kinematics kin(m);
  KinematicsData d = kin.make_data();
  kin.forward(m.home, d);
  const Eigen::Vector3d palm = kin.point(d, kPalm);
  // aros.md: "at the right home posture the palm is at about (−222, 395, 1016) mm".
  EXPECT_NEAR(palm.x(), -0.222, 1e-3);
  EXPECT_NEAR(palm.y(), 0.395, 1e-3);
  EXPECT_NEAR(palm.z(), 1.016, 1e-3);
}

TEST(ArosKinematics, LeftArmMirrorsRightArm) {
  const RobotModel right = make_aros(ArmSide::kRight), left = make_aros(ArmSide::kLeft);
  const Kinematics kr(right), kl(left);
  KinematicsData dr = kr.make_data(), dl = kl.make_data();
  kr.forward(right.home, dr);
  kl.forward(left.home, dl);
  for (int key : {kShoulder, kElbow, kWrist, kPalm}) {
    const Eigen::Vector3d p = kr.point(dr, key), q = kl.point(dl, key);
    EXPECT_NEAR(p.x(), q.x(), 1e-9) << key_point_name(key);
    EXPECT_NEAR(p.y(), -q.y(), 1e-9) << key_point_name(key);
    EXPECT_NEAR(p.z(), q.z(), 1e-9) << key_point_name(key);
  }
}

TEST(ArosKinematics, FramesAreRigidTransforms) {
  const RobotModel m = make_aros(ArmSide::kRight);
  const Kinematics kin(m);
  KinematicsData d = kin.make_data();
  std::mt19937 rng(3);
  for (int trial = 0; trial < 100; ++trial) {
    kin.forward(test::random_posture(m, rng), d);
    for (const auto& X : d.X_WF) {
      EXPECT_TRUE((X.linear().transpose() * X.linear()).isIdentity(1e-12));
      EXPECT_NEAR(X.linear().determinant(), 1.0, 1e-12);
    }
  }
}

TEST(ArosKinematics, EveryFrameIsItsRowTransformTimesItsParentBitForBit) {
  // forward() caches cos α, sin α and the joint-free transforms: the frames must still be
  // exactly X_parent · dh_transform(row, θ) of the row's own angles.
  const RobotModel m = make_aros(ArmSide::kRight);
  const Kinematics kin(m);
  KinematicsData d = kin.make_data();
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = test::random_posture(m, rng);
    kin.forward(q, d);
    for (int f = 1; f < kin.frame_count(); ++f) {
      const KinematicFrame& fr = kin.frame(f);
      const double theta = fr.row.theta_offset + (fr.joint >= 0 ? fr.coupling * q[fr.joint] : 0.0);
      const Eigen::Isometry3d expected = d.X_WF[fr.parent] * dh_transform(fr.row, theta);
      EXPECT_TRUE((d.X_WF[f].matrix().array() == expected.matrix().array()).all()) << "frame " << f;
    }
  }
}

TEST(ArosKinematics, FlaggedFramesGetTheFullForwardValuesAndTheOthersAreLeftAlone) {
  const RobotModel m = make_aros(ArmSide::kRight);
  const Kinematics kin(m);
  const int tip = kin.key_frame(finger_point(1, kTip));
  const std::vector<bool> flags = kin.frames_up_to({kin.palm_frame(), tip});
  ASSERT_EQ(flags.size(), static_cast<size_t>(kin.frame_count()));
  for (int f = tip; f >= 0; f = kin.frame(f).parent) EXPECT_TRUE(flags[static_cast<size_t>(f)]);
  EXPECT_FALSE(flags[static_cast<size_t>(kin.key_frame(finger_point(0, kTip)))]);
  std::mt19937 rng(6);
  KinematicsData full = kin.make_data(), part = kin.make_data();
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = test::random_posture(m, rng);
    kin.forward(q, full);
    const KinematicsData before = part;
    kin.forward(q, part, flags);
    for (int f = 0; f < kin.frame_count(); ++f) {
      const auto& got = part.X_WF[static_cast<size_t>(f)].matrix();
      const auto& want = (flags[static_cast<size_t>(f)] ? full : before).X_WF[static_cast<size_t>(f)].matrix();
      EXPECT_TRUE((got.array() == want.array()).all()) << "frame " << f;
    }
  }
  EXPECT_THROW(kin.forward(Eigen::VectorXd::Zero(m.dof()), part, std::vector<bool>(2, true)),
               std::invalid_argument);
}

TEST(BarrettFingers, SegmentLengthsFollowTheHandParameters) {
  const RobotModel m = make_aros(ArmSide::kRight);
  const Kinematics kin(m);
  KinematicsData d = kin.make_data();
  std::mt19937 rng(5);
  for (int trial = 0; trial < 100; ++trial) {
    kin.forward(test::random_posture(m, rng), d);
    for (int k = 0; k < 3; ++k) {
      auto p = [&](int which) { return kin.point(d, finger_point(k, which)); };
      EXPECT_NEAR((p(kKnuckle) - p(kBase)).norm(), m.hand.A1, 1e-12);
      EXPECT_NEAR((p(kDistal) - p(kKnuckle)).norm(), m.hand.A2, 1e-12);
      EXPECT_NEAR((p(kTip) - p(kDistal)).norm(), std::hypot(m.hand.A3, m.hand.D3), 1e-12);
      EXPECT_NEAR((p(kBase) - kin.point(d, kPalm)).norm(), std::abs(m.hand.r[k]) * m.hand.Aw,
                  1e-12);
    }
  }
}

TEST(BarrettFingers, FlexionBendsTowardTheApproachAxis) {
  const RobotModel m = make_aros(ArmSide::kRight);
  const Kinematics kin(m);
  KinematicsData d = kin.make_data();
  Eigen::VectorXd q = m.home;
  const int f = m.finger_index(2);
  q[f] = 0.0;
  kin.forward(q, d);
  const Eigen::Vector3d z = d.X_WF[kin.palm_frame()].linear().col(2);
  const Eigen::Vector3d palm = kin.point(d, kPalm);
  // The proximal phalanx lies in the palm plane when open and along +z when flexed 90°.
  const double open = (kin.point(d, finger_point(2, kDistal)) - palm).dot(z);
  q[f] = 90 * kDeg;
  kin.forward(q, d);
  const double bent = (kin.point(d, finger_point(2, kDistal)) - palm).dot(z);
  EXPECT_NEAR(open, m.hand.A2 * std::sin(m.hand.phi2), 1e-12);
  EXPECT_NEAR(bent, m.hand.A2 * std::cos(m.hand.phi2), 1e-12);
}

// Central differences of FK; h = 1e-6 rad gives truncation ~1e-13 and round-off ~1e-10.
class JacobianTest : public ::testing::TestWithParam<ArmSide> {};

TEST_P(JacobianTest, AllPointsAxesAndSpheresMatchFiniteDifferences) {
  const RobotModel m = make_aros(GetParam());
  const Kinematics kin(m);
  const auto spheres = make_collision_spheres(m, kin);
  KinematicsData d = kin.make_data(), dp = kin.make_data(), dm = kin.make_data();
  Eigen::Matrix3Xd J(3, m.dof());
  std::mt19937 rng(test::property_seed(2026));
  const double h = 1e-6, tol = 1e-6;
  double worst = 0.0;
  const int trials = test::property_cases(1000);
  for (int trial = 0; trial < trials; ++trial) {
    const Eigen::VectorXd q = test::random_posture(m, rng);
    kin.forward(q, d);
    // Numerical derivative of a function of the posture, column by column.
    auto check = [&](const Eigen::Matrix3Xd& analytic, auto&& value, const char* what) {
      for (int j = 0; j < m.dof(); ++j) {
        Eigen::VectorXd qp = q, qm = q;
        qp[j] += h;
        qm[j] -= h;
        kin.forward(qp, dp);
        kin.forward(qm, dm);
        const Eigen::Vector3d fd = (value(dp) - value(dm)) / (2 * h);
        const double err = (fd - analytic.col(j)).cwiseAbs().maxCoeff();
        worst = std::max(worst, err);
        ASSERT_LT(err, tol) << what << " joint " << j << " trial " << trial;
      }
    };
    for (int key = 0; key < kKeyPointCount; ++key) {
      kin.key_point_jacobian(d, key, J);
      check(J, [&](const KinematicsData& x) { return kin.point(x, key); },
            std::string(key_point_name(key)).c_str());
    }
    for (int axis = 0; axis < 3; ++axis) {
      kin.axis_jacobian(d, kin.palm_frame(), d.X_WF[kin.palm_frame()].linear().col(axis), J);
      check(J,
            [&](const KinematicsData& x) -> Eigen::Vector3d {
              return x.X_WF[kin.palm_frame()].linear().col(axis);
            },
            "hand axis");
    }
    if (trial % 10 == 0) {
      for (const auto& s : spheres) {
        sphere_jacobian(kin, d, s, J);
        check(J, [&](const KinematicsData& x) { return sphere_center(x, s); }, s.link.c_str());
      }
    }
  }
  RecordProperty("worst_abs_error", std::to_string(worst));
}

INSTANTIATE_TEST_SUITE_P(BothArms, JacobianTest,
                         ::testing::Values(ArmSide::kRight, ArmSide::kLeft));

}  // namespace
}  // namespace hump
