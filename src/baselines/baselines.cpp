// The OMPL side of the baselines: goal from the generic IK, a geometric SimpleSetup over the arm
// joints with the true geometry as its validity checker, the default simplification, and the
// trapezoidal timing of the result. OMPL headers stay in this file.
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "hump/baselines/baselines.hpp"
#include "hump/plan/hand_posture.hpp"
#include "hump/plan/target_posture.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace hump {

const char* to_string(BaselinePlanner planner) {
  switch (planner) {
    case BaselinePlanner::kRrt: return "rrt";
    case BaselinePlanner::kRrtConnect: return "rrtconnect";
    case BaselinePlanner::kRrtStar: return "rrtstar";
    case BaselinePlanner::kPrm: return "prm";
    case BaselinePlanner::kPrmStar: return "prmstar";
  }
  return "?";
}

std::vector<BaselinePlanner> all_baseline_planners() {
  return {BaselinePlanner::kRrt, BaselinePlanner::kRrtConnect, BaselinePlanner::kRrtStar,
          BaselinePlanner::kPrm, BaselinePlanner::kPrmStar};
}

std::optional<BaselinePlanner> baseline_planner_from_string(const std::string& name) {
  for (BaselinePlanner p : all_baseline_planners())
    if (name == to_string(p)) return p;
  return std::nullopt;
}

double baseline_displacement_bound(const RobotModel& robot) {
  // A step Δθ moves a point p by at most Σ_k r_k |Δθ_k| ≤ ‖r‖·‖Δθ‖, r_k the farthest any robot
  // point can be from joint k's axis. Joint k turns frame k + 1, whose origin is on the axis;
  // everything it moves lies within the D-H link lengths √(a² + d²) of the rows after it, plus
  // the hand beyond the palm (wrist offset, the three phalanges, the tip offset, the thickest
  // capsule; the palm box's far corner if that is farther).
  const BarrettHand& h = robot.hand;
  double radius = 0.0;
  for (const CapsuleLink& c : robot.shapes.capsules) radius = std::max(radius, c.radius);
  const double palm = robot.shapes.palm.center_P.norm() + robot.shapes.palm.half_extents.norm();
  const double hand = std::max(h.Aw + h.A1 + h.A2 + h.A3 + h.D3 + radius, palm);
  const int n = robot.arm_dof();
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    double r = hand;
    for (int m = k + 1; m < n; ++m) {
      const DhRow& row = robot.arm[static_cast<size_t>(m)];
      r += std::hypot(row.a, row.d);
    }
    sum += r * r;
  }
  return std::sqrt(sum);
}

namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

ob::PlannerPtr make_planner(BaselinePlanner p, const ob::SpaceInformationPtr& si) {
  switch (p) {
    case BaselinePlanner::kRrt: return std::make_shared<og::RRT>(si);
    case BaselinePlanner::kRrtConnect: return std::make_shared<og::RRTConnect>(si);
    case BaselinePlanner::kRrtStar: return std::make_shared<og::RRTstar>(si);
    case BaselinePlanner::kPrm: return std::make_shared<og::PRM>(si);
    case BaselinePlanner::kPrmStar: return std::make_shared<og::PRMstar>(si);
  }
  throw std::invalid_argument("unknown baseline planner");
}

// OMPL's console output off for the duration of a call (its info lines and the seed warning).
struct QuietOmpl {
  ompl::msg::LogLevel previous = ompl::msg::getLogLevel();
  QuietOmpl() { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); }
  ~QuietOmpl() { ompl::msg::setLogLevel(previous); }
  QuietOmpl(const QuietOmpl&) = delete;
  QuietOmpl& operator=(const QuietOmpl&) = delete;
};

// What the movement asks for: the goal (a palm pose or an arm posture) and the hand.
struct Goal {
  std::optional<Eigen::Isometry3d> X_WP;
  std::optional<Eigen::VectorXd> posture;
  Eigen::VectorXd hand;
  std::string error;
};

