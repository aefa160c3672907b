// The arm target posture NLP (8)–(11): derivatives against central finite differences at
// seeded random postures, IPOPT's derivative checker, and solves on ARoS's right arm (a
// reachable target, one out of reach, one inside an obstacle, the drink task's bottle grasp).
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string_view>
#include <type_traits>

#include "../support/ipopt_required.hpp"
#include "../support/property_env.hpp"
#include "../support/random_posture.hpp"
#include "hump/detail/bounce_posture.hpp"
#include "hump/plan/hand_posture.hpp"
#include "hump/plan/target_posture.hpp"
#include "hump/robot/aros.hpp"
#include "hump/scene/clearance.hpp"

namespace hump {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Object box(const char* name, Eigen::Vector3d centre, Eigen::Vector3d size, bool support = false) {
  Object o{name, Eigen::Isometry3d::Identity(), Box{size}, support};
  o.X_WO.translation() = centre;
  return o;
}
Object cylinder(const char* name, Eigen::Vector3d centre, double radius, double height) {
  Object o{name, Eigen::Isometry3d::Identity(), Cylinder{radius, height}, false};
  o.X_WO.translation() = centre;
  return o;
}

// A table (top at z = 0.9 m) with a few boxes and cylinders around the workspace.
Scene workspace_scene() {
  Scene s;
  s.objects.push_back(box("table", {-0.8, 0.0, 0.85}, {0.9, 2.0, 0.1}, true));
  s.objects.push_back(box("crate", {-0.65, -0.25, 0.98}, {0.12, 0.16, 0.16}));
  Object tilted = box("tilted", {-0.35, 0.75, 1.15}, {0.08, 0.2, 0.1});
  tilted.X_WO.linear() = Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 1, 0).normalized()).matrix();
  s.objects.push_back(tilted);
  s.objects.push_back(cylinder("can", {-0.55, 0.05, 0.96}, 0.04, 0.12));
  s.objects.push_back(cylinder("post", {-0.9, 0.55, 1.05}, 0.03, 0.3));
  return s;
}

// The drink task's table, bottles and cups (reference/experiments.md, section 3).
Scene drink_scene() {
  Scene s;
  s.objects.push_back(box("table", {-0.731, 0.004, 0.85}, {0.9, 2.0, 0.1}, true));
  s.objects.push_back(cylinder("juice", {-0.5999, 0.6758, 1.0019}, 0.0461, 0.1979));
  s.objects.push_back(cylinder("bottle_2", {-0.6001, 0.4763, 1.0019}, 0.0461, 0.1979));
  s.objects.push_back(cylinder("bottle_3", {-0.9741, 0.3488, 1.0019}, 0.0461, 0.1979));
  s.objects.push_back(cylinder("cup_1", {-0.500, 0.115, 0.9585}, 0.0403, 0.111));
  s.objects.push_back(cylinder("cup_2", {-0.910, 0.195, 0.9585}, 0.0403, 0.111));
  return s;
}

Eigen::Isometry3d random_pose_near_arm(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized())
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(-0.5, 0.4, 1.1) + 0.4 * Eigen::Vector3d(u(rng), u(rng), u(rng));
  return X;
}

// A posture of the right arm with the palm at about (−0.45, 0.35, 1.05) m, the hand pointing
// forward and to the left, its x axis up (found once by damped least squares from home).
Eigen::VectorXd reach_posture(const RobotModel& robot) {
  Eigen::VectorXd q = robot.home;
  const double arm_deg[7] = {-110.35, -82.41, 98.17, -89.29, -48.31, -48.31, 47.97};
  for (int k = 0; k < 7; ++k) q[k] = arm_deg[k] * kDeg;
  return q;
}

Eigen::Isometry3d palm_pose_at(const RobotModel& robot, const Eigen::VectorXd& q) {
  const Kinematics kin(robot);
  KinematicsData data = kin.make_data();
  kin.forward(q, data);
  return data.X_WF[kin.palm_frame()];
}

double cost(const Eigen::VectorXd& start, const Eigen::VectorXd& q, int n) {
  return (start.head(n) - q.head(n)).squaredNorm();
}

void print_measure(const char* what, const TargetPostureResult& r) {
  std::printf("[ measure  ] %s: status %s, %d rounds, %d iterations, solve %.1f ms, total "
              "%.1f ms, %d of %d pairs in the last solve\n",
              what, std::string(to_string(r.status)).c_str(), r.rounds, r.record.iterations, r.record.solve_ms,
              r.total_ms, r.active_pairs,
              r.record.constraints - TargetPostureProblem::kFirstClearanceRow);
}

