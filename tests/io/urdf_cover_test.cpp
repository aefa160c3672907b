// Sphere covers are conservative: every point of a shape (a mesh's surface; a primitive's
// surface and interior) lies inside some sphere of its link, and the budget holds. Random
// shapes and the collision shapes of the small test robot and the MotionBenchMaker robots.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <numbers>
#include <optional>
#include <random>

#include "../support/property_env.hpp"
#include "hump/io/urdf_robot.hpp"
#include "hump/robot/kinematics.hpp"
#include "hump/robot/sphere_cover.hpp"

namespace hump {
namespace {

namespace fs = std::filesystem;
constexpr double kTol = 1e-9;

std::string mbm_dir() {
  if (const char* env = std::getenv("HUMP_MBM_DIR"); env != nullptr && *env != '\0') return env;
  return std::string(HUMP_SOURCE_DIR) + "/../shared/benchmarks/mbm";
}

// How far p is outside the union of the spheres (≤ 0: inside).
double outside(const std::vector<CoverSphere>& spheres, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const CoverSphere& s : spheres) best = std::min(best, (p - s.center).norm() - s.radius);
  return best;
}

// Random points on every triangle (barycentric), its corners and edge midpoints.
template <class Check>
void sample_triangles(const std::vector<Eigen::Vector3d>& v, const std::vector<Eigen::Vector3i>& t,
                      int per_triangle, std::mt19937& rng, Check check) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const Eigen::Vector3i& tri : t) {
    const Eigen::Vector3d& a = v[static_cast<std::size_t>(tri[0])];
    const Eigen::Vector3d& b = v[static_cast<std::size_t>(tri[1])];
    const Eigen::Vector3d& c = v[static_cast<std::size_t>(tri[2])];
    for (const Eigen::Vector3d& p : {a, b, c, Eigen::Vector3d(0.5 * (a + b)),
                                     Eigen::Vector3d(0.5 * (b + c)), Eigen::Vector3d(0.5 * (c + a))})
      check(p);
    for (int k = 0; k < per_triangle; ++k) {
      double r1 = u(rng), r2 = u(rng);
      if (r1 + r2 > 1.0) r1 = 1.0 - r1, r2 = 1.0 - r2;
      check(Eigen::Vector3d(a + r1 * (b - a) + r2 * (c - a)));
    }
  }
}

// Points of a primitive in its frame G: interior and surface.
Eigen::Vector3d primitive_point(const LinkGeometry& g, std::mt19937& rng, bool surface) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Vector3d& s = g.size;
  switch (g.kind) {
    case LinkGeometry::Kind::kBox: {
      Eigen::Vector3d p(u(rng), u(rng), u(rng));
      if (surface) p[std::uniform_int_distribution<int>(0, 2)(rng)] = u(rng) < 0 ? -1 : 1;
      return 0.5 * p.cwiseProduct(s);
    }
    case LinkGeometry::Kind::kCylinder: {
      const double phi = std::numbers::pi * u(rng);
      double r = s.x() * std::sqrt(0.5 * (u(rng) + 1.0));
      double z = 0.5 * s.y() * u(rng);
      if (surface) {
        if (u(rng) < 0) r = s.x();
        else z = u(rng) < 0 ? -0.5 * s.y() : 0.5 * s.y();
      }
      return {r * std::cos(phi), r * std::sin(phi), z};
    }
    case LinkGeometry::Kind::kSphere: {
      Eigen::Vector3d d(u(rng), u(rng), u(rng));
      d.normalize();
      return d * s.x() * (surface ? 1.0 : std::cbrt(0.5 * (u(rng) + 1.0)));
    }
    case LinkGeometry::Kind::kMesh:
      break;
  }
  return Eigen::Vector3d::Zero();
}