Goal movement_goal(const Problem& problem, const MovementSpec& spec, const Eigen::VectorXd& start) {
  Goal g;
  g.hand = start.tail(RobotModel::kHandJoints);
  const Scene& scene = problem.scene;
  if (spec.type == MovementType::kMove) {
    if (spec.hand && spec.hand->size() != RobotModel::kHandJoints) {
      g.error = "the movement's hand posture needs 4 joints";
      return g;
    }
    if (spec.hand) g.hand = *spec.hand;
    if (spec.posture) {
      if (spec.posture->size() != start.size()) {
        g.error = "the movement's posture has " + std::to_string(spec.posture->size()) +
                  " joints, the robot " + std::to_string(start.size());
        return g;
      }
      g.posture = *spec.posture;
      g.posture->tail(RobotModel::kHandJoints) = g.hand;
    } else if (const Target* t = scene.find_target(spec.target)) {
      g.X_WP = t->X_WT;  // a move's target is the palm frame itself
    } else {
      g.error = "no target named " + spec.target;
    }
    return g;
  }
  if (spec.type == MovementType::kPick) {
    const Object* object = scene.find_object(spec.object);
    if (!object) {
      g.error = "no object named " + spec.object;
      return g;
    }
    const GraspSpec* gs = problem.find_grasp(spec.object);
    const GraspSpec grasp_spec = gs ? *gs : GraspSpec{};
    try {
      const PowerGrasp grasp =
          plan_power_grasp(problem.robot, grasp_width(*object, grasp_spec), problem.settings);
      const Eigen::Isometry3d X_WT = object->X_WO * grasp_spec.X_OG;
      // The same pre-grasp pose as hump's transport: the approach start, pre-shaped hand.
      const Eigen::Isometry3d X_WT_tran = spec.approach ? approach_start_pose(X_WT, *spec.approach) : X_WT;
      g.X_WP = palm_pose_for_target(X_WT_tran, grasp.palm_distance);
      g.hand = spec.approach ? grasp.preshape : grasp.grasp;
      if (!spec.approach) g.error = "a pick without an approach (the grasp itself) is not baselined";
    } catch (const std::exception& e) {
      g.error = std::string("grasp: ") + e.what();
    }
    return g;
  }
  g.error = "place movements are not baselined yet";
  return g;
}

// A straight joint-space segment checked at `resolution` (rad) with the validity margin.
bool segment_valid(TrueGeometry& geometry, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                   double resolution, double margin) {
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / resolution)));
  for (int i = 0; i <= n; ++i)
    if (!geometry.collision_free(a + (b - a) * (static_cast<double>(i) / n), margin)) return false;
  return true;
}

}  // namespace