// ---- Poses ----------------------------------------------------------------------------------

TEST(TargetPoses, PalmSitsBackAlongTheApproachAxis) {
  std::mt19937 rng(3);
  const Eigen::Isometry3d X_WT = random_pose_near_arm(rng);
  const Eigen::Isometry3d X_WP = palm_pose_for_target(X_WT, 0.0944);
  EXPECT_TRUE(X_WP.linear().isApprox(X_WT.linear(), 1e-15));
  EXPECT_TRUE(X_WP.translation().isApprox(
      X_WT.translation() - 0.0944 * X_WT.linear().col(2), 1e-15));
  EXPECT_TRUE(palm_pose_for_target(X_WT, 0.0).isApprox(X_WT, 1e-15));
}

TEST(TargetPoses, ApproachStartsAndRetreatEndsAlongTheTargetFrameDirection) {
  std::mt19937 rng(4);
  const Eigen::Isometry3d X_WT = random_pose_near_arm(rng);
  const LinearMotion approach{Eigen::Vector3d(0, 0.707, 0.707), 0.16};
  const Eigen::Vector3d offset = 0.16 * (X_WT.linear() * approach.direction_T.normalized());
  const Eigen::Isometry3d start = approach_start_pose(X_WT, approach);
  EXPECT_TRUE(start.translation().isApprox(X_WT.translation() - offset, 1e-14));
  EXPECT_TRUE(start.linear().isApprox(X_WT.linear(), 1e-15));
  const Eigen::Isometry3d end = retreat_end_pose(X_WT, approach);
  EXPECT_TRUE(end.translation().isApprox(X_WT.translation() + offset, 1e-14));
  EXPECT_THROW(approach_start_pose(X_WT, {Eigen::Vector3d::Zero(), 0.1}), std::invalid_argument);
  EXPECT_THROW(retreat_end_pose(X_WT, {Eigen::Vector3d::UnitZ(), -0.1}), std::invalid_argument);
}

TEST(TargetPoses, ArmReachOfAros) {
  EXPECT_NEAR(arm_reach(make_aros(ArmSide::kRight)), 0.390 + 0.374 + 0.280, 1e-15);
}

// ---- Clearance pairs ------------------------------------------------------------------------

