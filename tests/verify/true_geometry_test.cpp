// The true geometry: FCL distances of the primitives against closed-form distances at seeded
// random poses (sphere–sphere, box–sphere, cylinder–sphere, capsule against a table-like box,
// box–box), the lower bounds used to skip pairs, the pair rules, and the carried object.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "../support/property_env.hpp"
#include "../support/random_posture.hpp"
#include "hump/io/urdf_robot.hpp"
#include "hump/robot/aros.hpp"
#include "hump/verify/true_geometry.hpp"

namespace hump {
namespace {

Eigen::Isometry3d random_pose(std::mt19937& rng, double spread) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized())
                   .toRotationMatrix();
  X.translation() = spread * Eigen::Vector3d(u(rng), u(rng), u(rng));
  return X;
}

Object make_object(const std::string& name, Shape shape, const Eigen::Isometry3d& X_WO) {
  Object o;
  o.name = name;
  o.shape = shape;
  o.X_WO = X_WO;
  return o;
}

// Index of the pair with these names (either order), or −1.
int find_pair(const TrueGeometry& g, const std::string& a, const std::string& b) {
  for (int i = 0; i < g.pair_count(); ++i) {
    const GeometryPair& p = g.pair(i);
    if ((p.a_name == a && p.b_name == b) || (p.a_name == b && p.b_name == a)) return i;
  }
  return -1;
}

