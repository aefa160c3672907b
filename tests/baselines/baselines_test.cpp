// The baselines on small scenes: the IK reaches its pose clear of everything, the trapezoidal
// timing keeps ω_max and α_max, the 1 ms check finds collisions and limits when there are some,
// and each OMPL planner finds a path whose timed trajectory passes that check.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "../support/example_problem.hpp"
#include "hump/baselines/baselines.hpp"
#include "hump/io/scenario_file.hpp"
#include "hump/robot/kinematics.hpp"

namespace hump {
namespace {

using test::load_example;
using test::palm_pose;

double orientation_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.linear().col(0) - b.linear().col(0)).squaredNorm() +
         (a.linear().col(2) - b.linear().col(2)).squaredNorm();
}

// move_free with a ball where the straight joint-space move to the target passes: at a key
// point (wrist, elbow or palm) of the midway posture, where it is clear of the start and of the
// free scene's IK goal. The direct segment collides, so a planner has to go round it.
Problem move_with_ball() {
  Problem p = load_example("move_free.yaml");
  TrueGeometry free(p.robot, p.scene);
  const IkResult ik = solve_ik(p.robot, free, p.scene.find_target("front")->X_WT,
                               p.start_posture.tail(4), p.start_posture.head(p.robot.arm_dof()));
  if (!ik.ok()) throw std::runtime_error("move_free: no IK goal");
  const Eigen::VectorXd mid = 0.5 * (p.start_posture + ik.q);
  const Kinematics kin(p.robot);
  KinematicsData data = kin.make_data();
  kin.forward(mid, data);
  for (double radius : {0.04, 0.03, 0.02})
    for (int key : {int{kPalm}, int{kWrist}, finger_point(2, kTip), finger_point(0, kTip), int{kElbow}}) {
      Problem q = p;
      Object ball;
      ball.name = "ball";
      ball.X_WO = Eigen::Translation3d(kin.point(data, key)) * Eigen::Isometry3d::Identity();
      ball.shape = Sphere{radius};
      q.scene.objects.push_back(ball);
      TrueGeometry g(q.robot, q.scene);
      if (g.min_distance(q.start_posture) > 0.01 && g.min_distance(ik.q) > 0.01) return q;
    }
  throw std::runtime_error("move_free: no place for the ball");
}

TEST(BaselineIk, ReachesThePoseInsideTheLimitsAndClear) {
  const Problem p = load_example("move_free.yaml");
  TrueGeometry geometry(p.robot, p.scene);
  const Eigen::Isometry3d X_WP = p.scene.find_target("front")->X_WT;
  IkOptions o;
  o.clearance = 0.003;
  const IkResult ik = solve_ik(p.robot, geometry, X_WP, p.start_posture.tail(4),
                               p.start_posture.head(p.robot.arm_dof()), o);
  ASSERT_TRUE(ik.ok()) << to_string(ik.status);
  ASSERT_EQ(ik.q.size(), p.robot.dof());
  // Checked again here, independently of the solver's own bookkeeping.
  const Eigen::Isometry3d X = palm_pose(p.robot, ik.q);
  EXPECT_LE((X.translation() - X_WP.translation()).norm(), o.position_tolerance);
  EXPECT_LE(orientation_error(X, X_WP), o.orientation_tolerance);
  EXPECT_TRUE((ik.q.array() >= p.robot.q_min.array()).all());
  EXPECT_TRUE((ik.q.array() <= p.robot.q_max.array()).all());
  EXPECT_EQ(ik.q.tail(4), p.start_posture.tail(4));
  TrueGeometry fresh(p.robot, p.scene);
  EXPECT_GE(fresh.min_distance(ik.q), o.clearance);
}

TEST(BaselineIk, RandomRestartsReachPosesOfRandomPostures) {
  // Poses of known-reachable postures, from a far seed: only restarts and DLS get there.
  const Problem p = load_example("move_free.yaml");
  TrueGeometry geometry(p.robot, p.scene);
  std::mt19937_64 rng(7);
  int solved = 0, tried = 0;
  for (int c = 0; c < 10; ++c) {
    Eigen::VectorXd q = p.start_posture;
    for (int k = 0; k < p.robot.arm_dof(); ++k)
      q[k] = std::uniform_real_distribution<double>(p.robot.q_min[k], p.robot.q_max[k])(rng);
    if (!geometry.collision_free(q, 0.01)) continue;
    ++tried;
    IkOptions o;
    o.seed = static_cast<std::uint64_t>(c + 1);
    const IkResult ik = solve_ik(p.robot, geometry, palm_pose(p.robot, q), q.tail(4),
                                 p.robot.home.head(p.robot.arm_dof()), o);
    if (!ik.ok()) continue;
    ++solved;
    const Eigen::Isometry3d X = palm_pose(p.robot, ik.q), X_WP = palm_pose(p.robot, q);
    EXPECT_LE((X.translation() - X_WP.translation()).norm(), o.position_tolerance);
    EXPECT_LE(orientation_error(X, X_WP), o.orientation_tolerance);
  }
  ASSERT_GE(tried, 3);
  EXPECT_GE(solved, tried - 1) << solved << " of " << tried;
}