TEST(TargetClearances, PairsByRole) {
  const RobotModel robot = make_aros(ArmSide::kRight);
  const Scene scene = drink_scene();
  const PlannerSettings settings;
  const ClearanceSet plain = make_target_clearances(robot, scene, {}, settings);
  const int spheres = static_cast<int>(plain.spheres().size());
  // Every sphere against 6 objects and the torso, and the hand (hand body, palm, fingers)
  // against the upper arm.
  int hand_side = 0, upper_arm = 0;
  for (const CollisionSphere& s : plain.spheres()) {
    upper_arm += s.link == "upper_arm";
    hand_side += s.link == "hand_body" || s.link == "palm" || (s.link[0] == 'f' && std::isdigit(s.link[1]));
  }
  ASSERT_GT(hand_side * upper_arm, 0);
  const int self_pairs = hand_side * upper_arm;
  EXPECT_EQ(plain.size(), spheres * 7 + self_pairs);
  for (const ClearancePair& p : plain.pairs()) {
    if (p.self()) {
      EXPECT_EQ(p.clearance, settings.self_clearance);
      EXPECT_EQ(plain.spheres()[p.other_sphere].link, "upper_arm");
      EXPECT_NE(plain.spheres()[p.sphere].link, "forearm");
      continue;
    }
    const Obstacle& o = plain.obstacles()[p.obstacle];
    EXPECT_EQ(p.clearance,
              o.kind == ObstacleKind::kBody ? settings.body_clearance : settings.obstacle_clearance);
  }

  TargetClearanceSpec grasp;
  grasp.target_object = "juice";
  grasp.grasping_target = true;
  const ClearanceSet grasping = make_target_clearances(robot, scene, grasp, settings);
  int hand_spheres = 0;
  for (const CollisionSphere& s : grasping.spheres())
    hand_spheres += s.link == "palm" || (s.link.size() > 1 && s.link[0] == 'f' && std::isdigit(s.link[1]));
  // Every sphere keeps a pair with the target: the hand's with clearance 0 (it may come near
  // but not into it), the arm's with the target clearance.
  EXPECT_EQ(grasping.size(), spheres * 7 + self_pairs);
  int target_pairs = 0, hand_pairs = 0;
  for (const ClearancePair& p : grasping.pairs()) {
    if (p.self() || grasping.obstacles()[p.obstacle].kind != ObstacleKind::kTarget) continue;
    ++target_pairs;
    const std::string& link = grasping.spheres()[p.sphere].link;
    const bool arm = link == "upper_arm" || link == "forearm" || link == "hand_body";
    EXPECT_EQ(p.clearance, arm ? settings.target_clearance : 0.0) << link;
    hand_pairs += !arm;
  }
  EXPECT_EQ(target_pairs, spheres);
  EXPECT_EQ(hand_pairs, hand_spheres);

  // Carrying the juice, resting it on the table: it is no obstacle, its spheres skip the table.
  TargetClearanceSpec place;
  place.held_object = "juice";
  place.held_spheres = cover_held_object(*scene.find_object("juice"),
                                         Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.09)),
                                         Kinematics(robot).palm_frame(), 1.25, 0.05);
  place.held_on_support = true;
  place.obstacle_clearance = 0.05;
  const ClearanceSet placing = make_target_clearances(robot, scene, place, settings);
  const int held = static_cast<int>(place.held_spheres.size());
  ASSERT_GT(held, 0);
  // (robot + held) × (5 objects + torso) − held × table, and the hand and the held object
  // against the upper arm.
  EXPECT_EQ(placing.size(), (spheres + held) * 6 - held + (hand_side + held) * upper_arm);
  for (const ClearancePair& p : placing.pairs()) {
    if (p.self()) continue;
    const Obstacle& o = placing.obstacles()[p.obstacle];
    EXPECT_NE(o.name, "juice");
    if (o.kind == ObstacleKind::kObject) {
      EXPECT_EQ(p.clearance, 0.05);
    }
    if (o.name == "table") {
      EXPECT_LT(p.sphere, spheres);
    }
  }
  TargetClearanceSpec bad;
  bad.target_object = "no such thing";
  EXPECT_THROW(make_target_clearances(robot, scene, bad, settings), std::invalid_argument);
}

// Carried near its support at given palm poses (a sideways place approach just above the
// table): the held spheres keep from the table no more than they have there, so those poses
// stay feasible, and ζ wherever the object is farther. Random postures, fixed seed.
TEST(TargetClearances, HeldObjectKeepsFromItsSupportOnlyWhatItHasAtTheGivenPoses) {
  const RobotModel robot = make_aros(ArmSide::kRight);
  const Scene scene = drink_scene();
  const PlannerSettings settings;
  const Kinematics kin(robot);
  KinematicsData d = kin.make_data();
  std::mt19937 rng(11);
  int limited = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd q(robot.dof());
    for (int j = 0; j < robot.dof(); ++j)
      q[j] = std::uniform_real_distribution<double>(robot.q_min[j], robot.q_max[j])(rng);
    kin.forward(q, d);
    TargetClearanceSpec carry;
    carry.held_object = "juice";
    carry.held_spheres = cover_held_object(*scene.find_object("juice"),
                                           Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.09)),
                                           kin.palm_frame(), 1.25, 0.05);
    carry.held_support_poses = {d.X_WF[kin.palm_frame()]};
    const ClearanceSet set = make_target_clearances(robot, scene, carry, settings);
    Eigen::VectorXd g(set.size());
    set.evaluate(d, g);
    const int robot_spheres = static_cast<int>(set.spheres().size() - carry.held_spheres.size());
    for (int k = 0; k < set.size(); ++k) {
      const ClearancePair& p = set.pairs()[k];
      if (p.self() || p.sphere < robot_spheres) continue;
      if (set.obstacles()[p.obstacle].name != "table") {
        EXPECT_EQ(p.clearance, settings.obstacle_clearance);
        continue;
      }
      EXPECT_LE(p.clearance, settings.obstacle_clearance);
      // Where the pose limits it, the pair holds at the pose with the 0.5 mm slack left.
      if (p.clearance < settings.obstacle_clearance) {
        ++limited;
        EXPECT_NEAR(g[k], 5e-4, 1e-12) << set.pair_name(k);
      } else {
        EXPECT_GE(g[k], 5e-4 - 1e-12) << set.pair_name(k);
      }
    }
  }
  EXPECT_GT(limited, 0);  // some postures hold the juice within ζ of the table, or into it
}

