// The random scenario generator (hump/gen/random_scenario.hpp) and `hump random`: same seed,
// same bytes; the files read back; what a scenario promises (1–6 objects on the table, none
// overlapping another or the table, a graspable object in the arm's reach, a free place,
// pick → place → home on the arm asked for), checked with the scene's exact distances.
#include "../support/cli_run.hpp"
#include "hump/gen/random_scenario.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

#include "hump/io/input_error.hpp"
#include "hump/io/scenario_file.hpp"
#include "hump/plan/hand_posture.hpp"
#include "hump/plan/planner.hpp"
#include "hump/plan/target_posture.hpp"
#include "hump/robot/kinematics.hpp"
#include "hump/scene/clearance.hpp"

namespace hump {
namespace {

namespace fs = std::filesystem;

const std::string kRobotFile = std::string(HUMP_SOURCE_DIR) + "/robots/aros.yaml";

RandomScenarioOptions options(ArmSide arm) {
  RandomScenarioOptions o;
  o.arm = arm;
  o.robot_file = kRobotFile;
  return o;
}

using test::CliRun;
using test::run_cli;

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("hump_stress_test_" + name);
  fs::remove_all(dir);
  return dir;
}

double table_top(const Object& table) {
  return table.X_WO.translation().z() + std::get<Box>(table.shape).size.z() / 2;
}

// Height of an upright shape (box or cylinder).
double height(const Shape& shape) {
  if (const Box* b = std::get_if<Box>(&shape)) return b->size.z();
  return std::get<Cylinder>(shape).height;
}

// Points on the boundary of an upright object's footprint at height z (world), for overlap
// tests with the exact signed distance of the other object.
std::vector<Eigen::Vector3d> footprint_ring(const Object& o, double z) {
  std::vector<Eigen::Vector3d> ring;
  const Eigen::Vector3d c = o.X_WO.translation();
  if (const Box* b = std::get_if<Box>(&o.shape)) {
    for (int k = 0; k < 200; ++k) {
      const double s = -0.5 + (k % 50) / 50.0;
      const Eigen::Vector2d uv = k < 50    ? Eigen::Vector2d(s, -0.5)
                                 : k < 100 ? Eigen::Vector2d(0.5, s)
                                 : k < 150 ? Eigen::Vector2d(-s, 0.5)
                                           : Eigen::Vector2d(-0.5, -s);
      Eigen::Vector3d p_O(uv.x() * b->size.x(), uv.y() * b->size.y(), 0.0);
      Eigen::Vector3d p_W = o.X_WO * p_O;
      p_W.z() = z;
      ring.push_back(p_W);
    }
  } else {
    const double r = std::get<Cylinder>(o.shape).radius;
    for (int k = 0; k < 200; ++k) {
      const double a = 2 * std::numbers::pi * k / 200;
      ring.emplace_back(c.x() + r * std::cos(a), c.y() + r * std::sin(a), z);
    }
  }
  return ring;
}

TEST(RandomScenario, SameSeedSameTextOtherSeedOtherText) {
  const RandomScenario a = make_random_scenario(42, options(ArmSide::kRight));
  const RandomScenario b = make_random_scenario(42, options(ArmSide::kRight));
  const RandomScenario c = make_random_scenario(43, options(ArmSide::kRight));
  EXPECT_EQ(a.yaml, b.yaml);
  EXPECT_EQ(a.attempts, b.attempts);
  EXPECT_NE(a.yaml, c.yaml);
  EXPECT_NE(a.yaml.find("seed 42,"), std::string::npos);
}

TEST(RandomScenario, SeedsOfARunAreDistinctAndDifferAcrossRuns) {
  std::set<std::uint64_t> seen;
  for (std::uint64_t run = 0; run < 10; ++run)
    for (std::uint64_t i = 0; i < 1000; ++i) seen.insert(scenario_seed(run, i));
  EXPECT_EQ(seen.size(), 10000u);
}

TEST(RandomScenario, BadOptionsAreRejected) {
  RandomScenarioOptions o = options(ArmSide::kRight);
  o.max_objects = 7;
  EXPECT_THROW(make_random_scenario(1, o), std::invalid_argument);
  o = options(ArmSide::kRight);
  o.min_objects = 3;
  o.max_objects = 2;
  EXPECT_THROW(make_random_scenario(1, o), std::invalid_argument);
  o = options(ArmSide::kRight);
  o.robot_file = "no/such/robot.yaml";
  EXPECT_THROW(make_random_scenario(1, o), InputError);
}

// What every scenario promises, on both arms.
TEST(RandomScenario, ScenesHoldWhatTheDocsPromise) {
  const int cases = 24;
  for (int i = 0; i < cases; ++i) {
    const ArmSide arm = i % 2 == 0 ? ArmSide::kRight : ArmSide::kLeft;
    const RandomScenario s = make_random_scenario(scenario_seed(9, i), options(arm));
    const Problem& p = s.problem;
    SCOPED_TRACE("scenario " + std::to_string(i) + " seed " + std::to_string(s.seed));
    EXPECT_GE(s.attempts, 1);

    // The arm asked for: its shoulder on that side of the torso.
    const Kinematics kin(p.robot);
    KinematicsData d = kin.make_data();
    kin.forward(p.robot.home, d);
    const Eigen::Vector3d shoulder = kin.point(d, kShoulder);
    EXPECT_EQ(shoulder.y() > 0, arm == ArmSide::kRight);

    // A table (the only support) and 1–6 objects standing on it, inside its top.
    ASSERT_GE(p.scene.objects.size(), 2u);
    ASSERT_LE(p.scene.objects.size(), 7u);
    const Object& table = p.scene.objects[0];
    EXPECT_TRUE(table.support);
    const double top = table_top(table);
    for (std::size_t k = 1; k < p.scene.objects.size(); ++k) {
      const Object& o = p.scene.objects[k];
      EXPECT_FALSE(o.support);
      const double bottom = o.X_WO.translation().z() - height(o.shape) / 2;
      EXPECT_NEAR(bottom - top, 0.002, 1e-4) << o.name;  // resting 2 mm above the top
      for (const Eigen::Vector3d& q : footprint_ring(o, top + 0.001))
        EXPECT_LT(
            signed_distance(table.shape, table.X_WO, q - Eigen::Vector3d(0, 0, 0.002)).distance,
            0.0)
            << o.name << " overhangs the table";
    }
    // No two objects overlap: every footprint boundary point of each is outside the other.
    for (std::size_t a = 1; a < p.scene.objects.size(); ++a)
      for (std::size_t b = 1; b < p.scene.objects.size(); ++b) {
        if (a == b) continue;
        const Object& A = p.scene.objects[a];
        const Object& B = p.scene.objects[b];
        const double z = top + 0.003;  // every object spans this height
        for (const Eigen::Vector3d& q : footprint_ring(A, z))
          ASSERT_GT(signed_distance(B, q).distance, 0.0) << A.name << " overlaps " << B.name;
      }

    // The task: pick the first object with a side grasp, place it, move home.
    ASSERT_EQ(p.task.size(), 3u);
    EXPECT_EQ(p.task[0].type, MovementType::kPick);
    EXPECT_EQ(p.task[1].type, MovementType::kPlace);
    EXPECT_EQ(p.task[2].type, MovementType::kMove);
    ASSERT_TRUE(p.task[2].posture.has_value());
    EXPECT_TRUE(p.task[2].posture->isApprox(p.robot.home));
    const Object& picked = *p.scene.find_object(p.task[0].object);
    const GraspSpec& grasp = *p.find_grasp(picked.name);
    ASSERT_TRUE(grasp.width.has_value());
    EXPECT_GE(*grasp.width, 0.045);
    EXPECT_LE(*grasp.width, 0.100);
    // Across the fingers the object is exactly the width the grasp states.
    EXPECT_NEAR(grasp_width(picked, GraspSpec{grasp.X_OG, std::nullopt}), *grasp.width, 1e-4);
    const Eigen::Isometry3d X_WG = picked.X_WO * grasp.X_OG;
    // x_G up for the right hand, down for the left (the mirrored palm frame).
    EXPECT_NEAR(X_WG.linear().col(0).z(), arm == ArmSide::kRight ? 1.0 : -1.0, 1e-6);
    // The pick's retreat lifts, the place's approach lowers.
    const Eigen::Vector3d lift = X_WG.linear() * p.task[0].retreat->direction_T;
    EXPECT_NEAR(lift.z(), 1.0, 1e-6);
    const Eigen::Vector3d lower =
        p.scene.find_target(p.task[1].target)->X_WT.linear() * p.task[1].approach->direction_T;
    EXPECT_NEAR(lower.z(), -1.0, 1e-6);
    EXPECT_NEAR(X_WG.linear().col(2).z(), 0.0, 1e-6) << "z_G is horizontal";

    // Both ends of the pick and place within the arm's reach of the shoulder.
    const PowerGrasp pg = plan_power_grasp(p.robot, *grasp.width, p.settings);
    const Eigen::Isometry3d X_WT = p.scene.find_target(p.task[1].target)->X_WT;
    for (const Eigen::Isometry3d& X : {X_WG, X_WT})
      EXPECT_LT((palm_pose_for_target(X, pg.palm_distance).translation() - shoulder).norm(),
                arm_reach(p.robot));

    // The place is free: the object there would overlap no other object, and it is moved.
    Object placed = picked;
    placed.X_WO = X_WT * grasp.X_OG.inverse();
    EXPECT_NEAR(placed.X_WO.linear().col(2).z(), 1.0, 1e-6) << "placed upright";
    const double moved = (placed.X_WO.translation() - picked.X_WO.translation()).head<2>().norm();
    EXPECT_GE(moved, 0.10 - 1e-4);
    EXPECT_LE(moved, 0.45 + 1e-4);
    for (std::size_t k = 1; k < p.scene.objects.size(); ++k) {
      const Object& o = p.scene.objects[k];
      if (o.name == picked.name) continue;
      for (const Eigen::Vector3d& q : footprint_ring(placed, top + 0.003))
        ASSERT_GT(signed_distance(o, q).distance, 0.0) << "the place overlaps " << o.name;
    }
  }
}

// Regression (hump random --seed 4242, scenario 153): home was certified 1.1 mm clear of the
// object where the place would put it exactly; the planner's place, within its target
// tolerances, put it 3.8 mm away, and the move home had to end 2.8 mm into it. The home screen
// allows for the tolerances now: the move home plans.
TEST(RandomScenario, HomeIsClearOfTheObjectWhereverThePlannerPlacesIt) {
  RandomScenario s = make_random_scenario(scenario_seed(4242, 153), options(ArmSide::kLeft));
  const Plan plan = plan_task(s.problem);
  ASSERT_EQ(plan.movements.size(), 3u);
  for (const MovementResult& m : plan.movements)
    EXPECT_TRUE(m.ok()) << m.name << ": " << m.failure_phase << ": " << m.failure_reason;
}

TEST(RandomCli, WritesFilesThatReadBackTheSameOnEveryRun) {
  const fs::path dir = fresh_dir("random_cli");
  const std::string args = "random --seed 5 --count 3 --arm both --robot " + kRobotFile +
                           " --out " + dir.string() + " -q";
  const CliRun r = run_cli(args);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::vector<std::string> first;
  for (int i = 0; i < 3; ++i) {
    const fs::path file = dir / ("random_5_" + std::to_string(i) + ".yaml");
    ASSERT_TRUE(fs::is_regular_file(file)) << file;
    const Problem p = read_scenario_file(file.string());
    // Scenario i is scenario_seed(5, i), even i on the right arm.
    RandomScenarioOptions o = options(i % 2 == 0 ? ArmSide::kRight : ArmSide::kLeft);
    o.robot_file = fs::relative(kRobotFile, dir).string();
    o.base_dir = dir.string();
    EXPECT_EQ(read_text(file), make_random_scenario(scenario_seed(5, i), o).yaml);
    first.push_back(read_text(file));
  }
  ASSERT_EQ(run_cli(args).exit_code, 0);
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(read_text(dir / ("random_5_" + std::to_string(i) + ".yaml")), first[i]);
  // Nothing but the three scenarios (no temporary files).
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 3);
}

TEST(RandomCli, BadArgumentsExitWith2AndWriteNothing) {
  const fs::path dir = fresh_dir("random_bad");
  CliRun r = run_cli("random --seed 1 --count 2 --arm middle --out " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  r = run_cli("random --seed 1 --count 0 --out " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  r = run_cli("random --seed 1 --robot no/such.yaml --out " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("--robot: found no robot file \"no/such.yaml\""), std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(dir));
}

}  // namespace
}  // namespace hump