TEST(BaselineResolution, NoKeyPointMovesMoreThanTheBound) {
  // The motion resolution rests on |Δp| ≤ L·‖Δθ‖: try it on random postures and steps, for
  // every key point and the far corners of the palm box.
  const Problem p = load_example("move_free.yaml");
  const RobotModel& robot = p.robot;
  const double L = baseline_displacement_bound(robot);
  EXPECT_GT(L, 1.0);
  EXPECT_LT(L, 4.0);
  const Kinematics kin(robot);
  KinematicsData a = kin.make_data(), b = kin.make_data();
  std::mt19937_64 rng(3);
  double worst = 0.0;
  for (int c = 0; c < 2000; ++c) {
    Eigen::VectorXd q(robot.dof()), dq = Eigen::VectorXd::Zero(robot.dof());
    for (int k = 0; k < robot.dof(); ++k)
      q[k] = std::uniform_real_distribution<double>(robot.q_min[k], robot.q_max[k])(rng);
    for (int k = 0; k < robot.arm_dof(); ++k) dq[k] = std::normal_distribution<double>()(rng);
    dq *= 1e-3 / dq.norm();
    kin.forward(q, a);
    kin.forward(q + dq, b);
    for (int key = 0; key < kKeyPointCount; ++key)
      worst = std::max(worst, (kin.point(a, key) - kin.point(b, key)).norm() / 1e-3);
    for (int corner = 0; corner < 8; ++corner) {
      Eigen::Vector3d c_P = robot.shapes.palm.center_P;
      for (int i = 0; i < 3; ++i)
        c_P[i] += ((corner >> i) & 1 ? 1 : -1) * robot.shapes.palm.half_extents[i];
      const size_t f = static_cast<size_t>(kin.palm_frame());
      worst = std::max(worst, (a.X_WF[f] * c_P - b.X_WF[f] * c_P).norm() / 1e-3);
    }
  }
  EXPECT_LE(worst, L) << "L = " << L;
  EXPECT_GT(worst, 0.3 * L);  // and not absurdly loose
}