// ---- Derivatives ----------------------------------------------------------------------------

// Gradient and every Jacobian row against central differences, at random postures, hand
// postures, targets and expense factors; clearance rows whose sphere centre is inside or
// within 1 mm of an obstacle (where the distance is not smooth) are skipped.
TEST(TargetPostureProblem, DerivativesMatchCentralDifferences) {
  const RobotModel robot = make_aros(ArmSide::kRight);
  const Scene scene = workspace_scene();
  const int cases = test::property_cases(120);
  std::mt19937 rng(test::property_seed(31));
  std::uniform_real_distribution<double> weight(0.2, 3.0);
  const double h = 1e-6;
  long checked_rows = 0, skipped_rows = 0;
  for (int c = 0; c < cases; ++c) {
    const Eigen::VectorXd start = test::random_posture(robot, rng);
    const Eigen::VectorXd q = test::random_posture(robot, rng);
    PlannerSettings settings;
    settings.lambda = Eigen::VectorXd::NullaryExpr(robot.dof(), [&] { return weight(rng); });
    TargetClearanceSpec spec;
    spec.target_object = "can";
    spec.grasping_target = c % 2 == 0;
    TargetPostureProblem problem(robot, start, q.tail(RobotModel::kHandJoints),
                                 random_pose_near_arm(rng),
                                 make_target_clearances(robot, scene, spec, settings), settings);
    const int n = problem.num_variables(), m = problem.num_constraints();
    ASSERT_EQ(n, robot.arm_dof());
    const Eigen::VectorXd x = q.head(n);
    problem.new_point(x);
    const double f = problem.objective();
    Eigen::VectorXd grad(n), g(m), values(static_cast<Eigen::Index>(m) * n);
    problem.gradient(grad);
    problem.constraints(g);
    problem.jacobian_values(values);
    const Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> J(
        values.data(), m, n);
    EXPECT_NEAR(f, (settings.lambda.head(n).array() * (x - start.head(n)).array().square()).sum(),
                1e-12);

    // Which clearance rows are smooth here.
    std::vector<bool> smooth(static_cast<size_t>(m), true);
    const ClearanceSet& set = problem.clearances();
    for (int k = 0; k < set.size(); ++k) {
      const ClearancePair& p = set.pairs()[k];
      const double centre_distance = g[TargetPostureProblem::kFirstClearanceRow + k] +
                                     set.spheres()[p.sphere].radius + p.clearance;
      smooth[TargetPostureProblem::kFirstClearanceRow + k] = centre_distance > 1e-3;
    }

    Eigen::MatrixXd J_fd(m, n);
    Eigen::VectorXd g_plus(m), g_minus(m);
    for (int i = 0; i < n; ++i) {
      Eigen::VectorXd xp = x, xm = x;
      xp[i] += h;
      xm[i] -= h;
      problem.new_point(xp);
      const double f_plus = problem.objective();
      problem.constraints(g_plus);
      problem.new_point(xm);
      const double f_minus = problem.objective();
      problem.constraints(g_minus);
      EXPECT_NEAR(grad[i], (f_plus - f_minus) / (2 * h), 1e-6 * (1 + std::abs(grad[i])))
          << "case " << c << " joint " << i;
      J_fd.col(i) = (g_plus - g_minus) / (2 * h);
    }
    for (int r = 0; r < m; ++r) {
      if (!smooth[static_cast<size_t>(r)]) {
        ++skipped_rows;
        continue;
      }
      ++checked_rows;
      for (int i = 0; i < n; ++i)
        ASSERT_NEAR(J(r, i), J_fd(r, i), 1e-6 * (1 + std::abs(J(r, i))))
            << "case " << c << " row " << r << " (" << problem.constraint_name(r) << ") joint "
            << i;
    }
  }
  // The check must have covered (nearly) everything, not skipped its way to a pass.
  EXPECT_GT(checked_rows, 20 * skipped_rows);
}