// Exact signed distance of a point to a box centred at the origin of its frame.
double box_sdf(const Eigen::Vector3d& p, const Eigen::Vector3d& half) {
  const Eigen::Vector3d q = p.cwiseAbs() - half;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

double cylinder_sdf(const Eigen::Vector3d& p, double r, double half_h) {
  const double dr = std::hypot(p.x(), p.y()) - r, dz = std::abs(p.z()) - half_h;
  return std::hypot(std::max(dr, 0.0), std::max(dz, 0.0)) + std::min(std::max(dr, dz), 0.0);
}

// Two scene objects, `held` carried so that it sits at X_WA: its pairs with `other` are the
// object–object pairs of the geometry.
struct TwoObjects {
  RobotModel robot = make_aros(ArmSide::kRight);
  Scene scene;
  TrueGeometry make(const Object& a, const Object& b) {
    scene.objects = {a, b};
    TrueGeometry g(robot, scene);
    g.set_posture(robot.home);
    const Eigen::Isometry3d X_WP = g.kinematics_data().X_WF[g.kinematics().palm_frame()];
    g.set_held(a.name, X_WP.inverse() * a.X_WO);
    return g;
  }
};

// Object–object distance of a carried object A at X_WA against B at X_WB.
double held_distance(TwoObjects& t, const Object& a, const Object& b, DistanceRecord* r = nullptr) {
  TrueGeometry g = t.make(a, b);
  const int i = find_pair(g, a.name, b.name);
  EXPECT_GE(i, 0);
  EXPECT_TRUE(g.pair_active(i));
  return g.pair_distance(i, std::numeric_limits<double>::infinity(), r);
}

TEST(TrueGeometryAnalytic, SphereSphereMatchesTheCentreDistanceBothSigns) {
  std::mt19937 rng(test::property_seed(11));
  std::uniform_real_distribution<double> size(0.02, 0.2);
  TwoObjects t;
  for (int c = 0; c < test::property_cases(200); ++c) {
    const double ra = size(rng), rb = size(rng);
    const Object a = make_object("a", Sphere{ra}, random_pose(rng, 0.3));
    const Object b = make_object("b", Sphere{rb}, random_pose(rng, 0.3));
    DistanceRecord rec;
    const double d = held_distance(t, a, b, &rec);
    const double expected = (a.X_WO.translation() - b.X_WO.translation()).norm() - ra - rb;
    EXPECT_NEAR(d, expected, 1e-9) << "case " << c;
    EXPECT_EQ(rec.part, "held:a");
    EXPECT_EQ(rec.other, "b");
    if (d > 0.0) {
      // Nearest points on the surfaces, in the world frame.
      EXPECT_NEAR((rec.p_part_W - a.X_WO.translation()).norm(), ra, 1e-6);
      EXPECT_NEAR((rec.p_other_W - b.X_WO.translation()).norm(), rb, 1e-6);
      EXPECT_NEAR((rec.p_part_W - rec.p_other_W).norm(), d, 1e-6);
    }
  }
}

TEST(TrueGeometryAnalytic, BoxSphereMatchesTheBoxSignedDistanceBothSigns) {
  std::mt19937 rng(test::property_seed(12));
  std::uniform_real_distribution<double> size(0.02, 0.4);
  TwoObjects t;
  int inside = 0;
  for (int c = 0; c < test::property_cases(300); ++c) {
    const Eigen::Vector3d box(size(rng), size(rng), size(rng));
    const double r = size(rng) / 4.0;
    const Object a = make_object("ball", Sphere{r}, random_pose(rng, 0.3));
    const Object b = make_object("box", Box{box}, random_pose(rng, 0.1));
    const double d = held_distance(t, a, b);
    const double expected = box_sdf(b.X_WO.inverse() * a.X_WO.translation(), box / 2.0) - r;
    EXPECT_NEAR(d, expected, 1e-9) << "case " << c;
    inside += expected < 0.0;
  }
  EXPECT_GT(inside, 10);  // the overlapping side was exercised
}

TEST(TrueGeometryAnalytic, CylinderSphereMatchesTheCylinderSignedDistance) {
  std::mt19937 rng(test::property_seed(13));
  std::uniform_real_distribution<double> size(0.02, 0.3);
  TwoObjects t;
  for (int c = 0; c < test::property_cases(300); ++c) {
    const double cr = size(rng) / 2.0, ch = size(rng), r = size(rng) / 4.0;
    const Object a = make_object("ball", Sphere{r}, random_pose(rng, 0.25));
    const Object b = make_object("can", Cylinder{cr, ch}, random_pose(rng, 0.05));
    const double d = held_distance(t, a, b);
    const double expected = cylinder_sdf(b.X_WO.inverse() * a.X_WO.translation(), cr, ch / 2.0) - r;
    // FCL's GJK on the curved cylinder: within 1e-6 m when apart (exact when overlapping).
    EXPECT_NEAR(d, expected, expected > 0.0 ? 2e-6 : 1e-9) << "case " << c;
  }
}

TEST(TrueGeometryAnalytic, CapsuleAgainstATableTopMatchesItsLowestAxisPoint) {
  // A 10 m × 10 m table whose top is just below (or just above) the lowest point of the
  // forearm capsule's axis, at random postures: distance = lowest axis height − top − radius.
  const RobotModel robot = make_aros(ArmSide::kRight);
  const Kinematics kin(robot);
  KinematicsData data = kin.make_data();
  std::mt19937 rng(test::property_seed(14));
  std::uniform_real_distribution<double> offset(-0.9, 0.5);
  const CapsuleLink& forearm = robot.shapes.capsules[1];
  ASSERT_EQ(forearm.name, "forearm");
  for (int c = 0; c < test::property_cases(200); ++c) {
    const Eigen::VectorXd q = test::random_posture(robot, rng);
    kin.forward(q, data);
    const double low = std::min(kin.point(data, forearm.point_a).z(), kin.point(data, forearm.point_b).z());
    const double expected = offset(rng) * forearm.radius;  // from −0.9 r (overlap) to +0.5 r
    const double top = low - forearm.radius - expected;
    Scene scene;
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Eigen::Vector3d(0.0, 0.0, top - 0.5);
    scene.objects = {make_object("table", Box{Eigen::Vector3d(10.0, 10.0, 1.0)}, X)};
    TrueGeometry g(robot, scene);
    g.set_posture(q);
    const int i = find_pair(g, "forearm", "table");
    ASSERT_GE(i, 0);
    DistanceRecord rec;
    const double d = g.pair_distance(i, std::numeric_limits<double>::infinity(), &rec);
    EXPECT_NEAR(d, expected, 1e-6) << "case " << c;
    EXPECT_TRUE(rec.depth_exact);
  }
}

TEST(TrueGeometryAnalytic, BoxBoxDistanceAndOverlapOfAlignedBoxes) {
  // Axis-aligned boxes: the distance is the norm of the per-axis gaps; an overlap's depth is
  // the smallest per-axis overlap (the separating-axis depth).
  std::mt19937 rng(test::property_seed(15));
  std::uniform_real_distribution<double> size(0.05, 0.3), u(-0.35, 0.35);
  TwoObjects t;
  int overlaps = 0;
  for (int c = 0; c < test::property_cases(300); ++c) {
    const Eigen::Vector3d sa(size(rng), size(rng), size(rng)), sb(size(rng), size(rng), size(rng));
    Eigen::Isometry3d Xa = Eigen::Isometry3d::Identity(), Xb = Eigen::Isometry3d::Identity();
    Xb.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Object a = make_object("a", Box{sa}, Xa);
    const Object b = make_object("b", Box{sb}, Xb);
    const Eigen::Vector3d gap = Xb.translation().cwiseAbs() - (sa + sb) / 2.0;
    const double expected = gap.maxCoeff() > 0.0 ? gap.cwiseMax(0.0).norm() : gap.maxCoeff();
    DistanceRecord rec;
    const double d = held_distance(t, a, b, &rec);
    EXPECT_NEAR(d, expected, 1e-6) << "case " << c;
    if (expected < 0.0) {
      ++overlaps;
      EXPECT_TRUE(rec.depth_exact);
    }
  }
  EXPECT_GT(overlaps, 10);
}

TEST(TrueGeometryAnalytic, RotatedBoxBoxDistanceAgreesWithAlternatingProjections) {
  // Separated rotated boxes: von Neumann's alternating projections converge to the closest
  // pair of two disjoint convex sets; a few hundred thousand rounds give a reference.
  std::mt19937 rng(test::property_seed(16));
  std::uniform_real_distribution<double> size(0.05, 0.3);
  TwoObjects t;
  auto project = [](const Eigen::Isometry3d& X, const Eigen::Vector3d& half, const Eigen::Vector3d& p) {
    return Eigen::Vector3d(X * (X.inverse() * p).cwiseMax(-half).cwiseMin(half));
  };
  int checked = 0;
  for (int c = 0; c < 40; ++c) {
    const Eigen::Vector3d sa(size(rng), size(rng), size(rng)), sb(size(rng), size(rng), size(rng));
    const Object a = make_object("a", Box{sa}, random_pose(rng, 0.4));
    const Object b = make_object("b", Box{sb}, random_pose(rng, 0.05));
    Eigen::Vector3d x = a.X_WO.translation(), y;
    for (int k = 0; k < 200000; ++k) {
      y = project(b.X_WO, sb / 2.0, x);
      x = project(a.X_WO, sa / 2.0, y);
    }
    y = project(b.X_WO, sb / 2.0, x);
    const double reference = (x - y).norm();
    if (reference < 0.005) continue;  // convergence is slow near contact
    ++checked;
    EXPECT_NEAR(held_distance(t, a, b), reference, 1e-7) << "case " << c;
  }
  EXPECT_GT(checked, 10);
}

TEST(TrueGeometryPairs, NeighboursAreSkippedAndEverythingElseIsChecked) {
  const RobotModel robot = make_aros(ArmSide::kRight);
  const TrueGeometry g(robot, Scene{});
  // Neighbours along the chain and parts of the hand: not checked.
  for (const auto& [a, b] : std::vector<std::pair<std::string, std::string>>{
           {"upper_arm", "forearm"}, {"forearm", "hand_body"}, {"hand_body", "palm"},
           {"hand_body", "f1_spread_link"}, {"palm", "f2_proximal"}, {"f1_distal", "f3_distal"}})
    EXPECT_LT(find_pair(g, a, b), 0) << a << " / " << b;
  // Arm links against the hand and each other, every part against the torso: checked.
  for (const auto& [a, b] : std::vector<std::pair<std::string, std::string>>{
           {"upper_arm", "hand_body"}, {"upper_arm", "palm"}, {"forearm", "palm"},
           {"forearm", "f1_distal"}, {"upper_arm", "f3_proximal"}, {"upper_arm", "torso"},
           {"palm", "torso"}, {"f2_distal", "torso"}})
    EXPECT_GE(find_pair(g, a, b), 0) << a << " / " << b;
  EXPECT_EQ(g.robot_part_count(), static_cast<int>(robot.shapes.capsules.size()) + 1);
  EXPECT_TRUE(g.is_hand_part(g.robot_part_count() - 1));  // the palm
  EXPECT_FALSE(g.is_hand_part(0));                         // the upper arm
}

TEST(TrueGeometryPairs, HomePostureIsClearOfTheTorsoAndItself) {
  const RobotModel robot = make_aros(ArmSide::kRight);
  TrueGeometry g(robot, Scene{});
  DistanceRecord worst;
  const double d = g.min_distance(robot.home, &worst);
  EXPECT_GT(d, 0.05) << worst.part << " / " << worst.other;
  EXPECT_TRUE(g.collision_free(robot.home, 0.05));
  EXPECT_FALSE(g.collision_free(robot.home, d + 1e-6));
}

TEST(TrueGeometryQueries, LowerBoundsNeverExceedTheDistanceAndQueriesAgree) {
  const RobotModel robot = make_aros(ArmSide::kRight);
  Scene scene;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(-0.55, 0.0, 0.85);
  scene.objects.push_back(make_object("table", Box{Eigen::Vector3d(0.9, 2.0, 0.1)}, X));
  X.translation() = Eigen::Vector3d(-0.4, 0.3, 1.0);
  scene.objects.push_back(make_object("can", Cylinder{0.04, 0.2}, X));
  X.translation() = Eigen::Vector3d(-0.3, 0.5, 1.2);
  scene.objects.push_back(make_object("ball", Sphere{0.05}, X));
  TrueGeometry g(robot, scene);
  std::mt19937 rng(test::property_seed(17));
  const double inf = std::numeric_limits<double>::infinity();
  for (int c = 0; c < test::property_cases(200); ++c) {
    const Eigen::VectorXd q = test::random_posture(robot, rng);
    g.set_posture(q);
    double smallest = inf;
    for (int i = 0; i < g.pair_count(); ++i) {
      const double exact = g.pair_distance(i);
      const double bound = g.pair_distance(i, -inf);  // always below: returns the bound
      EXPECT_LE(bound, exact + 1e-9) << g.pair(i).a_name << " / " << g.pair(i).b_name;
      if (g.pair_active(i) && !g.pair_is_grasp(i)) smallest = std::min(smallest, exact);
    }
    DistanceRecord worst;
    const double d = g.min_distance(q, &worst);
    EXPECT_DOUBLE_EQ(d, smallest);
    EXPECT_DOUBLE_EQ(worst.distance, d);
    EXPECT_EQ(g.collision_free(q, 0.0), d >= 0.0);
    EXPECT_EQ(g.collision_free(q, 0.03), d >= 0.03);
  }
}

// A pair measured at one posture is bounded at the next by how far its parts moved since: on a
// random walk of a URDF robot (meshes and primitives) with small steps and jumps, every answer
// is below the exact distance (measured by a second geometry without that history), and equal
// to it wherever it is not above the skip bound.
TEST(TrueGeometryQueries, BoundsFromAnEarlierMeasureNeverExceedTheDistance) {
  UrdfRobotOptions o;
  o.urdf = std::string(HUMP_SOURCE_DIR) + "/tests/io/data/urdf_minimal.urdf";
  o.srdf = std::string(HUMP_SOURCE_DIR) + "/tests/io/data/urdf_minimal.srdf";
  const RobotModel robot = read_urdf_robot(o);
  Scene scene;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.3, 0.2, 1.3);
  scene.objects.push_back(make_object("box", Box{Eigen::Vector3d(0.1, 0.3, 0.2)}, X));
  X.translation() = Eigen::Vector3d(-0.2, 0.3, 1.4);
  scene.objects.push_back(make_object("can", Cylinder{0.04, 0.2}, X));
  TrueGeometry walked(robot, scene), fresh(robot, scene);
  std::mt19937 rng(test::property_seed(23));
  std::uniform_real_distribution<double> step(-0.03, 0.03), skip(-0.05, 0.3), u(0.0, 1.0);
  Eigen::VectorXd q = test::random_posture(robot, rng);
  int bounded = 0;
  for (int c = 0; c < test::property_cases(2000); ++c) {
    if (u(rng) < 0.05) q = test::random_posture(robot, rng);  // a jump
    for (int j = 0; j < robot.arm_dof(); ++j)
      q[j] = std::clamp(q[j] + step(rng), robot.q_min[j], robot.q_max[j]);
    walked.set_posture(q);
    fresh.set_posture(q);
    for (int i = 0; i < walked.pair_count(); ++i) {
      const double exact = fresh.pair_distance(i);
      const double s = skip(rng);
      const double d = walked.pair_distance(i, s);
      ASSERT_LE(d, exact + 1e-9) << "case " << c << ", " << walked.pair(i).a_name << " / " << walked.pair(i).b_name;
      if (d <= s) ASSERT_NEAR(d, exact, 1e-12) << "case " << c;
      else bounded += d < exact - 1e-9 ? 1 : 0;
    }
  }
  EXPECT_GT(bounded, 0);  // the bounds were used
}

