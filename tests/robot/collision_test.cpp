// The planner's spheres cover the true link shapes: random points of every capsule and of the
// palm box, at random postures, lie inside some sphere of the same link.
#include <gtest/gtest.h>

#include <random>

#include "../support/property_env.hpp"
#include "../support/random_posture.hpp"
#include "hump/robot/aros.hpp"
#include "hump/robot/collision.hpp"

namespace hump {
namespace {

Eigen::Vector3d random_in_ball(std::mt19937& rng, double radius) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (;;) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    if (p.squaredNorm() <= 1.0) return radius * p;
  }
}

bool covered(const std::vector<CollisionSphere>& spheres, const KinematicsData& d,
             const std::string& link, const Eigen::Vector3d& p) {
  for (const auto& s : spheres)
    if (s.link == link && (sphere_center(d, s) - p).norm() <= s.radius + 1e-12) return true;
  return false;
}

TEST(CollisionSpheres, CoverEveryCapsuleAndThePalmBox) {
  for (ArmSide side : {ArmSide::kRight, ArmSide::kLeft}) {
    const RobotModel m = make_aros(side);
    const Kinematics kin(m);
    const auto spheres = make_collision_spheres(m, kin);
    KinematicsData d = kin.make_data();
    std::mt19937 rng(test::property_seed(17));
    std::uniform_real_distribution<double> u01(0.0, 1.0), u11(-1.0, 1.0);
    const int trials = test::property_cases(200);
    for (int trial = 0; trial < trials; ++trial) {
      kin.forward(test::random_posture(m, rng), d);
      for (const CapsuleLink& c : m.shapes.capsules) {
        const auto [a, b] = capsule_axis(kin, d, c);
        for (int k = 0; k < 50; ++k) {
          // Include the end caps: the axis point may be any point of the segment.
          const Eigen::Vector3d p = a + u01(rng) * (b - a) + random_in_ball(rng, c.radius);
          ASSERT_TRUE(covered(spheres, d, c.name, p)) << c.name << " trial " << trial;
        }
      }
      const auto& X = d.X_WF[kin.palm_frame()];
      for (int k = 0; k < 50; ++k) {
        const Eigen::Vector3d p_P =
            m.shapes.palm.center_P +
            m.shapes.palm.half_extents.cwiseProduct(Eigen::Vector3d(u11(rng), u11(rng), u11(rng)));
        ASSERT_TRUE(covered(spheres, d, "palm", X * p_P)) << "palm trial " << trial;
      }
    }
  }
}

TEST(CollisionSpheres, RespectTheInflationRule) {
  const RobotModel m = make_aros(ArmSide::kRight);
  const Kinematics kin(m);
  const auto spheres = make_collision_spheres(m, kin);
  for (const CapsuleLink& c : m.shapes.capsules) {
    int count = 0;
    for (const auto& s : spheres) {
      if (s.link != c.name) continue;
      ++count;
      EXPECT_GT(s.radius, c.radius);
      EXPECT_LE(s.radius, m.sphere_inflation * c.radius + 1e-12) << c.name;
    }
    EXPECT_GE(count, 2) << c.name;
  }
  for (const auto& s : spheres) {
    if (s.link == "palm") {
      EXPECT_LE(s.radius, m.palm_sphere_radius + 1e-12);
    }
  }
}

TEST(CollisionSpheres, CapsuleAxesAreRigid) {
  const RobotModel m = make_aros(ArmSide::kRight);
  const Kinematics kin(m);
  KinematicsData d = kin.make_data();
  kin.forward(m.home, d);
  std::vector<double> lengths;
  for (const auto& c : m.shapes.capsules) {
    const auto [a, b] = capsule_axis(kin, d, c);
    lengths.push_back((b - a).norm());
  }
  std::mt19937 rng(19);
  for (int trial = 0; trial < 200; ++trial) {
    kin.forward(test::random_posture(m, rng), d);
    for (size_t i = 0; i < lengths.size(); ++i) {
      const auto [a, b] = capsule_axis(kin, d, m.shapes.capsules[i]);
      EXPECT_NEAR((b - a).norm(), lengths[i], 1e-12) << m.shapes.capsules[i].name;
    }
  }
}

}  // namespace
}  // namespace hump