TEST(TargetPostureProblem, StructureBoundsAndNames) {
  const RobotModel robot = make_aros(ArmSide::kRight);
  PlannerSettings settings;
  const ClearanceSet set = make_target_clearances(robot, workspace_scene(), {}, settings);
  TargetPostureProblem problem(robot, robot.home, robot.home.tail(4),
                               palm_pose_at(robot, robot.home), set, settings);
  const int n = problem.num_variables(), m = problem.num_constraints();
  EXPECT_EQ(m, 4 + set.size());
  const SparsityPattern p = problem.jacobian_structure();
  EXPECT_EQ(p.nonzeros(), m * n);
  Eigen::VectorXd xl(n), xu(n), gl(m), gu(m);
  problem.bounds(xl, xu, gl, gu);
  EXPECT_TRUE(xl.isApprox((robot.q_min.head(n).array() + settings.limit_margin).matrix()));
  EXPECT_TRUE(xu.isApprox((robot.q_max.head(n).array() - settings.limit_margin).matrix()));
  EXPECT_NEAR(gu[0], settings.position_tolerance / std::sqrt(3.0), 1e-18);
  EXPECT_EQ(gu[TargetPostureProblem::kOrientationRow], settings.orientation_tolerance);
  EXPECT_EQ(gl[TargetPostureProblem::kFirstClearanceRow], settings.target_clearance_margin);
  EXPECT_GT(settings.target_clearance_margin, 0.0);
  for (int r = 0; r < m; ++r) EXPECT_FALSE(problem.constraint_name(r).empty()) << r;
  EXPECT_EQ(problem.constraint_name(1), "palm position y");
  EXPECT_NE(problem.constraint_name(m - 1).find("clearance "), std::string::npos);
  // At the posture the target came from, the pose rows are zero.
  problem.new_point(robot.home.head(n));
  Eigen::VectorXd g(m);
  problem.constraints(g);
  EXPECT_LT(g.head<4>().cwiseAbs().maxCoeff(), 1e-12);
}

TEST(TargetPostureProblem, RejectsMalformedInput) {
  const RobotModel robot = make_aros(ArmSide::kRight);
  const PlannerSettings settings;
  const Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const ClearanceSet none{{}, {}};
  EXPECT_THROW(TargetPostureProblem(robot, robot.home.head(7), robot.home.tail(4), X, none,
                                    settings),
               std::invalid_argument);
  EXPECT_THROW(TargetPostureProblem(robot, robot.home, robot.home.tail(3), X, none, settings),
               std::invalid_argument);
  PlannerSettings negative = settings;
  negative.lambda = Eigen::VectorXd::Ones(robot.dof());
  negative.lambda[2] = -1.0;
  EXPECT_THROW(TargetPostureProblem(robot, robot.home, robot.home.tail(4), X, none, negative),
               std::invalid_argument);
  PlannerSettings wrong_size = settings;
  wrong_size.lambda = Eigen::VectorXd::Ones(5);
  EXPECT_THROW(TargetPostureProblem(robot, robot.home, robot.home.tail(4), X, none, wrong_size),
               std::invalid_argument);
  EXPECT_THROW(solve_target_posture({}, settings), std::invalid_argument);
  TargetPostureRequest short_guess;
  short_guess.robot = &robot;
  short_guess.start = robot.home;
  short_guess.hand = robot.home.tail(4);
  short_guess.initial_arm = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(solve_target_posture(short_guess, settings), std::invalid_argument);
}

// ---- Solves ---------------------------------------------------------------------------------

TargetPostureRequest reach_request(const RobotModel& robot, const Scene& scene,
                                   const PlannerSettings& settings) {
  TargetPostureRequest r;
  r.robot = &robot;
  r.start = robot.home;
  r.hand = robot.home.tail(RobotModel::kHandJoints);
  r.X_WP = palm_pose_at(robot, reach_posture(robot));
  r.clearances = make_target_clearances(robot, scene, {}, settings);
  r.phase = "transport";
  return r;
}

TEST(SolveTargetPosture, IpoptDerivativeCheckerFindsNothing) {
  HUMP_SKIP_WITHOUT_IPOPT();
  const RobotModel robot = make_aros(ArmSide::kRight);
  PlannerSettings settings;
  TargetPostureRequest request = reach_request(robot, workspace_scene(), settings);
  TargetPostureProblem problem(robot, request.start, request.hand, request.X_WP,
                               request.clearances, settings);
  SolverOptions options = settings.target_solver;
  options.derivative_test = true;
  options.max_iterations = 5;
  const SolveResult r = solve_ipopt(problem, options);
  EXPECT_TRUE(r.derivative_errors.empty())
      << r.derivative_errors.size() << " flagged, first: " << r.derivative_errors.front();
}