TEST(TimedPath, TrapezoidsKeepTheLimitsAndStopAtWaypoints) {
  const Problem p = load_example("move_free.yaml");
  const RobotModel& robot = p.robot;
  Eigen::MatrixXd w(robot.dof(), 3);
  w.col(0) = robot.home;
  w.col(1) = robot.home;
  w(0, 1) += 5.0;  // long: reaches ω_max of joint 0 (v²/a = 4.4 rad on ARoS)
  w(3, 1) -= 0.2;
  w.col(2) = w.col(1);
  w(2, 2) += 0.01;  // short: a triangle
  const TimedPath path(w, robot.omega_max, robot.alpha_max);
  ASSERT_EQ(path.segments(), 2);
  // Duration: segment 1 a trapezoid (or triangle) of s ∈ [0, 1] at the tighter of joints 0 and
  // 3, segment 2 a triangle of joint 2 alone.
  const double v = std::min(robot.omega_max[0] / 5.0, robot.omega_max[3] / 0.2);
  const double a = std::min(robot.alpha_max[0] / 5.0, robot.alpha_max[3] / 0.2);
  const double T1 = v * v / a >= 1.0 ? 2.0 * std::sqrt(1.0 / a) : v / a + 1.0 / v;
  const double T2 = 2.0 * std::sqrt(0.01 / robot.alpha_max[2]);
  EXPECT_NEAR(path.duration(), T1 + T2, 1e-12);
  const SampledTrajectory s = path.sample(1e-3);
  double peak_v = 0.0;
  for (int j = 0; j < s.samples(); ++j)
    for (int i = 0; i < robot.dof(); ++i) {
      EXPECT_LE(std::abs(s.qd(i, j)), robot.omega_max[i] * (1 + 1e-12));
      EXPECT_LE(std::abs(s.qdd(i, j)), robot.alpha_max[i] * (1 + 1e-12));
      peak_v = std::max(peak_v, std::abs(s.qd(i, j)) / robot.omega_max[i]);
    }
  EXPECT_GT(peak_v, 0.999);  // the long segment cruises at the limit
  EXPECT_TRUE(s.q.col(0).isApprox(w.col(0)));
  EXPECT_TRUE(s.q.col(s.samples() - 1).isApprox(w.col(2)));
  EXPECT_LT(s.qd.col(0).norm(), 1e-12);
  EXPECT_LT(s.qd.col(s.samples() - 1).norm(), 1e-12);
  // At the middle waypoint: at rest, exactly there.
  Eigen::VectorXd q(robot.dof()), qd(robot.dof()), qdd(robot.dof());
  path.evaluate(path.duration() - 2.0 * std::sqrt(0.01 / robot.alpha_max[2]), q, qd, qdd);
  EXPECT_LT((q - w.col(1)).norm(), 1e-9);
  EXPECT_LT(qd.norm(), 1e-9);
  // Velocity is the derivative of position (central differences at 0.1 ms).
  for (double t : {0.1, 0.5, path.duration() - 0.02}) {
    Eigen::VectorXd qa(robot.dof()), qb(robot.dof()), tmp(robot.dof()), tmp2(robot.dof());
    path.evaluate(t - 1e-4, qa, tmp, tmp2);
    path.evaluate(t + 1e-4, qb, tmp, tmp2);
    path.evaluate(t, q, qd, qdd);
    EXPECT_LT(((qb - qa) / 2e-4 - qd).norm(), 1e-5);
  }
}

TEST(BaselineCheck, FindsCollisionsAndLimitViolations) {
  // The straight move through the ball collides; the same waypoints with ω_max halved for the
  // check exceed the velocity limit. The check must say so.
  const Problem p = move_with_ball();
  // The free scene's goal, the one move_with_ball() placed the ball for.
  const Problem free_p = load_example("move_free.yaml");
  TrueGeometry free_g(free_p.robot, free_p.scene);
  const IkResult ik = solve_ik(p.robot, free_g, p.scene.find_target("front")->X_WT,
                               p.start_posture.tail(4), p.start_posture.head(p.robot.arm_dof()));
  ASSERT_TRUE(ik.ok());
  TrueGeometry geometry(p.robot, p.scene);
  Eigen::MatrixXd w(p.robot.dof(), 2);
  w.col(0) = p.start_posture;
  w.col(1) = ik.q;
  const TimedPath straight(w, p.robot.omega_max, p.robot.alpha_max);
  const BaselineCheck c = check_baseline_trajectory(p.robot, geometry, straight);
  EXPECT_FALSE(c.clean());
  EXPECT_LT(c.min_distance, 0.0);
  bool ball = false;
  for (const BaselineDistance& d : c.distances)
    if (d.obstacle == "ball") ball = d.distance < 0.0;
  EXPECT_TRUE(ball);

  RobotModel slow = p.robot;
  slow.omega_max *= 0.5;
  slow.alpha_max *= 0.5;
  const BaselineCheck c2 = check_baseline_trajectory(slow, geometry, straight);
  EXPECT_NEAR(c2.peak_acceleration_ratio, 2.0, 1e-9);
  EXPECT_GE(c2.violations.size(), 2u);
}

class EachPlanner : public ::testing::TestWithParam<BaselinePlanner> {};