// The URDF and SRDF of a MotionBenchMaker robot, or nothing (the test skips) without the data.
std::optional<UrdfRobotOptions> mbm_urdf(const std::string& robot) {
  UrdfRobotOptions o;
  o.urdf = mbm_dir() + "/" + robot + "/" + robot + ".urdf";
  o.srdf = mbm_dir() + "/" + robot + "/" + robot + ".srdf";
  if (!fs::is_regular_file(o.urdf)) return std::nullopt;
  return o;
}
#define MBM_URDF_OR_SKIP(o, robot)                                                              \
  const std::optional<UrdfRobotOptions> found_##o = mbm_urdf(robot);                           \
  if (!found_##o)                                                                              \
    GTEST_SKIP() << "no MotionBenchMaker " << robot << " in " << mbm_dir()                     \
                 << " (set HUMP_MBM_DIR; the files are VAMP's repository, resources/" << robot \
                 << "/)";                                                                      \
  UrdfRobotOptions o = *found_##o

// Every shape of the robot inside its link's spheres; at most `budget` spheres per link.
void check_robot_cover(const RobotModel& m, int budget, int per_triangle, unsigned seed) {
  std::map<std::string, std::vector<CoverSphere>> by_link;
  for (const LinkSphere& s : m.shapes.spheres) by_link[s.link].push_back({s.center_F, s.radius});
  for (const auto& [link, spheres] : by_link)
    EXPECT_LE(static_cast<int>(spheres.size()), budget) << link;
  std::mt19937 rng(seed);
  long points = 0;
  for (const LinkGeometry& g : m.shapes.geometry) {
    const std::vector<CoverSphere>& spheres = by_link[g.link];
    ASSERT_FALSE(spheres.empty()) << g.link;
    double worst = -std::numeric_limits<double>::infinity();
    auto check = [&](const Eigen::Vector3d& p_F) {
      worst = std::max(worst, outside(spheres, p_F));
      ++points;
    };
    if (g.kind == LinkGeometry::Kind::kMesh) {
      std::vector<Eigen::Vector3d> v;
      for (const Eigen::Vector3d& p : g.mesh.vertices) v.push_back(g.X_FG * p);
      sample_triangles(v, g.mesh.triangles, per_triangle, rng, check);
    } else {
      for (int k = 0; k < 20000; ++k) check(g.X_FG * primitive_point(g, rng, k % 2 == 0));
    }
    EXPECT_LE(worst, kTol) << g.link << " (" << g.mesh.file << ")";
  }
  EXPECT_GT(points, 0);
}

TEST(SphereCover, RandomBoxesAndCylindersAreCovered) {
  std::mt19937 rng(hump::test::property_seed());
  std::uniform_real_distribution<double> len(0.001, 0.5);
  const int cases = hump::test::property_cases(200);
  for (int c = 0; c < cases; ++c) {
    const int budget = std::uniform_int_distribution<int>(1, 40)(rng);
    LinkGeometry box;
    box.kind = LinkGeometry::Kind::kBox;
    box.size = {len(rng), len(rng), len(rng)};
    LinkGeometry cyl;
    cyl.kind = LinkGeometry::Kind::kCylinder;
    cyl.size = {len(rng), len(rng), 0.0};
    for (const LinkGeometry& g : {box, cyl}) {
      const std::vector<CoverSphere> cover = cover_geometry(g, budget);
      ASSERT_LE(static_cast<int>(cover.size()), budget);
      ASSERT_FALSE(cover.empty());
      for (int k = 0; k < 400; ++k)
        ASSERT_LE(outside(cover, primitive_point(g, rng, k % 2 == 0)), kTol)
            << "case " << c << " budget " << budget;
    }
  }
}

TEST(SphereCover, RandomTriangleSoupsAreCovered) {
  std::mt19937 rng(hump::test::property_seed() + 1);
  std::normal_distribution<double> n(0.0, 0.1);
  const int cases = hump::test::property_cases(100);
  for (int c = 0; c < cases; ++c) {
    const int budget = std::uniform_int_distribution<int>(1, 40)(rng);
    const int count = std::uniform_int_distribution<int>(1, 60)(rng);
    std::vector<Eigen::Vector3d> v;
    std::vector<Eigen::Vector3i> t;
    for (int k = 0; k < count; ++k) {
      for (int j = 0; j < 3; ++j) v.emplace_back(n(rng), n(rng), n(rng));
      t.emplace_back(3 * k, 3 * k + 1, 3 * k + 2);
    }
    const std::vector<CoverSphere> cover = cover_triangles(v, t, budget);
    ASSERT_LE(static_cast<int>(cover.size()), budget);
    double worst = -1.0;
    sample_triangles(v, t, 50, rng, [&](const Eigen::Vector3d& p) { worst = std::max(worst, outside(cover, p)); });
    ASSERT_LE(worst, kTol) << "case " << c << " budget " << budget;
  }
}

TEST(SphereCover, BudgetIsSharedAndHeld) {
  LinkGeometry a, b, s;
  a.kind = LinkGeometry::Kind::kBox;
  a.size = {0.4, 0.1, 0.1};
  b.kind = LinkGeometry::Kind::kBox;
  b.size = {0.1, 0.1, 0.1};
  s.kind = LinkGeometry::Kind::kSphere;
  s.size = {0.05, 0, 0};
  for (int budget = 3; budget <= 40; ++budget)
    EXPECT_LE(static_cast<int>(cover_shapes({&a, &b, &s}, budget).size()), budget);
  EXPECT_THROW(cover_shapes({&a, &b, &s}, 2), std::invalid_argument);
  EXPECT_EQ(cover_geometry(s, 10).size(), 1u);
}

TEST(SphereCover, MinimalRobotIsCovered) {
  UrdfRobotOptions o;
  o.urdf = std::string(HUMP_SOURCE_DIR) + "/tests/io/data/urdf_minimal.urdf";
  o.srdf = std::string(HUMP_SOURCE_DIR) + "/tests/io/data/urdf_minimal.srdf";
  for (int budget : {1, 2, 5, 32}) {
    o.sphere_budget = budget;
    check_robot_cover(read_urdf_robot(o), budget, 2000, 3);
  }
}

void check_mbm(const std::string& robot) {
  MBM_URDF_OR_SKIP(o, robot);
  for (int budget : {8, 32}) {
    o.sphere_budget = budget;
    const RobotModel m = read_urdf_robot(o);
    double mean = 0.0;
    for (const LinkSphere& s : m.shapes.spheres) mean += s.radius;
    mean /= static_cast<double>(m.shapes.spheres.size());
    std::cout << robot << " cover, budget " << budget << ": " << m.shapes.spheres.size()
              << " spheres, mean radius " << mean * 1000 << " mm\n";
    check_robot_cover(m, budget, hump::test::property_cases(40), 5);
  }
}

// Approximate spheres grown to hold the shapes: random spheres around random triangle soups and
// boxes; every sampled point inside, and no sphere grown more than it must (shrunk by 0.1 mm,
// some corner of the link's surface is outside every sphere).
TEST(SphereGrowth, GrownSpheresHoldTheShapesAndNoMore) {
  std::mt19937 rng(hump::test::property_seed() + 2);
  std::normal_distribution<double> n(0.0, 0.05);
  const int cases = hump::test::property_cases(100);
  for (int c = 0; c < cases; ++c) {
    RobotModel robot;
    LinkShapes& shapes = robot.shapes;
    LinkGeometry mesh;
    mesh.link = "a";
    mesh.kind = LinkGeometry::Kind::kMesh;
    const int count = std::uniform_int_distribution<int>(1, 30)(rng);
    for (int k = 0; k < count; ++k) {
      for (int j = 0; j < 3; ++j) mesh.mesh.vertices.emplace_back(n(rng), n(rng), n(rng));
      mesh.mesh.triangles.emplace_back(3 * k, 3 * k + 1, 3 * k + 2);
    }
    LinkGeometry box;
    box.link = "a";
    box.kind = LinkGeometry::Kind::kBox;
    box.size = {0.02 + std::abs(n(rng)), 0.02 + std::abs(n(rng)), 0.02 + std::abs(n(rng))};
    box.X_FG.translation() = Eigen::Vector3d(n(rng), n(rng), n(rng));
    shapes.geometry = {mesh, box};
    const int spheres = std::uniform_int_distribution<int>(1, 6)(rng);
    for (int k = 0; k < spheres; ++k)
      shapes.spheres.push_back({"a", 0, Eigen::Vector3d(n(rng), n(rng), n(rng)), 0.01 + std::abs(n(rng))});
    const std::vector<LinkSphere> before = shapes.spheres;
    const std::vector<SphereGrowth> growth = grow_spheres_to_cover(robot, 0.01);
    ASSERT_EQ(growth.size(), 1u);
    std::vector<CoverSphere> grown;
    for (const LinkSphere& s : shapes.spheres) grown.push_back({s.center_F, s.radius});
    double worst = -1.0;
    const auto check = [&](const Eigen::Vector3d& p) { worst = std::max(worst, outside(grown, p)); };
    sample_triangles(mesh.mesh.vertices, mesh.mesh.triangles, 30, rng, check);
    for (int k = 0; k < 2000; ++k) check(box.X_FG * primitive_point(box, rng, true));
    ASSERT_LE(worst, kTol) << "case " << c;
    // No more than needed: no sphere grows more than the deepest point outside the original
    // spheres (sampled, so 1 mm of allowance) plus one piece's edge; and the grown spheres all
    // shrunk by 2 mm leave some point out.
    std::vector<CoverSphere> original, shrunk;
    for (const LinkSphere& s : before) original.push_back({s.center_F, s.radius});
    for (const CoverSphere& g : grown) shrunk.push_back({g.center, g.radius - 2e-3});
    double deepest = 0.0, out = -1.0;
    const auto probe = [&](const Eigen::Vector3d& p) {
      deepest = std::max(deepest, outside(original, p));
      out = std::max(out, outside(shrunk, p));
    };
    sample_triangles(mesh.mesh.vertices, mesh.mesh.triangles, 100, rng, probe);
    for (int k = 0; k < 20000; ++k) probe(box.X_FG * primitive_point(box, rng, true));
    for (std::size_t i = 0; i < grown.size(); ++i) {
      ASSERT_GE(grown[i].radius, before[i].radius) << "case " << c;
      EXPECT_LE(grown[i].radius - before[i].radius, deepest + 0.01 + 1e-3) << "case " << c << " sphere " << i;
    }
    if (deepest > 2e-3) EXPECT_GT(out, 0.0) << "case " << c << ": shrunk by 2 mm, still a cover";
  }
}

TEST(SphereGrowth, ALinkWithoutSpheresGetsACover) {
  RobotModel robot;
  LinkShapes& shapes = robot.shapes;
  LinkGeometry box;
  box.link = "b";
  box.kind = LinkGeometry::Kind::kBox;
  box.size = {0.1, 0.2, 0.3};
  shapes.geometry = {box};
  const std::vector<SphereGrowth> growth = grow_spheres_to_cover(robot, 0.01, 5);
  ASSERT_EQ(growth.size(), 1u);
  EXPECT_TRUE(growth[0].covered);
  EXPECT_EQ(growth[0].spheres, static_cast<int>(shapes.spheres.size()));
  EXPECT_LE(shapes.spheres.size(), 5u);
  EXPECT_THROW(grow_spheres_to_cover(robot, 0.0), std::invalid_argument);
}

// The spherized URDFs' spheres leave parts of the meshes outside; grown, they hold them all.
void check_mbm_grown(const std::string& robot) {
  MBM_URDF_OR_SKIP(o, robot);
  o.grow_spheres = false;
  const RobotModel raw = read_urdf_robot_spherized(o, mbm_dir() + "/" + robot + "/" + robot + "_spherized.urdf");
  RobotModel grown = raw;
  const std::vector<SphereGrowth> growth = grow_spheres_to_cover(grown);
  double largest = 0.0;
  for (const SphereGrowth& g : growth) {
    std::cout << robot << " " << g.link << ": " << g.spheres << " spheres, grew up to "
              << g.largest * 1000 << " mm" << (g.covered ? " (covered: it had none)" : "") << "\n";
    largest = std::max(largest, g.largest);
  }
  EXPECT_GT(largest, 0.0) << "the spherized spheres already hold every mesh";
  // At random postures, every sampled point of every link's surface lies in some sphere of
  // the robot (a neighbour's sphere on a joint axis holds a joint's housing at every angle).
  const Kinematics kin(grown);
  KinematicsData data = kin.make_data();
  std::mt19937 rng(hump::test::property_seed() + 7);
  const int postures = hump::test::property_cases(10);
  for (int k = 0; k < postures; ++k) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(grown.dof());
    for (int j = 0; j < grown.arm_dof(); ++j)
      q[j] = std::uniform_real_distribution<double>(grown.q_min[j], grown.q_max[j])(rng);
    kin.forward(q, data);
    std::vector<CoverSphere> world;
    for (const LinkSphere& s : grown.shapes.spheres)
      world.push_back({data.X_WF[static_cast<std::size_t>(s.frame)] * s.center_F, s.radius});
    for (const LinkGeometry& g : grown.shapes.geometry) {
      const Eigen::Isometry3d& X_WF = data.X_WF[static_cast<std::size_t>(g.frame)];
      std::vector<Eigen::Vector3d> v;
      for (const Eigen::Vector3d& p : g.mesh.vertices) v.push_back(X_WF * (g.X_FG * p));
      double worst = -1.0;
      sample_triangles(v, g.mesh.triangles, 2, rng,
                       [&](const Eigen::Vector3d& p) { worst = std::max(worst, outside(world, p)); });
      ASSERT_LE(worst, kTol) << g.link << " at posture " << k;
    }
  }
  o.grow_spheres = true;
  const RobotModel read = read_urdf_robot_spherized(o, mbm_dir() + "/" + robot + "/" + robot + "_spherized.urdf");
  ASSERT_EQ(read.shapes.spheres.size(), grown.shapes.spheres.size());
  for (std::size_t i = 0; i < read.shapes.spheres.size(); ++i)
    EXPECT_EQ(read.shapes.spheres[i].radius, grown.shapes.spheres[i].radius) << i;
}

TEST(SphereGrowth, PandaSpherizedSpheresGrownHoldTheMeshes) { check_mbm_grown("panda"); }
TEST(SphereGrowth, Ur5SpherizedSpheresGrownHoldTheMeshes) { check_mbm_grown("ur5"); }

TEST(SphereCover, PandaMeshesAreCovered) { check_mbm("panda"); }
TEST(SphereCover, Ur5MeshesAreCovered) { check_mbm("ur5"); }

}  // namespace
}  // namespace hump