TEST(SolveTargetPosture, ReachesATargetInFront) {
  const RobotModel robot = make_aros(ArmSide::kRight);
  const Scene scene = workspace_scene();
  const PlannerSettings settings;
  const TargetPostureRequest request = reach_request(robot, scene, settings);
  const TargetPostureResult r = solve_target_posture(request, settings);
  print_measure("reach (-0.45, 0.35, 1.05)", r);
  ASSERT_EQ(r.status, TargetPostureStatus::kOk) << r.message;
  ASSERT_TRUE(r.posture.has_value());
  const Eigen::VectorXd& q = *r.posture;
  const int n = robot.arm_dof();
  ASSERT_EQ(q.size(), robot.dof());
  EXPECT_TRUE(q.tail(4) == request.hand) << "the hand posture is fixed";

  // Pose, independently of the problem class.
  const Eigen::Isometry3d X_WP = palm_pose_at(robot, q);
  EXPECT_LE((X_WP.translation() - request.X_WP.translation()).norm(),
            settings.position_tolerance + 2e-6);
  EXPECT_LE((X_WP.linear().col(0) - request.X_WP.linear().col(0)).squaredNorm() +
                (X_WP.linear().col(2) - request.X_WP.linear().col(2)).squaredNorm(),
            settings.orientation_tolerance + 1e-6);
  // Limits with the margin.
  for (int k = 0; k < n; ++k) {
    EXPECT_GE(q[k], robot.q_min[k] + settings.limit_margin - 1e-12) << k;
    EXPECT_LE(q[k], robot.q_max[k] - settings.limit_margin + 1e-12) << k;
  }
  // Clearances, against the scene's signed distances directly.
  const Kinematics kin(robot);
  KinematicsData data = kin.make_data();
  kin.forward(q, data);
  for (const ClearancePair& p : request.clearances.pairs()) {
    if (p.self()) continue;  // checked through evaluate() below
    const CollisionSphere& s = request.clearances.spheres()[p.sphere];
    const Obstacle& o = request.clearances.obstacles()[p.obstacle];
    EXPECT_GE(signed_distance(o.shape, o.X_WO, sphere_center(data, s)).distance - s.radius,
              p.clearance - 1e-6);
  }
  // The posture the target came from is feasible too, so the optimum costs no more.
  const Eigen::VectorXd source = reach_posture(robot);
  Eigen::VectorXd g_source(request.clearances.size());
  kin.forward(source, data);
  request.clearances.evaluate(data, g_source);
  ASSERT_GE(g_source.minCoeff(), 0.0) << "the source posture should clear the scene";
  EXPECT_LE(cost(request.start, q, n), cost(request.start, source, n) + 1e-9);
  EXPECT_NEAR(r.record.objective, cost(request.start, q, n), 1e-6);
  EXPECT_GT(r.record.iterations, 0);
  EXPECT_EQ(r.record.phase, "transport");
  EXPECT_TRUE(r.message.empty());
}

TEST(SolveTargetPosture, WeightsShiftTheMotionBetweenJoints) {
  const RobotModel robot = make_aros(ArmSide::kRight);
  const Scene scene = workspace_scene();
  PlannerSettings settings;
  const TargetPostureResult plain =
      solve_target_posture(reach_request(robot, scene, settings), settings);
  ASSERT_TRUE(plain.ok()) << plain.message;
  // Make the shoulder's first joint 50 times as expensive: it must move less.
  settings.lambda = Eigen::VectorXd::Ones(robot.dof());
  settings.lambda[0] = 50.0;
  const TargetPostureResult heavy =
      solve_target_posture(reach_request(robot, scene, settings), settings);
  ASSERT_TRUE(heavy.ok()) << heavy.message;
  EXPECT_LT(std::abs((*heavy.posture)[0] - robot.home[0]),
            std::abs((*plain.posture)[0] - robot.home[0]));
}

TEST(SolveTargetPosture, TargetBeyondReachIsUnreachableWithoutSolving) {
  const RobotModel robot = make_aros(ArmSide::kRight);
  const PlannerSettings settings;
  TargetPostureRequest request = reach_request(robot, workspace_scene(), settings);
  request.X_WP.translation() = Eigen::Vector3d(-2.0, 0.39, 1.5);  // 2 m ahead of the shoulder
  const TargetPostureResult r = solve_target_posture(request, settings);
  print_measure("2 m away", r);
  EXPECT_EQ(r.status, TargetPostureStatus::kUnreachable);
  EXPECT_FALSE(r.posture.has_value());
  EXPECT_EQ(r.record.iterations, 0);
  EXPECT_NE(r.message.find("reaches 1.044 m"), std::string::npos) << r.message;
}