void expect_valid_plan(const Problem& p, int movement, BaselinePlanner planner, double time_limit) {
  BaselineOptions o;
  o.seed = 42;
  o.time_limit = time_limit;
  const BaselineResult r = plan_baseline(p, movement, planner, o);
  ASSERT_TRUE(r.ok) << to_string(planner) << ": " << r.failure;
  ASSERT_TRUE(r.path.has_value());
  // Ends: the start posture and the IK's goal, which reaches the movement's palm pose.
  const SampledTrajectory& s = r.samples;
  EXPECT_LT((s.q.col(0) - p.start_posture).norm(), 1e-12);
  EXPECT_LT((s.q.col(s.samples() - 1) - r.goal).norm(), 1e-12);
  const Eigen::Isometry3d X = palm_pose(p.robot, r.goal);
  EXPECT_LE((X.translation() - r.X_WP_goal.translation()).norm(), 1e-3 + 1e-9);
  EXPECT_LE(orientation_error(X, r.X_WP_goal), 1e-3 + 1e-9);
  // The sampled trajectory is at 1 ms.
  for (int j = 1; j < s.samples(); ++j) ASSERT_LE(s.t[j] - s.t[j - 1], 1e-3 + 1e-12);
  // Each phase ends at its goal, the last at the movement's.
  ASSERT_FALSE(r.phases.empty());
  Eigen::VectorXd q(p.robot.dof()), qd(p.robot.dof()), qdd(p.robot.dof());
  for (const BaselinePhase& ph : r.phases) {
    r.path->evaluate(ph.end_time, q, qd, qdd);
    EXPECT_LT((q - ph.goal).norm(), 1e-12) << ph.name;
  }
  EXPECT_NEAR(r.phases.back().end_time, r.path->duration(), 1e-12);
  // The verdict at 1 ms in the movement's scene state: collision-free but for the contacts
  // the task intends, inside every limit.
  const BaselineCheck c = check_baseline_result(p, movement, r);
  for (const std::string& v : c.violations) ADD_FAILURE() << to_string(planner) << ": " << v;
  EXPECT_GE(c.min_distance, 0.0);
  EXPECT_LE(c.peak_velocity_ratio, 1.0 + 1e-9);
  EXPECT_LE(c.peak_acceleration_ratio, 1.0 + 1e-9);
  EXPECT_GT(c.peak_velocity_ratio, 0.1);  // it does move
  EXPECT_GT(r.planning_ms, 0.0);
  EXPECT_GE(r.total_ms(), r.planning_ms);
}

TEST_P(EachPlanner, GoesRoundABallOnTheWayToFront) {
  // RRT* finds a way round the ball within 5 s in 2 of 20 seeds only (docs/baselines.md): how
  // far it gets depends on the machine's speed, so it is tested on the drink pick below.
  if (GetParam() == BaselinePlanner::kRrtStar) GTEST_SKIP() << "machine-speed dependent here";
  const Problem p = move_with_ball();
  // RRT, RRTConnect and PRM stop at their first solution (RRT's for seed 42 comes after about
  // 0.9 s): a generous limit keeps the test independent of the machine's load. PRM* runs until
  // its limit.
  expect_valid_plan(p, 0, GetParam(), GetParam() == BaselinePlanner::kPrmStar ? 2.0 : 10.0);
}

TEST(PlanBaseline, TheWayRoundTheBallIsNotTheStraightSegment) {
  // The straight segment collides (BaselineCheck above), so the path needs a waypoint between.
  const Problem p = move_with_ball();
  BaselineOptions o;
  o.seed = 42;
  const BaselineResult r = plan_baseline(p, 0, BaselinePlanner::kRrtConnect, o);
  ASSERT_TRUE(r.ok) << r.failure;
  EXPECT_GT(r.path->waypoints().cols(), 2);
  EXPECT_GE(r.raw_path.cols(), r.path->waypoints().cols());
}

TEST_P(EachPlanner, DrinkPickAllPhases) {
  // Transport to the pre-grasp by the planner, approach and retreat along their straight
  // segments when valid (else by the planner too).
  const Problem p = load_example("drink_pick.yaml");
  expect_valid_plan(p, 0, GetParam(), 1.0);
}

INSTANTIATE_TEST_SUITE_P(Ompl, EachPlanner,
                         ::testing::Values(BaselinePlanner::kRrt, BaselinePlanner::kRrtConnect,
                                           BaselinePlanner::kRrtStar, BaselinePlanner::kPrm,
                                           BaselinePlanner::kPrmStar),
                         [](const ::testing::TestParamInfo<BaselinePlanner>& tp) { return std::string(to_string(tp.param)); });

TEST(PlanBaseline, GoalInsideAnObstacleFailsWithAReason) {
  Problem p = load_example("move_free.yaml");
  Object block;
  block.name = "block";
  block.X_WO = p.scene.find_target("front")->X_WT;
  block.shape = Box{Eigen::Vector3d(0.2, 0.2, 0.2)};
  p.scene.objects.push_back(block);
  const BaselineResult r = plan_baseline(p, 0, BaselinePlanner::kRrtConnect, {});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.failure.find("goal IK: collision"), std::string::npos) << r.failure;
  EXPECT_FALSE(r.path.has_value());
}

