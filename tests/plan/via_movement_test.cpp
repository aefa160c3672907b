// The guide path (deterministic, clear in the planner's model) and the movement through
// via-postures: on a chain arm with a wall across its direct movement, and on a
// MotionBenchMaker problem whose transport no bounce posture clears (skipped without the data).
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "../support/chain_arm.hpp"
#include "hump/bench/mbm.hpp"
#include "hump/io/mbm_problem.hpp"
#include "hump/detail/guide_path.hpp"
#include "hump/plan/planner.hpp"
#include "hump/plan/target_posture.hpp"
#include "hump/detail/via_movement.hpp"
#include "hump/robot/kinematics.hpp"
#include "hump/verify/verify.hpp"

namespace hump {
namespace {

Problem chain_problem() { return test::chain_problem("via_movement_test"); }
Eigen::VectorXd goal_posture(const Problem& p) { return test::chain_goal_posture(p); }

// A thin wall standing where the palm passes half-way along the direct movement, tall enough
// that the hand must go over or round it.
Object wall(const Problem& p) {
  const Kinematics kin(p.robot);
  KinematicsData d = kin.make_data();
  kin.forward(0.5 * (p.start_posture + goal_posture(p)), d);
  Object o;
  o.name = "wall";
  o.X_WO.translation() = kin.point(d, kPalm);
  // Thin along the palm's path (start to goal, horizontally), wide across it, tall.
  kin.forward(p.start_posture, d);
  const Eigen::Vector3d a = kin.point(d, kPalm);
  kin.forward(goal_posture(p), d);
  Eigen::Vector3d along = kin.point(d, kPalm) - a;
  along.z() = 0.0;
  along.normalize();
  o.X_WO.linear().col(0) = along;
  o.X_WO.linear().col(1) = Eigen::Vector3d::UnitZ().cross(along);
  o.X_WO.linear().col(2) = Eigen::Vector3d::UnitZ();
  o.shape = Box{Eigen::Vector3d(0.04, 0.30, 0.30)};
  return o;
}

ClearanceSet clearances_of(const Problem& p) {
  return make_target_clearances(p.robot, p.scene, TargetClearanceSpec{}, p.settings);
}

// Smallest g over the pairs active for the whole phase at q.
double smallest_g(const Kinematics& kin, const ClearanceSet& cs, const Eigen::VectorXd& q) {
  KinematicsData d = kin.make_data();
  kin.forward(q, d);
  Eigen::VectorXd g(cs.size());
  cs.evaluate(d, g);
  double out = 1e300;
  for (int k = 0; k < cs.size(); ++k)
    if (cs.pairs()[static_cast<size_t>(k)].active_until >= 1.0) out = std::min(out, g[k]);
  return out;
}

TEST(GuidePath, IsTheSameForTheSameSeedAndClearInThePlannersModel) {
  Problem p = chain_problem();
  p.scene.objects.push_back(wall(p));
  const Kinematics kin(p.robot);
  const ClearanceSet cs = clearances_of(p);
  const Eigen::VectorXd start = p.start_posture, goal = goal_posture(p);
  // The straight line is blocked: the test is about going round something.
  double line = 1e300;
  for (int i = 0; i <= 200; ++i) line = std::min(line, smallest_g(kin, cs, start + (goal - start) * i / 200.0));
  ASSERT_LT(line, 0.0);

  const GuidePath a = find_guide_path(kin, cs, p.robot.q_min, p.robot.q_max, start, goal);
  const GuidePath b = find_guide_path(kin, cs, p.robot.q_min, p.robot.q_max, start, goal);
  ASSERT_TRUE(a) << a.message;
  ASSERT_EQ(a.postures.size(), b.postures.size());
  for (size_t i = 0; i < a.postures.size(); ++i) EXPECT_EQ(a.postures[i], b.postures[i]) << i;
  EXPECT_EQ(a.checks, b.checks);
  EXPECT_EQ(a.postures.front(), start);
  EXPECT_EQ(a.postures.back(), goal);
  EXPECT_GT(a.resolution, 0.0);

  // Every posture clear, and between them no sphere closer to an obstacle than its clearance
  // less the resolution (the spheres never touch anything).
  for (const Eigen::VectorXd& q : a.postures) EXPECT_GE(smallest_g(kin, cs, q), 0.0);
  for (size_t i = 1; i < a.postures.size(); ++i)
    for (int j = 0; j <= 400; ++j) {
      const Eigen::VectorXd q = a.postures[i - 1] + (a.postures[i] - a.postures[i - 1]) * (j / 400.0);
      ASSERT_GE(smallest_g(kin, cs, q), -a.resolution) << "edge " << i << " at " << j / 400.0;
    }

  // Another seed is another search, and still clear at its postures.
  GuidePathOptions other;
  other.seed = 7;
  const GuidePath c = find_guide_path(kin, cs, p.robot.q_min, p.robot.q_max, start, goal, other);
  ASSERT_TRUE(c) << c.message;
  for (const Eigen::VectorXd& q : c.postures) EXPECT_GE(smallest_g(kin, cs, q), 0.0);
}

TEST(GuidePath, FailsWithinItsWorkLimitWhenTheGoalIsWalledIn) {
  Problem p = chain_problem();
  const Kinematics kin(p.robot);
  KinematicsData d = kin.make_data();
  kin.forward(goal_posture(p), d);
  // A hollow of boxes round the goal's palm is beyond a sampler; a box on it is certain.
  Object o;
  o.name = "on_goal";
  o.X_WO.translation() = kin.point(d, kPalm);
  o.shape = Box{Eigen::Vector3d(0.2, 0.2, 0.2)};
  p.scene.objects.push_back(o);
  GuidePathOptions small;
  small.max_checks = 2000;
  const GuidePath g = find_guide_path(kin, clearances_of(p), p.robot.q_min, p.robot.q_max,
                                      p.start_posture, goal_posture(p), small);
  EXPECT_FALSE(g);
  EXPECT_NE(g.message.find("goal posture"), std::string::npos) << g.message;
  EXPECT_TRUE(g.blocked_end);  // no margin frees it: plan_via_movement does not search again
  ViaRequest r;
  r.kin = &kin;
  const ClearanceSet cs = clearances_of(p);
  r.clearances = &cs;
  r.q_min = p.robot.q_min;
  r.q_max = p.robot.q_max;
  r.start = JointState::at_rest(p.start_posture);
  r.target = JointState::at_rest(goal_posture(p));
  r.timing = planner_timing_options(p.robot, p.settings);
  const ViaResult v = plan_via_movement(r);
  EXPECT_FALSE(v);
  EXPECT_EQ(v.message.find("without the margin"), std::string::npos) << v.message;
}

TEST(ViaMovement, GoesRoundTheWallThroughViaPosturesAndPassesTheDenseCheck) {
  Problem p = chain_problem();
  p.scene.objects.push_back(wall(p));
  const Kinematics kin(p.robot);
  const ClearanceSet cs = clearances_of(p);
  ViaRequest r;
  r.kin = &kin;
  r.clearances = &cs;
  r.q_min = p.robot.q_min;
  r.q_max = p.robot.q_max;
  r.limit_margin = p.settings.limit_margin;
  r.start = JointState::at_rest(p.start_posture);
  r.target = JointState::at_rest(goal_posture(p));
  r.timing = planner_timing_options(p.robot, p.settings);
  const ViaResult v = plan_via_movement(r);
  ASSERT_TRUE(v) << v.message;
  ASSERT_TRUE(v.phase);
  const Phase& ph = *v.phase;
  EXPECT_EQ(ph.kind(), PhaseKind::kVia);
  EXPECT_EQ(v.vias, ph.via_times().size());
  EXPECT_GE(v.vias, 1);
  EXPECT_LE(v.vias, r.max_vias);
  EXPECT_LT((ph.end_state().q - goal_posture(p)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(ph.start_state().qd.cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(ph.end_state().qdd.cwiseAbs().maxCoeff(), 1e-9);
  for (Eigen::Index i = 0; i < ph.via_times().size(); ++i)
    EXPECT_LT((ph.evaluate(ph.via_times()[i] * ph.duration()).q - ph.via_postures().col(i))
                  .cwiseAbs().maxCoeff(), 1e-9);
  // Checked again here, independently of what the planner reports, and denser.
  const PhaseCheck check = check_phase(ph, 200, 10, kin, cs, p.robot.q_min, p.robot.q_max);
  EXPECT_TRUE(check.ok) << check.reason;
  EXPECT_TRUE(v.timing.limits_met);
}

// A MotionBenchMaker cage problem: the paper's method finds no bounce posture; through
// via-postures the movement plans and is clean on the true meshes.
TEST(ViaMovement, PlansAMotionBenchMakerCageProblemTheBounceCannot) {
  const std::string dir = mbm_data_dir();
  if (dir.empty()) GTEST_SKIP() << kMbmDataMissing;
  const RobotModel robot = read_mbm_robot(dir + "/panda");
  const MbmProblemFiles f = list_mbm_problems(dir + "/panda", {"cage"}, 2, 2).at(0);
  Problem p = make_mbm_problem(robot, read_mbm_scene(f.scene_file), read_mbm_request(f.request_file),
                               MbmGoal::kJoints, f.request_file);
  p.settings.via_postures = false;
  const Plan paper = plan_task(p);
  ASSERT_FALSE(paper.ok());
  EXPECT_EQ(paper.movements[0].failure, FailureKind::kBouncePosture);
  p.settings.via_postures = true;
  const auto t0 = std::chrono::steady_clock::now();
  const Plan plan = plan_task(p);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(plan.ok()) << plan.movements[0].failure_reason;
  const MovementResult& m = plan.movements[0];
  EXPECT_EQ(m.strategy.rfind("via(", 0), 0u) << m.strategy;
  EXPECT_EQ(m.phases[0].trajectory.kind(), PhaseKind::kVia);
  EXPECT_GE(m.phases[0].min_clearance, 0.0);
  VerifyOptions o;
  o.exact_below = 0.01;
  const VerifyReport report = verify_plan(p, plan, o);
  EXPECT_TRUE(report.clean());
  for (const std::string& v : report.violations()) ADD_FAILURE() << v;
  std::cout << "[ via ] " << m.strategy << " in " << s << " s\n";
}

}  // namespace
}  // namespace hump