TEST(SolveTargetPosture, TargetWithinReachButOutsideTheJointRangeIsUnreachable) {
  const RobotModel robot = make_aros(ArmSide::kRight);
  const PlannerSettings settings;
  TargetPostureRequest request = reach_request(robot, Scene{}, settings);
  // Within the reach sphere, but the palm would have to point back into the shoulder.
  const Kinematics kin(robot);
  KinematicsData data = kin.make_data();
  kin.forward(robot.home, data);
  const Eigen::Vector3d shoulder = kin.point(data, kShoulder);
  request.X_WP.translation() = shoulder + Eigen::Vector3d(0.0, 0.5, 0.0);
  request.X_WP.linear() = Eigen::Matrix3d::Identity();
  request.X_WP.linear().col(2) = -Eigen::Vector3d::UnitY();  // z_H toward the shoulder
  request.X_WP.linear().col(0) = Eigen::Vector3d::UnitZ();
  request.X_WP.linear().col(1) = Eigen::Vector3d::UnitX();
  const TargetPostureResult r = solve_target_posture(request, settings);
  print_measure("pointing back at the shoulder", r);
  EXPECT_EQ(r.status, TargetPostureStatus::kUnreachable) << r.message;
  EXPECT_FALSE(r.posture.has_value());
  EXPECT_FALSE(r.message.empty());
}

TEST(SolveTargetPosture, TargetInsideAnObstacleIsACollision) {
  const RobotModel robot = make_aros(ArmSide::kRight);
  const PlannerSettings settings;
  Scene scene = workspace_scene();
  const Eigen::Isometry3d X_WP = palm_pose_at(robot, reach_posture(robot));
  scene.objects.push_back(box("block", X_WP.translation(), {0.12, 0.12, 0.12}));
  const TargetPostureRequest request = reach_request(robot, scene, settings);
  const TargetPostureResult r = solve_target_posture(request, settings);
  print_measure("inside a block", r);
  EXPECT_EQ(r.status, TargetPostureStatus::kCollision) << r.message;
  EXPECT_FALSE(r.posture.has_value());
  EXPECT_NE(r.message.find("block"), std::string::npos) << r.message;
  // One truth: the message names the status of the solve the record describes (it named the
  // first try's "max_iterations" while the record held the last try's "infeasible").
  EXPECT_NE(r.message.find("solver status " + std::string(to_string(r.record.status))),
            std::string::npos)
      << r.message << " / record: " << to_string(r.record.status);
}

// An obstacle far from the start posture but where the arm would end up without it: the
// first solve (pairs near the start only) runs into it, the next one includes its pairs.
TEST(SolveTargetPosture, PairsFarFromTheStartJoinWhenTheAnswerComesNear) {
  const RobotModel robot = make_aros(ArmSide::kRight);
  const PlannerSettings settings;
  Scene scene = workspace_scene();
  const TargetPostureResult free = solve_target_posture(reach_request(robot, scene, settings),
                                                        settings);
  ASSERT_TRUE(free.ok()) << free.message;
  const Kinematics kin(robot);
  KinematicsData data = kin.make_data();
  kin.forward(*free.posture, data);
  Object ball{"ball", Eigen::Isometry3d::Identity(), Sphere{0.04}, false};
  ball.X_WO.translation() = kin.point(data, kElbow) + Eigen::Vector3d(0.0, 0.0, -0.09);
  scene.objects.push_back(ball);
  kin.forward(robot.home, data);
  ASSERT_GT((kin.point(data, kElbow) - ball.X_WO.translation()).norm(), 0.25)
      << "the ball should be far from the start posture";

  const TargetPostureRequest request = reach_request(robot, scene, settings);
  const TargetPostureResult r = solve_target_posture(request, settings);
  print_measure("ball under the elbow", r);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_GE(r.rounds, 2);
  EXPECT_GE(r.check.min_clearance, -1e-6);
  EXPECT_GT(r.record.objective, free.record.objective) << "the detour costs something";
  // Independently: every pair of the request holds at the answer, with the margin — also
  // the pairs left out of the solves (regression: they were only required to be ≥ 0, and a
  // transport ended 3.6 mm off the torso with a 9.8 mm margin asked for).
  Eigen::VectorXd g(request.clearances.size());
  kin.forward(*r.posture, data);
  request.clearances.evaluate(data, g);
  EXPECT_GE(g.minCoeff(), settings.target_clearance_margin - 1e-6);
  PlannerSettings wide = settings;
  wide.target_clearance_margin = 0.02;
  const TargetPostureResult w = solve_target_posture(reach_request(robot, scene, wide), wide);
  ASSERT_TRUE(w.ok()) << w.message;
  kin.forward(*w.posture, data);
  request.clearances.evaluate(data, g);
  EXPECT_GE(g.minCoeff(), wide.target_clearance_margin - 1e-6);
}