TEST(TrueGeometryHeld, ACarriedObjectMovesWithThePalmAndStaysWhereItIsReleased) {
  const RobotModel robot = make_aros(ArmSide::kRight);
  Scene scene;
  // A can right in the hand at home: overlapping the fingers.
  TrueGeometry probe(robot, scene);
  probe.set_posture(robot.home);
  const Eigen::Isometry3d X_WP = probe.kinematics_data().X_WF[probe.kinematics().palm_frame()];
  Eigen::Isometry3d X_PO = Eigen::Isometry3d::Identity();
  X_PO.translation() = Eigen::Vector3d(0.0, 0.0, 0.05);
  scene.objects.push_back(make_object("can", Cylinder{0.04, 0.15}, X_WP * X_PO));
  TrueGeometry g(robot, scene);
  const double free_before = g.min_distance(robot.home);
  EXPECT_LT(free_before, 0.0);  // an obstacle in the hand
  g.set_held("can", X_PO);
  EXPECT_EQ(g.held(), 0);
  const double free_held = g.min_distance(robot.home);
  EXPECT_GT(free_held, 0.0);  // the grasp pairs are not obstacles
  int grasp_pairs = 0;
  for (int i = 0; i < g.pair_count(); ++i) grasp_pairs += g.pair_is_grasp(i);
  EXPECT_EQ(grasp_pairs, 10);  // palm + 9 finger links

  // Move the arm: the can follows the palm.
  Eigen::VectorXd q = robot.home;
  q[0] += 0.3;
  q[3] -= 0.2;
  g.set_posture(q);
  const Eigen::Isometry3d X_WP2 = g.kinematics_data().X_WF[g.kinematics().palm_frame()];
  EXPECT_TRUE(g.object_pose(0).isApprox(X_WP2 * X_PO, 1e-12));
  // Release: it stays there when the arm moves back.
  g.clear_held();
  g.set_posture(robot.home);
  EXPECT_TRUE(g.object_pose(0).isApprox(X_WP2 * X_PO, 1e-12));
  EXPECT_EQ(g.held(), -1);
  EXPECT_THROW(g.set_held("nothing", X_PO), std::invalid_argument);
}

}  // namespace
}  // namespace hump
