// The baselines of whole tasks: every phase of a pick and a place, planned in the scene state
// the earlier movements leave, with the contacts a grasp and a place intend, and the check
// that judges them (check_baseline_result). The poses expected here come from hump's own
// public functions (plan/target_posture.hpp, plan/hand_posture.hpp), not from the baselines.
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "../support/example_problem.hpp"
#include "hump/baselines/baselines.hpp"
#include "hump/io/scenario_file.hpp"
#include "hump/plan/hand_posture.hpp"
#include "hump/plan/target_posture.hpp"
#include "hump/robot/kinematics.hpp"

namespace hump {
namespace {

using test::load_example;
using test::palm_pose;

BaselineOptions quick(std::optional<Eigen::VectorXd> start = std::nullopt) {
  BaselineOptions o;
  o.seed = 42;
  o.time_limit = 2.0;
  o.start = std::move(start);
  return o;
}

void expect_clean(const BaselineCheck& c, const std::string& what) {
  for (const std::string& v : c.violations) ADD_FAILURE() << what << ": " << v;
  EXPECT_GT(c.samples, 1000) << what;
}

const BaselineContact* contact(const BaselineCheck& c, const std::string& reason) {
  for (const BaselineContact& b : c.contacts)
    if (b.reason == reason) return &b;
  return nullptr;
}

Eigen::Isometry3d pose_at_end(const BaselineCheck& c, const std::string& object) {
  for (const auto& [name, X] : c.object_poses_at_end)
    if (name == object) return X;
  ADD_FAILURE() << "no object " << object << " in the check";
  return Eigen::Isometry3d::Identity();
}

bool has(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

TEST(BaselineTask, DrinkPickPlansEveryPhaseAndLiftsTheBottle) {
  const Problem p = load_example("drink_pick.yaml");
  const BaselineResult r = plan_baseline(p, 0, BaselinePlanner::kRrtConnect, quick());
  ASSERT_TRUE(r.ok) << r.failure;
  ASSERT_EQ(r.phases.size(), 3u);
  // hump's poses and hands for the pick (the planner's and verify's public functions).
  const Object& bottle = *p.scene.find_object("juice_bottle");
  const GraspSpec& gs = *p.find_grasp("juice_bottle");
  const PowerGrasp g = plan_power_grasp(p.robot, grasp_width(bottle, gs), p.settings);
  const Eigen::Isometry3d X_WT = bottle.X_WO * gs.X_OG;
  const MovementSpec& spec = p.task[0];
  const double d = g.palm_distance;
  const Eigen::Isometry3d expected[3] = {
      palm_pose_for_target(approach_start_pose(X_WT, *spec.approach), d),
      palm_pose_for_target(X_WT, d), palm_pose_for_target(retreat_end_pose(X_WT, *spec.retreat), d)};
  const Eigen::VectorXd hands[3] = {g.preshape, g.grasp, g.held()};
  const char* names[3] = {"transport", "approach", "retreat"};
  for (int j = 0; j < 3; ++j) {
    const BaselinePhase& ph = r.phases[static_cast<size_t>(j)];
    EXPECT_EQ(ph.name, names[j]);
    const Eigen::Isometry3d X = palm_pose(p.robot, ph.goal);
    EXPECT_LE((X.translation() - expected[j].translation()).norm(), p.settings.position_tolerance) << ph.name;
    EXPECT_EQ(ph.goal.tail(4), hands[j]) << ph.name;
  }
  // The grasp is polished onto hump's grasp pose (the object moves with the hand exactly so).
  EXPECT_LT((palm_pose(p.robot, r.phases[1].goal).translation() - expected[1].translation()).norm(), 1e-6);
  EXPECT_TRUE(has(r.phases[1].contacts, "grasp juice_bottle"));
  EXPECT_TRUE(has(r.phases[2].contacts, "lift-off juice_bottle"));
  EXPECT_TRUE(r.phases[0].contacts.empty());
  // The hand closes at the grasp: the approach's arm motion ends pre-shaped at the grasp arm
  // posture, then only the fingers move.
  Eigen::VectorXd q(p.robot.dof()), qd(p.robot.dof()), qdd(p.robot.dof());
  const Eigen::MatrixXd& w = r.path->waypoints();
  bool closing = false;
  for (Eigen::Index k = 1; k < w.cols(); ++k)
    closing = closing || (w.col(k - 1).head(7) == r.phases[1].goal.head(7) &&
                          w.col(k - 1).tail(4) == g.preshape && w.col(k) == r.phases[1].goal);
  EXPECT_TRUE(closing);

  const BaselineCheck c = check_baseline_result(p, 0, r);
  expect_clean(c, "drink pick");
  EXPECT_EQ(c.held_at_end, "juice_bottle");
  // The bottle went up with the hand: 100 mm along x_G, the world's up.
  const Eigen::Vector3d lift = X_WT.linear() * spec.retreat->direction_T * spec.retreat->distance;
  EXPECT_GT(lift.z(), 0.099);
  EXPECT_LT((pose_at_end(c, "juice_bottle").translation() - (bottle.X_WO.translation() + lift)).norm(), 2e-3);
  // The lift-off starts closer to the table than the validity margin: only its allowance lets
  // the retreat begin; it never got deeper than that.
  const BaselineContact* off = contact(c, "lift-off");
  ASSERT_NE(off, nullptr);
  EXPECT_LT(off->reference, BaselineOptions{}.validity_margin);
  EXPECT_EQ(off->other, "table");
  EXPECT_EQ(off->excess, 0.0);
  ASSERT_NE(contact(c, "grasp"), nullptr);
  ASSERT_NE(contact(c, "held"), nullptr);
  // The cost is the sum of the phases'.
  double ik = 0, plan = 0, simp = 0;
  for (const BaselinePhase& ph : r.phases) ik += ph.ik_ms, plan += ph.planning_ms, simp += ph.simplification_ms;
  EXPECT_NEAR(r.ik_ms, ik, 1e-9);
  EXPECT_NEAR(r.planning_ms, plan, 1e-9);
  EXPECT_NEAR(r.simplification_ms, simp, 1e-9);
  EXPECT_DOUBLE_EQ(r.total_ms(), r.ik_ms + r.planning_ms + r.simplification_ms + r.timing_ms);
  EXPECT_GT(r.planning_ms, 0.0);
}

TEST(BaselineTask, PickPlaceMoveChainsTheMovementsAndPutsTheBottleOnItsTarget) {
  const Problem p = load_example("pick_place_move.yaml");
  const Object& bottle = *p.scene.find_object("bottle");
  const Eigen::Isometry3d X_OG = p.find_grasp("bottle")->X_OG;
  const Eigen::Isometry3d X_WT1 = p.scene.find_target("T1")->X_WT;
  std::optional<Eigen::VectorXd> start;
  for (int m = 0; m < 3; ++m) {
    const BaselineResult r = plan_baseline(p, m, BaselinePlanner::kRrtConnect, quick(start));
    ASSERT_TRUE(r.ok) << m << ": " << r.failure;
    EXPECT_EQ(r.samples.q.col(0), start ? *start : p.start_posture);
    const BaselineCheck c = check_baseline_result(p, m, r);
    expect_clean(c, r.movement);
    EXPECT_EQ(c.held_at_end, m == 0 ? "bottle" : "");
    if (m == 1) {
      // Carried all along: the held contact in every phase before the release, the set-down.
      EXPECT_TRUE(has(r.phases[0].contacts, "held bottle"));
      EXPECT_TRUE(has(r.phases[1].contacts, "set-down bottle"));
      EXPECT_TRUE(has(r.phases[2].contacts, "release bottle"));
      EXPECT_FALSE(has(r.phases[2].contacts, "held bottle"));
      ASSERT_NE(contact(c, "set-down"), nullptr);
      EXPECT_LT(contact(c, "set-down")->reference, 0.003);
      // It stands where the place puts it: its grasp frame on T1, 300 mm from where it stood.
      const Eigen::Isometry3d X_WG = pose_at_end(c, "bottle") * X_OG;
      EXPECT_LT((X_WG.translation() - X_WT1.translation()).norm(), 1e-4);
      EXPECT_LT(Eigen::AngleAxisd(X_WG.linear().transpose() * X_WT1.linear()).angle(), 1e-3);
      EXPECT_GT((X_WG.translation() - bottle.X_WO.translation()).norm(), 0.29);
      // The hand opens at the place before it retreats.
      const PowerGrasp g = plan_power_grasp(p.robot, grasp_width(bottle, *p.find_grasp("bottle")), p.settings);
      EXPECT_EQ(r.phases[2].goal.tail(4), g.release);
    }
    if (m == 2) {
      // The next movement sees the bottle at T1 (the task's state, not the original scene).
      EXPECT_LT(((pose_at_end(c, "bottle") * X_OG).translation() - X_WT1.translation()).norm(), 1e-4);
    }
    start = r.goal;
  }
}

TEST(BaselineTask, TheCarriedBottleIsAnObstacleForThePlannerAndTheCheck) {
  // A block inside the volume the bottle takes at T1, clear of the hand: a place that did not
  // carry the bottle would not notice it.
  const Problem p = load_example("pick_place_move.yaml");
  const BaselineResult pick = plan_baseline(p, 0, BaselinePlanner::kRrtConnect, quick());
  ASSERT_TRUE(pick.ok) << pick.failure;
  const BaselineResult place = plan_baseline(p, 1, BaselinePlanner::kRrtConnect, quick(pick.goal));
  ASSERT_TRUE(place.ok) << place.failure;
  Problem boxed = p;
  Object block;
  block.name = "block";
  block.X_WO = Eigen::Translation3d(p.scene.find_target("T1")->X_WT.translation() - Eigen::Vector3d(0, 0, 0.07)) *
               Eigen::Isometry3d::Identity();
  block.shape = Box{Eigen::Vector3d(0.04, 0.04, 0.04)};
  boxed.scene.objects.push_back(block);
  {
    // The robot alone (no bottle anywhere) stays clear of the block along the place's path.
    Scene alone = boxed.scene;
    std::erase_if(alone.objects, [](const Object& o) { return o.name == "bottle"; });
    TrueGeometry g(p.robot, alone);
    for (const BaselineDistance& d : check_baseline_trajectory(p.robot, g, *place.path).distances)
      if (d.obstacle == "block") {
        EXPECT_GT(d.distance, 0.01);
      }
  }
  const BaselineCheck c = check_baseline_result(boxed, 1, place);
  EXPECT_FALSE(c.clean());
  bool held_hits_block = false;
  for (const BaselineDistance& d : c.distances)
    held_hits_block = held_hits_block || (d.obstacle == "block" && d.part == "held:bottle" && d.distance < 0.0);
  EXPECT_TRUE(held_hits_block);
  const BaselineResult refused = plan_baseline(boxed, 1, BaselinePlanner::kRrtConnect, quick(pick.goal));
  EXPECT_FALSE(refused.ok);
  EXPECT_EQ(refused.failure_phase, "approach");
  EXPECT_EQ(refused.failure.rfind("approach: goal IK: collision", 0), 0u) << refused.failure;
}

TEST(BaselineTask, TheGraspAllowanceCoversHandPartsOnlyAndNotTooDeep) {
  const Problem p = load_example("drink_pick.yaml");
  const BaselineResult r = plan_baseline(p, 0, BaselinePlanner::kRrtConnect, quick());
  ASSERT_TRUE(r.ok) << r.failure;
  // The bottle, as a ball in the forearm at the grasp, with the same grasp frame: the hand's
  // task is unchanged, and the forearm (not a hand part) collides with the grasped object.
  {
    Problem q = p;
    const Kinematics kin(q.robot);
    KinematicsData data = kin.make_data();
    kin.forward(r.phases[1].goal, data);
    Object* found = nullptr;
    for (Object& o : q.scene.objects)
      if (o.name == "juice_bottle") found = &o;
    ASSERT_NE(found, nullptr);
    Object& bottle = *found;
    GraspSpec& gs = q.grasps[0].second;
    ASSERT_EQ(q.grasps[0].first, "juice_bottle");
    const Eigen::Isometry3d X_WT = bottle.X_WO * gs.X_OG;
    bottle.X_WO = Eigen::Translation3d(0.5 * (kin.point(data, kElbow) + kin.point(data, kWrist))) *
                  Eigen::Isometry3d::Identity();
    bottle.shape = Sphere{0.03};
    gs.X_OG = bottle.X_WO.inverse() * X_WT;
    const BaselineCheck c = check_baseline_result(q, 0, r);
    bool forearm = false;
    for (const std::string& v : c.violations) forearm = forearm || v.find("collision forearm / juice_bottle") == 0;
    EXPECT_TRUE(forearm) << (c.violations.empty() ? "clean" : c.violations.front());
  }
  // A bottle 24 mm wider with the same grasp (the width is the scenario's): the fingers sink
  // into it at the grasp by more than a grasp squeezes (5 mm).
  {
    Problem q = p;
    for (Object& o : q.scene.objects)
      if (o.name == "juice_bottle") std::get<Cylinder>(o.shape).radius += 0.012;
    const BaselineCheck c = check_baseline_result(q, 0, r);
    const BaselineContact* grasp = contact(c, "grasp");
    ASSERT_NE(grasp, nullptr);
    EXPECT_LT(grasp->reference, -0.005);
    EXPECT_TRUE(grasp->violation);
    EXPECT_FALSE(c.clean());
  }
}

TEST(BaselineTask, APickWithoutRetreatLeavesTheLiftOffToTheNextMovement) {
  Problem p = load_example("pick_place_move.yaml");
  p.task[0].retreat.reset();
  const BaselineResult pick = plan_baseline(p, 0, BaselinePlanner::kRrtConnect, quick());
  ASSERT_TRUE(pick.ok) << pick.failure;
  ASSERT_EQ(pick.phases.size(), 2u);
  const BaselineCheck c0 = check_baseline_result(p, 0, pick);
  expect_clean(c0, "pick");
  EXPECT_EQ(c0.held_at_end, "bottle");
  // The place begins with the bottle 2 mm over the table: allowed near the start only.
  const BaselineResult place = plan_baseline(p, 1, BaselinePlanner::kRrtConnect, quick(pick.goal));
  ASSERT_TRUE(place.ok) << place.failure;
  EXPECT_TRUE(has(place.phases[0].contacts, "lift-off bottle"));
  expect_clean(check_baseline_result(p, 1, place), "place");
  BaselineOptions no_zone = quick(pick.goal);
  no_zone.contact_zone = 0.0;
  const BaselineResult refused = plan_baseline(p, 1, BaselinePlanner::kRrtConnect, no_zone);
  EXPECT_FALSE(refused.ok);
  EXPECT_EQ(refused.failure.rfind("transport: start posture in collision", 0), 0u) << refused.failure;
  EXPECT_NE(refused.failure.find("held:bottle / table"), std::string::npos) << refused.failure;
}

}  // namespace
}  // namespace hump