// The drink task's pick: a horizontal power grasp of the juice bottle (z_H ≈ −x, x_H ≈ +z).
TEST(SolveTargetPosture, GraspsTheDrinkBottleFromTheSide) {
  const RobotModel robot = make_aros(ArmSide::kRight);
  const Scene scene = drink_scene();
  const PlannerSettings settings;
  const Object& juice = *scene.find_object("juice");
  GraspSpec spec;
  spec.X_OG.linear().col(0) = Eigen::Vector3d::UnitZ();
  spec.X_OG.linear().col(1) = Eigen::Vector3d::UnitY();
  spec.X_OG.linear().col(2) = -Eigen::Vector3d::UnitX();
  const PowerGrasp grasp = plan_power_grasp(robot, grasp_width(juice, spec), settings);
  const Eigen::Isometry3d X_WG = juice.X_WO * spec.X_OG;

  TargetPostureRequest request;
  request.robot = &robot;
  request.start = robot.home;
  request.hand = grasp.grasp;
  request.X_WP = palm_pose_for_target(X_WG, grasp.palm_distance);
  TargetClearanceSpec clear;
  clear.target_object = "juice";
  clear.grasping_target = true;
  request.clearances = make_target_clearances(robot, scene, clear, settings);
  request.phase = "approach";
  const TargetPostureResult r = solve_target_posture(request, settings);
  print_measure("drink bottle grasp", r);
  ASSERT_EQ(r.status, TargetPostureStatus::kOk) << r.message;
  const Eigen::Isometry3d X_WP = palm_pose_at(robot, *r.posture);
  EXPECT_LE((X_WP.translation() - request.X_WP.translation()).norm(), 1e-3 + 2e-6);
  EXPECT_GT(X_WP.linear().col(2).dot(-Eigen::Vector3d::UnitX()), 0.99);
  EXPECT_GT(X_WP.linear().col(0).dot(Eigen::Vector3d::UnitZ()), 0.99);

  // The fingers close around the bottle: their spheres are nearer to it than any clearance
  // would allow, which the full pair set (hand included) rejects.
  TargetClearanceSpec strict = clear;
  strict.grasping_target = false;
  const ClearanceSet all = make_target_clearances(robot, scene, strict, settings);
  const Kinematics kin(robot);
  KinematicsData data = kin.make_data();
  kin.forward(*r.posture, data);
  Eigen::VectorXd g(all.size());
  all.evaluate(data, g);
  double nearest_finger = 1.0;
  for (int k = 0; k < all.size(); ++k) {
    const ClearancePair& p = all.pairs()[k];
    if (p.self() || all.obstacles()[p.obstacle].name != "juice") continue;
    if (all.spheres()[p.sphere].link[0] == 'f')
      nearest_finger = std::min(nearest_finger, g[k] + p.clearance);
  }
  EXPECT_LT(nearest_finger, settings.target_clearance);
  EXPECT_LT(g.minCoeff(), 0.0);
}

// One spelling of a failed solve in both posture NLPs, snake_case like every status, and one
// return type of to_string for every status and kind.
TEST(TargetPostureStatus, SpellsAFailedSolveAsTheBouncePostureDoes) {
  EXPECT_EQ(to_string(TargetPostureStatus::kSolverFailed), "solver_failed");
  EXPECT_EQ(to_string(TargetPostureStatus::kSolverFailed), to_string(BounceStatus::kSolverFailed));
  static_assert(std::is_same_v<decltype(to_string(TargetPostureStatus::kOk)), std::string_view>);
  static_assert(std::is_same_v<decltype(to_string(BounceStatus::kOk)), std::string_view>);
  static_assert(std::is_same_v<decltype(to_string(MovementType::kMove)), std::string_view>);
  static_assert(std::is_same_v<decltype(to_string(SolveStatus::kSolved)), std::string_view>);
  static_assert(std::is_same_v<decltype(to_string(PhaseKind::kDirect)), std::string_view>);
}

}  // namespace
}  // namespace hump