BaselineResult plan_baseline(const Problem& problem, int movement, BaselinePlanner planner,
                             const BaselineOptions& o) {
  if (movement < 0 || movement >= static_cast<int>(problem.task.size()))
    throw std::invalid_argument("plan_baseline: no movement " + std::to_string(movement));
  const RobotModel& robot = problem.robot;
  const int n = robot.arm_dof(), dof = robot.dof();
  const MovementSpec& spec = problem.task[static_cast<size_t>(movement)];
  BaselineResult r;
  r.planner = planner;
  r.movement = spec.name;
  r.start = o.start ? *o.start : problem.start_posture;
  if (r.start.size() != dof) throw std::invalid_argument("plan_baseline: start posture size");
  const double L = baseline_displacement_bound(robot);
  // Between two checked states ‖Δθ‖ ≤ res, so every state in between is within res/2 of one of
  // them and no point of the robot is more than L·res/2 = margin from where it was checked.
  r.motion_resolution = o.motion_resolution > 0.0 ? o.motion_resolution : 2.0 * o.validity_margin / L;
  auto fail = [&](std::string why) {
    r.ok = false;
    r.failure = std::move(why);
    return r;
  };

  const Goal goal = movement_goal(problem, spec, r.start);
  if (!goal.error.empty()) return fail(goal.error);
  TrueGeometry geometry(robot, problem.scene);

  // --- goal configuration
  auto t0 = std::chrono::steady_clock::now();
  Eigen::VectorXd start_goal_hand = r.start;
  start_goal_hand.tail(RobotModel::kHandJoints) = goal.hand;
  if (goal.posture) {
    r.goal = *goal.posture;
    r.ik.status = IkStatus::kOk;
    r.ik.q = r.goal;
  } else {
    IkOptions ik = o.ik;
    ik.seed = o.seed;
    ik.clearance = o.validity_margin;
    r.X_WP_goal = *goal.X_WP;
    r.ik = solve_ik(robot, geometry, r.X_WP_goal, goal.hand, r.start.head(n), ik);
    r.ik_ms = ms_since(t0);
    if (!r.ik.ok())
      return fail(std::string("goal IK: ") + to_string(r.ik.status) + " (" +
                  std::to_string(r.ik.attempts) + " tries, " + std::to_string(r.ik.converged) +
                  " reached the pose)");
    r.goal = r.ik.q;
  }
  if (!geometry.collision_free(r.goal, o.validity_margin))
    return fail("goal posture in collision (true geometry, margin " +
                std::to_string(o.validity_margin * 1e3) + " mm)");
  if (!geometry.collision_free(r.start, o.validity_margin))
    return fail("start posture in collision (true geometry, margin " +
                std::to_string(o.validity_margin * 1e3) + " mm)");
  // Hand first: the hand takes the goal's posture at the start arm posture, then the arm moves.
  const bool hand_moves = (goal.hand - r.start.tail(RobotModel::kHandJoints)).norm() > 0.0;
  if (hand_moves && !segment_valid(geometry, r.start, start_goal_hand, r.motion_resolution,
                                   o.validity_margin))
    return fail("the hand cannot take the goal's posture at the start (collision)");

  // --- planning in the arm joints, the hand at the goal's posture
  const QuietOmpl quiet;
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(n));
  ob::RealVectorBounds bounds(static_cast<unsigned>(n));
  for (int k = 0; k < n; ++k) {
    bounds.setLow(static_cast<unsigned>(k), robot.q_min[k]);
    bounds.setHigh(static_cast<unsigned>(k), robot.q_max[k]);
  }
  space->setBounds(bounds);
  // OMPL's resolution is a fraction of the space's extent; its metric is the Euclidean one.
  space->setLongestValidSegmentFraction(r.motion_resolution / space->getMaximumExtent());
  og::SimpleSetup ss(space);
  Eigen::VectorXd q = start_goal_hand;
  int checks = 0;
  ss.setStateValidityChecker([&](const ob::State* s) {
    const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int k = 0; k < n; ++k) q[k] = v[k];
    ++checks;
    return space->satisfiesBounds(s) && geometry.collision_free(q, o.validity_margin);
  });
  ob::ScopedState<> s0(space), s1(space);
  for (int k = 0; k < n; ++k) {
    s0[static_cast<unsigned>(k)] = r.start[k];
    s1[static_cast<unsigned>(k)] = r.goal[k];
  }
  ss.setStartAndGoalStates(s0, s1);
  ss.setPlanner(make_planner(planner, ss.getSpaceInformation()));
  ompl::RNG::setSeed(o.seed);  // the seeds of every RNG the planner and its samplers create
  t0 = std::chrono::steady_clock::now();
  ss.setup();
  const ob::PlannerStatus status = ss.solve(o.time_limit);
  r.planning_ms = ms_since(t0);
  r.validity_checks = checks;
  if (status != ob::PlannerStatus::EXACT_SOLUTION)
    return fail(std::string("planner: ") + status.asString() + " within " +
                std::to_string(o.time_limit) + " s");
  auto to_matrix = [&](const og::PathGeometric& path) {
    Eigen::MatrixXd m(dof, static_cast<Eigen::Index>(path.getStateCount()));
    for (size_t j = 0; j < path.getStateCount(); ++j) {
      const double* v = path.getState(static_cast<unsigned>(j))->as<ob::RealVectorStateSpace::StateType>()->values;
      m.col(static_cast<Eigen::Index>(j)) = start_goal_hand;
      for (int k = 0; k < n; ++k) m(k, static_cast<Eigen::Index>(j)) = v[k];
    }
    return m;
  };
  r.raw_path = to_matrix(ss.getSolutionPath());
  if (o.simplify) {
    t0 = std::chrono::steady_clock::now();
    ss.simplifySolution();
    r.simplification_ms = ms_since(t0);
  }
  r.validity_checks = checks;

  // --- timing
  t0 = std::chrono::steady_clock::now();
  const Eigen::MatrixXd path = to_matrix(ss.getSolutionPath());
  Eigen::MatrixXd waypoints(dof, path.cols() + (hand_moves ? 1 : 0));
  if (hand_moves) waypoints.col(0) = r.start;
  waypoints.rightCols(path.cols()) = path;
  // OMPL's path ends exactly at the goal state; the hand rows are the goal's already.
  r.path.emplace(std::move(waypoints), robot.omega_max, robot.alpha_max);
  r.samples = r.path->sample(o.sample_period);
  r.timing_ms = ms_since(t0);
  r.ok = true;
  return r;
}

}  // namespace hump