TEST(PlanBaseline, MoveToAPostureWithANewHandMovesTheHandFirst) {
  // A move to a joint posture with another hand posture: the hand opens at the start's arm
  // posture, then the arm moves with the new hand; the whole trajectory passes the check.
  Problem p = load_example("move_free.yaml");
  const int n = p.robot.arm_dof();
  Eigen::VectorXd goal = p.start_posture;
  goal.head(n) += Eigen::VectorXd::Constant(n, 0.15).cwiseMin(p.robot.q_max.head(n) - goal.head(n));
  const Eigen::VectorXd hand = Eigen::VectorXd::Constant(4, 0.3);
  p.task[0].target.clear();
  p.task[0].posture = goal;
  p.task[0].hand = hand;
  BaselineOptions o;
  o.seed = 5;
  const BaselineResult r = plan_baseline(p, 0, BaselinePlanner::kRrtConnect, o);
  ASSERT_TRUE(r.ok) << r.failure;
  const Eigen::MatrixXd& w = r.path->waypoints();
  ASSERT_GE(w.cols(), 3);
  EXPECT_EQ(w.col(0), p.start_posture);
  EXPECT_EQ(w.col(1).head(n), p.start_posture.head(n));  // first segment: the hand alone
  EXPECT_EQ(w.col(1).tail(4), hand);
  for (Eigen::Index c = 1; c < w.cols(); ++c) EXPECT_EQ(w.col(c).tail(4), hand);
  EXPECT_EQ(w.col(w.cols() - 1).head(n), goal.head(n));
  TrueGeometry geometry(p.robot, p.scene);
  const BaselineCheck c = check_baseline_trajectory(p.robot, geometry, *r.path);
  for (const std::string& v : c.violations) ADD_FAILURE() << v;
}

TEST(PlanBaseline, ACoarseResolutionLetsCollisionsThroughAndTheCheckSeesThem) {
  // Why the resolution matters: with no margin and 0.5 rad between checked states, the paths
  // of some seeds cut the ball or the torso between checks; the 1 ms check reports them.
  const Problem p = move_with_ball();
  int colliding = 0, planned = 0;
  for (std::uint32_t seed = 1; seed <= 10; ++seed) {
    BaselineOptions o;
    o.seed = seed;
    o.validity_margin = 0.0;
    o.motion_resolution = 0.5;
    const BaselineResult r = plan_baseline(p, 0, BaselinePlanner::kRrtConnect, o);
    if (!r.ok) continue;
    ++planned;
    TrueGeometry geometry(p.robot, p.scene);
    if (check_baseline_trajectory(p.robot, geometry, *r.path).min_distance < 0.0) ++colliding;
  }
  EXPECT_GT(planned, 0);
  EXPECT_GT(colliding, 0) << planned << " planned";
}

TEST(PlanBaseline, SameSeedSamePathForRrtConnect) {
  const Problem p = move_with_ball();
  BaselineOptions o;
  o.seed = 9;
  const BaselineResult a = plan_baseline(p, 0, BaselinePlanner::kRrtConnect, o);
  const BaselineResult b = plan_baseline(p, 0, BaselinePlanner::kRrtConnect, o);
  ASSERT_TRUE(a.ok && b.ok);
  ASSERT_EQ(a.raw_path.cols(), b.raw_path.cols());
  EXPECT_EQ(a.raw_path, b.raw_path);
}

TEST(PlanBaseline, AnImpossibleTaskFailsWithTheMovementThatCannotBeDone) {
  Problem p = load_example("pick_place_move.yaml");
  // A place first: nothing is held.
  Problem first = p;
  first.task.erase(first.task.begin());
  const BaselineResult r = plan_baseline(first, 0, BaselinePlanner::kRrt, {});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.failure_phase, "task");
  EXPECT_EQ(r.failure, "task: nothing is held to place");
  // A later movement of a task whose place has no target: the earlier movement is named.
  p.task[1].target = "nowhere";
  const BaselineResult r2 = plan_baseline(p, 2, BaselinePlanner::kRrt, {});
  EXPECT_FALSE(r2.ok);
  EXPECT_NE(r2.failure.find("movement 1 (place_bottle): no target named nowhere"), std::string::npos) << r2.failure;
  EXPECT_FALSE(check_baseline_result(p, 2, r2).clean());
  EXPECT_THROW(plan_baseline(p, 99, BaselinePlanner::kRrt, {}), std::invalid_argument);
  EXPECT_THROW(check_baseline_result(p, 99, r2), std::invalid_argument);
}

}  // namespace
}  // namespace hump
