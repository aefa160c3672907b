// The planner on a chain (URDF-style) robot with a parallel gripper: a move to a posture
// around an obstacle and a move to a pose plan, and verify on the robot's true shapes.
#include <gtest/gtest.h>

#include <numbers>

#include "../support/chain_arm.hpp"
#include "hump/io/mbm_problem.hpp"
#include "hump/io/scenario_file.hpp"
#include "hump/plan/planner.hpp"
#include "hump/robot/kinematics.hpp"
#include "hump/verify/verify.hpp"

namespace hump {
namespace {

Problem chain_problem() { return test::chain_problem("chain_planner_test"); }
Eigen::VectorXd goal_posture(const Problem& p) { return test::chain_goal_posture(p); }

// A box where the direct movement's hand passes half-way (the direct movement interpolates
// the joints, so half-way is the mean posture's palm).
Object obstacle_between(const Problem& p) {
  const Kinematics kin(p.robot);
  KinematicsData a = kin.make_data();
  kin.forward(0.5 * (p.start_posture + goal_posture(p)), a);
  Object o;
  o.name = "block";
  o.X_WO.translation() = kin.point(a, kPalm);
  o.shape = Box{Eigen::Vector3d(0.06, 0.06, 0.06)};
  return o;
}

TEST(ChainPlanner, AMoveToAPostureGoesRoundAnObstacleAndVerifies) {
  Problem p = chain_problem();
  MovementSpec move;
  move.name = "goal";
  move.posture = goal_posture(p);
  p.task = {move};
  const Plan free = plan_task(p);
  ASSERT_TRUE(free.ok()) << free.movements[0].failure_reason;
  EXPECT_FALSE(free.movements[0].phases[0].bounce_used);

  p.scene.objects.push_back(obstacle_between(p));
  const Plan plan = plan_task(p);
  ASSERT_TRUE(plan.ok()) << plan.movements[0].failure_phase << ": "
                         << plan.movements[0].failure_reason;
  const PhaseResult& ph = plan.movements[0].phases[0];
  EXPECT_TRUE(ph.bounce_used);
  EXPECT_GE(ph.min_clearance, 0.0);
  const JointState end = ph.trajectory.end_state();
  EXPECT_LT((end.q - *move.posture).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(end.qd.cwiseAbs().maxCoeff(), 1e-9);
  const VerifyReport report = verify_plan(p, plan);
  EXPECT_TRUE(report.clean());
  for (const std::string& v : report.violations()) ADD_FAILURE() << v;
}

TEST(ChainPlanner, AMoveToAPoseSelectsAPostureThatReachesIt) {
  Problem p = chain_problem();
  const Kinematics kin(p.robot);
  KinematicsData d = kin.make_data();
  kin.forward(goal_posture(p), d);
  p.scene.targets.push_back({"goal_pose", d.X_WF[kin.palm_frame()]});
  MovementSpec move;
  move.name = "reach";
  move.target = "goal_pose";
  p.task = {move};
  const Plan plan = plan_task(p);
  ASSERT_TRUE(plan.ok()) << plan.movements[0].failure_phase << ": "
                         << plan.movements[0].failure_reason;
  kin.forward(plan.movements[0].phases.back().trajectory.end_state().q, d);
  EXPECT_LT((d.X_WF[kin.palm_frame()].translation() - p.scene.targets[0].X_WT.translation()).norm(),
            p.settings.position_tolerance + 1e-6);
  const VerifyReport report = verify_plan(p, plan);
  for (const std::string& v : report.violations()) ADD_FAILURE() << v;
}

// The examples' Panda and UR5 tasks (their robots from the MotionBenchMaker data): every
// movement plans, the task verifies clean on the true meshes, and the can stays upright.
TEST(UrdfExamples, PandaAndUr5PickPlaceMovePlanAndVerifyClean) {
  if (mbm_data_dir().empty()) GTEST_SKIP() << kMbmDataMissing;
  for (const char* name : {"panda_pick_place", "ur5_pick_place"}) {
    const Problem p = read_scenario_file(std::string(HUMP_SOURCE_DIR) + "/examples/scenarios/" +
                                         name + ".yaml");
    EXPECT_EQ(p.robot.hand_kind, HandKind::kParallelGripper);
    const Plan plan = plan_task(p);
    ASSERT_TRUE(plan.ok()) << name << ": " << plan.movements.back().name << " "
                           << plan.movements.back().failure_phase << ": "
                           << plan.movements.back().failure_reason;
    for (const MovementResult& m : plan.movements)
      if (m.tilt) {
        EXPECT_LE(m.tilt->largest, m.tilt->allowed + 1e-9) << name << " " << m.name;
      }
    VerifyOptions o;
    o.exact_below = 0.01;  // the verdict of the full check, at a fraction of its cost on meshes
    const VerifyReport report = verify_plan(p, plan, o);
    EXPECT_TRUE(report.clean()) << name;
    for (const std::string& v : report.violations()) ADD_FAILURE() << name << ": " << v;
  }
}

}  // namespace
}  // namespace hump
