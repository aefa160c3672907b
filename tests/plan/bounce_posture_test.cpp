// The bounce posture NLP (17)–(20): variable maps per movement type, derivatives against
// central differences and IPOPT's checker, the folded joint-limit bounds, and ARoS's right arm
// avoiding a box that its direct movement sweeps through.
#include "hump/detail/bounce_posture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <random>

#include "hump/detail/collision_set.hpp"
#include "hump/detail/phase_check.hpp"
#include "hump/robot/aros.hpp"
#include "hump/trajectory/timing.hpp"

#include "../support/ipopt_required.hpp"

namespace hump {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const Eigen::VectorXd kUnbounded = Eigen::VectorXd::Constant(11, 1e9);

Eigen::VectorXd degrees(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x * kDeg;
  return v;
}

Object make_object(const std::string& name, const Shape& shape, const Eigen::Vector3d& p_W) {
  Object o{name, Eigen::Isometry3d::Identity(), shape, false};
  o.X_WO.translation() = p_W;
  return o;
}

// ARoS's right arm sweeping its hand sideways in front of it, 50° of shoulder joint 2: from
// the palm at about (−0.55, 0.48, 1.10) m to (−0.55, 0.30, 1.10) m (the demo's reach). A 5 cm
// box at (−0.58, 0.43, 1.10) m sits in the hand's way, clear of both end postures; a table
// (top at z = 0.85 m), a bottle and a ball stand around, clear of the whole direct movement.
struct Sweep {
  RobotModel robot = make_aros(ArmSide::kRight);
  Kinematics kin{robot};
  Scene scene;
  Eigen::VectorXd q_start, q_target;
  int steps = 0;
  double duration = 0.0;

  explicit Sweep(bool with_box = true) {
    q_target = degrees({-97.4, -85.5, 92.8, -85.6, -50.9, -41.7, 48.0, 0, 30, 30, 30});
    q_start = q_target;
    q_start[1] += 50.0 * kDeg;
    scene.objects.push_back(make_object("table", Box{{0.9, 2.0, 0.1}}, {-0.8, 0.2, 0.80}));
    scene.objects.back().support = true;
    scene.objects.push_back(make_object("bottle", Cylinder{0.035, 0.2}, {-0.80, 0.70, 0.95}));
    scene.objects.push_back(make_object("ball", Sphere{0.05}, {-0.30, 0.85, 1.30}));
    if (with_box)
      scene.objects.push_back(make_object("box", Box{{0.05, 0.05, 0.05}}, {-0.58, 0.43, 1.10}));
    const Phase untimed =
        Phase::direct(JointState::at_rest(q_start), JointState::at_rest(q_target), 1.0);
    TimingOptions t;
    t.q_min = robot.q_min;
    t.q_max = robot.q_max;
    t.lambda = Eigen::VectorXd::Ones(robot.dof());
    t.omega_max = robot.omega_max;
    t.alpha_max = robot.alpha_max;
    const TimingResult timing = compute_timing(untimed, t);
    steps = timing.steps;
    duration = timing.final_duration;
  }

  Phase direct() const {
    return Phase::direct(JointState::at_rest(q_start), JointState::at_rest(q_target), duration);
  }
  ClearanceSet clearances(double obstacle_clearance = 0.02) const {
    ClearanceSet set(make_collision_spheres(robot, kin), scene_obstacles(scene, robot, "", true));
    set.add_pairs(ObstacleKind::kObject, obstacle_clearance);
    set.add_pairs(ObstacleKind::kBody, 0.02);
    return set;
  }
  BounceSpec spec(MovementType type = MovementType::kMove) const {
    return make_bounce_spec(robot, PlannerSettings{}, type, q_start, steps);
  }
};

SolverOptions bounce_options() { return PlannerSettings{}.bounce_solver; }

// Uniform in [lo, hi] per entry, or exactly at an end with probability 1/4 each: the bounds'
// corners are where the screening bound is tightest.
Eigen::VectorXd random_within(const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                              std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::VectorXd y(lo.size());
  for (Eigen::Index j = 0; j < lo.size(); ++j) {
    const double r = u(rng);
    y[j] = r < 0.25 ? lo[j] : r < 0.5 ? hi[j] : lo[j] + u(rng) * (hi[j] - lo[j]);
  }
  return y;
}

Eigen::MatrixXd dense_jacobian(BouncePostureProblem& p) {
  const SparsityPattern s = p.jacobian_structure();
  Eigen::VectorXd values(s.nonzeros());
  p.jacobian_values(values);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(p.num_constraints(), p.num_variables());
  for (int e = 0; e < s.nonzeros(); ++e) J(s.rows[e], s.cols[e]) += values[e];
  return J;
}

// ---------------------------------------------------------------------------------------------

TEST(BounceVariables, FollowTheMovementType) {
  const RobotModel m = make_aros(ArmSide::kRight);
  Eigen::VectorXd q0 = m.home;
  q0[m.spread_index()] = 0.3;
  const Eigen::VectorXd y = Eigen::VectorXd::LinSpaced(11, 0.1, 1.1);

  const BounceVariables move = bounce_variables(m, MovementType::kMove, q0);
  ASSERT_EQ(move.variables(), 11);
  EXPECT_TRUE(move.posture(y).isApprox(y, 0.0));

  const BounceVariables place = bounce_variables(m, MovementType::kPlace, q0);
  ASSERT_EQ(place.variables(), 7);
  const Eigen::VectorXd b_place = place.posture(y.head(7));
  EXPECT_TRUE(b_place.head(7).isApprox(y.head(7), 0.0));
  EXPECT_TRUE(b_place.tail(4) == q0.tail(4));  // the hand holds: θ_b,hand = θ₀,hand

  const BounceVariables pick = bounce_variables(m, MovementType::kPick, q0);
  ASSERT_EQ(pick.variables(), 8);
  EXPECT_EQ(pick.names.back(), "fingers");
  const Eigen::VectorXd b_pick = pick.posture(y.head(8));
  EXPECT_TRUE(b_pick.head(7).isApprox(y.head(7), 0.0));
  EXPECT_EQ(b_pick[m.spread_index()], 0.0);  // θ_b,8 = 0 whatever θ₀'s spread
  for (int f = 0; f < 3; ++f) EXPECT_EQ(b_pick[m.finger_index(f)], y[7]);
}

TEST(BouncePostureProblem, DerivativesMatchCentralDifferences) {
  const Sweep sw;
  const ClearanceSet set = sw.clearances();
  std::mt19937 rng(4242);
  int checked = 0, kinks = 0;
  for (MovementType type : {MovementType::kMove, MovementType::kPick, MovementType::kPlace}) {
    BouncePostureProblem p(sw.kin, set, sw.direct(), sw.spec(type));
    ASSERT_EQ(p.setup(), BounceSetup::kOk) << p.setup_message();
    const int n = p.num_variables(), m = p.num_constraints();
    ASSERT_GT(m, 500);
    Eigen::VectorXd g(m), gp(m), gm(m), gp2(m), gm2(m), grad(n);
    const int trials = type == MovementType::kMove ? 100 : 30;
    for (int trial = 0; trial < trials; ++trial) {
      const Eigen::VectorXd y = random_within(p.lower(), p.upper(), rng);
      p.new_point(y);
      p.gradient(grad);
      p.constraints(g);
      const Eigen::MatrixXd J = dense_jacobian(p);
      // The constraint values are the clearance set's g at the composite posture.
      const Eigen::VectorXd theta_b = p.bounce_posture(y);
      KinematicsData data = sw.kin.make_data();
      Eigen::VectorXd all(set.size());
      for (int r = 0; r < m; ++r) {
        const BounceConstraint& c = p.screened()[static_cast<size_t>(p.working_set()[r])];
        sw.kin.forward(p.composite(c.sample, theta_b), data);
        set.evaluate(data, all);
        ASSERT_NEAR(g[r], all[c.pair], 1e-14);
        if (r > 20) break;  // a sample of rows is enough for the values
      }
      for (int j = 0; j < n; ++j) {
        const double h = 1e-6;
        Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
        e[j] = h;
        p.new_point(y + e);
        const double fp = p.objective();
        p.constraints(gp);
        p.new_point(y - e);
        const double fm = p.objective();
        p.constraints(gm);
        p.new_point(y + 2.0 * e);
        p.constraints(gp2);
        p.new_point(y - 2.0 * e);
        p.constraints(gm2);
        EXPECT_NEAR(grad[j], (fp - fm) / (2 * h), 1e-6 * (1.0 + std::abs(grad[j])));
        for (int r = 0; r < m; ++r) {
          const double fd = (gp[r] - gm[r]) / (2 * h);
          const double fd2 = (gp2[r] - gm2[r]) / (4 * h);
          // A signed distance is not differentiable on its medial surfaces: where the two
          // step sizes disagree the difference straddles one; count those, check the rest.
          if (std::abs(fd - fd2) > 1e-6) {
            ++kinks;
            continue;
          }
          ++checked;
          ASSERT_NEAR(J(r, j), fd, 1e-6 * (1.0 + std::abs(fd)))
              << to_string(type) << " trial " << trial << " " << p.constraint_name(r)
              << " variable " << j;
        }
      }
    }
  }
  std::cout << "[bounce] derivatives: " << checked << " entries checked, " << kinks
            << " straddling a kink\n";
  EXPECT_GT(checked, 500000);
  EXPECT_LT(kinks, checked / 1000) << kinks << " kinks of " << checked;
}

TEST(BouncePostureProblem, JacobianStructureCoversOnlyTheJointsThatMoveTheSphere) {
  const Sweep sw;
  const ClearanceSet set = sw.clearances();
  BouncePostureProblem p(sw.kin, set, sw.direct(), sw.spec());
  const SparsityPattern s = p.jacobian_structure();
  std::vector<int> per_row(static_cast<size_t>(p.num_constraints()), 0);
  for (int e = 0; e < s.nonzeros(); ++e) ++per_row[static_cast<size_t>(s.rows[e])];
  for (int r = 0; r < p.num_constraints(); ++r) {
    const BounceConstraint& c = p.screened()[static_cast<size_t>(p.working_set()[r])];
    const std::string& link = set.spheres()[set.pairs()[c.pair].sphere].link;
    // Upper-arm spheres hang on joints 1–3 (the elbow is frame 3's origin); finger spheres on
    // the whole arm, the spread (not F3's) and their own flexion.
    if (link == "upper_arm") {
      EXPECT_EQ(per_row[r], 3) << p.constraint_name(r);
    }
    if (link == "f3_distal") {
      EXPECT_EQ(per_row[r], 8) << p.constraint_name(r);
    }
    if (link == "f1_distal") {
      EXPECT_EQ(per_row[r], 9) << p.constraint_name(r);
    }
  }
}

TEST(BouncePostureProblem, IpoptDerivativeCheckerIsClean) {
  HUMP_SKIP_WITHOUT_IPOPT();
  const Sweep sw;
  const ClearanceSet set = sw.clearances();
  for (MovementType type : {MovementType::kMove, MovementType::kPick}) {
    BouncePostureProblem p(sw.kin, set, sw.direct(), sw.spec(type));
    // Check at an interior point away from θ₀ so that every constraint row is exercised.
    p.set_start(p.least_cost() + 0.05 * Eigen::VectorXd::Ones(p.num_variables()));
    SolverOptions o = bounce_options();
    o.derivative_test = true;
    o.max_iterations = 2;
    const SolveResult r = solve_ipopt(p, o);
    EXPECT_TRUE(r.derivative_errors.empty())
        << r.derivative_errors.size() << " flagged, first: " << r.derivative_errors.front();
  }
}

// ---------------------------------------------------------------------------------------------
// (18) ∩ (20) folded into bounds.

TEST(BouncePostureProblem, FoldedBoundsAreExactlyTheJointLimitsAtEverySample) {
  const RobotModel m = make_aros(ArmSide::kRight);
  const Kinematics kin(m);
  const ClearanceSet none(make_collision_spheres(m, kin), {});
  // Joint 4 ends 2° inside its 10° maximum (outside the 1° margin, which then applies);
  // joint 2 starts 0.5° from its −95° minimum (inside the margin, which then relaxes); the
  // end velocity of joint 1 makes it overshoot its target.
  Eigen::VectorXd q0 = m.home,
                  q1 = degrees({-97.4, -85.5, 92.8, 8.0, -50.9, -41.7, 48.0, 0, 30, 30, 30});
  q0[1] = -94.5 * kDeg;
  JointState target = JointState::at_rest(q1);
  target.qd[0] = -0.2;
  std::mt19937 rng(99);
  for (double t_b : {0.3, 0.5, 0.7}) {
    const Phase direct = Phase::direct(JointState::at_rest(q0), target, 4.0);
    BounceSpec spec = make_bounce_spec(m, PlannerSettings{}, MovementType::kMove, q0, 12);
    spec.t_b = t_b;
    const BouncePostureProblem p(kin, none, direct, spec);
    ASSERT_EQ(p.setup(), BounceSetup::kOk) << p.setup_message();
    double s_max = 0.0;
    for (int j = 0; j < p.samples(); ++j) s_max = std::max(s_max, p.shape(j));
    if (t_b != 0.5) {
      EXPECT_GT(s_max, 1.0) << "t_b " << t_b;
    }  // the general case matters
    // Within [L, U] up to rounding (a bound met exactly may land an ulp outside).
    const auto within = [&](const Eigen::VectorXd& theta_b, int k) {
      const double lo = p.limit_lower()[k] - 1e-12, hi = p.limit_upper()[k] + 1e-12;
      if (theta_b[k] < lo || theta_b[k] > hi) return false;
      for (int j = 0; j < p.samples(); ++j) {
        const double q = p.composite(j, theta_b)[k];
        if (q < lo || q > hi) return false;
      }
      return true;
    };
    for (int trial = 0; trial < 200; ++trial) {
      const Eigen::VectorXd theta_b = p.bounce_posture(random_within(p.lower(), p.upper(), rng));
      for (int k = 0; k < m.dof(); ++k) {
        ASSERT_TRUE(within(theta_b, k)) << "joint " << k + 1 << " t_b " << t_b;
        EXPECT_GE(theta_b[k], m.q_min[k] - 1e-12);
        EXPECT_LE(theta_b[k], m.q_max[k] + 1e-12);
      }
    }
    // Just outside either bound, some sample (or θ_b itself, for (20)) is out.
    for (int k = 0; k < m.dof(); ++k) {
      Eigen::VectorXd theta_b = p.bounce_posture(p.least_cost());
      theta_b[k] = p.posture_lower()[k] - 1e-6;
      EXPECT_FALSE(within(theta_b, k)) << "joint " << k + 1 << " below, t_b " << t_b;
      theta_b[k] = p.posture_upper()[k] + 1e-6;
      EXPECT_FALSE(within(theta_b, k)) << "joint " << k + 1 << " above, t_b " << t_b;
    }
    // The margin holds where the direct movement keeps out of it, and relaxes where not.
    EXPECT_NEAR(p.limit_upper()[3], 9.0 * kDeg, 1e-12);
    EXPECT_NEAR(p.limit_lower()[1], -94.5 * kDeg, 1e-12);
    EXPECT_NEAR(p.limit_lower()[7], 0.0, 1e-12);  // the spread sits on its limit all along
  }
}

TEST(BouncePostureProblem, ReportsADirectMovementOutsideTheLimits) {
  const Sweep sw;
  const ClearanceSet set = sw.clearances();
  Eigen::VectorXd q1 = sw.q_target;
  q1[3] = sw.robot.q_max[3] + 0.01;
  const Phase direct =
      Phase::direct(JointState::at_rest(sw.q_start), JointState::at_rest(q1), sw.duration);
  const BounceResult r = solve_bounce_posture(sw.kin, set, direct, sw.spec(), bounce_options());
  EXPECT_EQ(r.status, BounceStatus::kDirectOutOfLimits);
  EXPECT_NE(r.message.find("joint 4"), std::string::npos) << r.message;
  EXPECT_EQ(r.solves, 0);
}

TEST(BouncePostureProblem, ReportsAFixedJointOutsideItsFoldedRange) {
  // A pick fixes the spread at 0; with the spread's minimum raised to 0.1 rad no θ_b works.
  const Sweep sw;
  const ClearanceSet set = sw.clearances();
  Eigen::VectorXd q0 = sw.q_start, q1 = sw.q_target;
  q0[7] = q1[7] = 0.2;
  BounceSpec spec =
      make_bounce_spec(sw.robot, PlannerSettings{}, MovementType::kPick, q0, sw.steps);
  spec.q_min[7] = 0.1;
  const Phase direct = Phase::direct(JointState::at_rest(q0), JointState::at_rest(q1), 4.0);
  const BounceResult r = solve_bounce_posture(sw.kin, set, direct, spec, bounce_options());
  EXPECT_EQ(r.status, BounceStatus::kLimitsInfeasible);
  EXPECT_NE(r.message.find("joint 8 is fixed"), std::string::npos) << r.message;
}

// ---------------------------------------------------------------------------------------------
// ARoS: the direct movement collides, the bounce clears it.

// Solves, and while the dense check finds a collision between samples, repairs: four times
// the constraint samples (the dip between samples shrinks with the square of their spacing)
// and a margin (constraint_floor) of 2 mm plus the dip expected at the new spacing.
struct Solved {
  BounceResult result;
  PhaseCheck samples, dense;
  int repairs = 0;
  Phase composite;
};

Solved solve_and_check(const Sweep& sw, const ClearanceSet& set, BounceSpec spec,
                       const Eigen::VectorXd& q_target, bool verbose) {
  const Phase direct =
      Phase::direct(JointState::at_rest(sw.q_start), JointState::at_rest(q_target), sw.duration);
  for (int round = 0;; ++round) {
    BounceResult r = solve_bounce_posture(sw.kin, set, direct, spec, bounce_options());
    Phase composite =
        Phase::composite(JointState::at_rest(sw.q_start), JointState::at_rest(q_target),
                         r.bounce(spec.t_b), sw.duration);
    const PhaseCheck at_samples =
        check_phase(composite, spec.steps, 1, sw.kin, set, -kUnbounded, kUnbounded);
    const PhaseCheck dense =
        check_phase(composite, spec.steps, 10, sw.kin, set, -kUnbounded, kUnbounded);
    if (verbose)
      std::cout << "[bounce] round " << round << ": " << to_string(r.status) << ", constraints "
                << r.constraints_before << " → " << r.constraints_after << " screened → "
                << r.constraints_working << " in the working set, " << r.solves << " IPOPT runs, "
                << r.record.iterations << " iterations, " << r.record.solve_ms << " ms in IPOPT, "
                << r.total_ms << " ms in all; "
                << "cost " << r.record.objective << "; min clearance at the samples "
                << at_samples.min_clearance * 1e3 << " mm (" << at_samples.min_pair << "), dense "
                << dense.min_clearance * 1e3 << " mm (" << dense.min_pair << ")\n";
    if (r) {
      EXPECT_GE(r.min_clearance, spec.constraint_floor);  // the margin is honoured
    }
    if (!r || dense.ok || round == 2) return {r, at_samples, dense, round, composite};
    constexpr int kFactor = 4;
    spec.constraint_floor += 0.002 - dense.min_clearance / (kFactor * kFactor);
    spec.substeps *= kFactor;
  }
}

TEST(BounceAros, ClearsTheBoxThatTheDirectMovementHits) {
  const Sweep sw;
  const ClearanceSet set = sw.clearances();
  PhaseCheck check;
  ASSERT_TRUE(direct_movement_collides(sw.kin, set, sw.direct(), sw.steps, 1, &check));
  EXPECT_NE(check.min_pair.find("box"), std::string::npos) << check.min_pair;
  EXPECT_LT(check.min_clearance, -0.03);  // the hand goes deep into the box
  // The end postures themselves are clear (else no bounce could help).
  const Phase direct = sw.direct();
  const PhaseCheck ends = check_phase(direct, 1, 1, sw.kin, set, -kUnbounded, kUnbounded);
  ASSERT_TRUE(ends.ok) << ends.reason;

  const Solved s = solve_and_check(sw, set, sw.spec(), sw.q_target, true);
  ASSERT_TRUE(s.result) << to_string(s.result.status) << ": " << s.result.message;
  EXPECT_GE(s.result.min_clearance, 0.0);
  EXPECT_LT(s.result.constraints_after, s.result.constraints_before);
  EXPECT_LT(s.result.constraints_working, s.result.constraints_after);
  EXPECT_TRUE(s.samples.ok) << s.samples.reason;
  EXPECT_TRUE(s.dense.ok) << s.dense.reason << " after " << s.repairs << " repairs";
  // The composite ends at the target posture, at rest.
  const JointState end = s.composite.end_state();
  EXPECT_LT((end.q - sw.q_target).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(end.qd.cwiseAbs().maxCoeff(), 1e-12);
  // Something moved: the bounce is not θ₀.
  EXPECT_GT((s.result.theta_b - sw.q_start).norm(), 1e-3);
  // Its cost is (16) at θ_b.
  EXPECT_NEAR(s.result.record.objective, (s.result.theta_b - sw.q_start).squaredNorm(), 1e-12);
}

TEST(BounceAros, HandMasksHoldPerMovementType) {
  const Sweep sw;
  // place: carrying a bottle-like cylinder in the palm; the hand does not move in θ_b.
  {
    const Object held = make_object("cup", Cylinder{0.03, 0.10}, Eigen::Vector3d::Zero());
    Eigen::Isometry3d X_PO = Eigen::Isometry3d::Identity();
    X_PO.translation() = Eigen::Vector3d(0.0, 0.0, 0.06);
    std::vector<CollisionSphere> spheres = make_collision_spheres(sw.robot, sw.kin);
    for (const CollisionSphere& s : cover_held_object(held, X_PO, sw.kin.palm_frame(), 1.25, 0.03))
      spheres.push_back(s);
    ClearanceSet set(spheres, scene_obstacles(sw.scene, sw.robot, "", true));
    set.add_pairs(ObstacleKind::kObject, 0.02);
    set.add_pairs(ObstacleKind::kBody, 0.02);
    ASSERT_TRUE(direct_movement_collides(sw.kin, set, sw.direct(), sw.steps, 1));
    const PhaseCheck ends = check_phase(sw.direct(), 1, 1, sw.kin, set, -kUnbounded, kUnbounded);
    ASSERT_TRUE(ends.ok) << ends.reason;
    const Solved s = solve_and_check(sw, set, sw.spec(MovementType::kPlace), sw.q_target, true);
    ASSERT_TRUE(s.result) << to_string(s.result.status) << ": " << s.result.message;
    EXPECT_TRUE(s.result.theta_b.tail(4) == sw.q_start.tail(4));
    EXPECT_TRUE(s.dense.ok) << s.dense.reason;
  }
  // pick: the box is the object to grasp's neighbour; the hand pre-shapes on the way, and a
  // target object's clearance applies only over the first 80 % of the transport.
  {
    Sweep pick_sweep;
    pick_sweep.scene.objects.push_back(
        make_object("bottle_to_grasp", Cylinder{0.03, 0.2}, {-0.75, 0.25, 1.0}));
    ClearanceSet set(make_collision_spheres(pick_sweep.robot, pick_sweep.kin),
                     scene_obstacles(pick_sweep.scene, pick_sweep.robot, "bottle_to_grasp", true));
    set.add_pairs(ObstacleKind::kObject, 0.02);
    set.add_pairs(ObstacleKind::kBody, 0.02);
    const int before = set.size();
    set.add_pairs(ObstacleKind::kTarget, 0.01);
    ClearanceSet faded(set.spheres(), set.obstacles());
    for (int k = 0; k < set.size(); ++k) {
      ClearancePair pair = set.pairs()[k];
      if (k >= before) pair.active_until = 0.8;
      faded.add_pair(pair);
    }
    Eigen::VectorXd q_target = pick_sweep.q_target;
    q_target.tail(3).setConstant(40.0 * kDeg);  // the pre-shape, from the 30° start
    const Phase direct = Phase::direct(JointState::at_rest(pick_sweep.q_start),
                                       JointState::at_rest(q_target), pick_sweep.duration);
    ASSERT_TRUE(direct_movement_collides(pick_sweep.kin, faded, direct, pick_sweep.steps, 1));
    const PhaseCheck ends =
        check_phase(direct, 1, 1, pick_sweep.kin, faded, -kUnbounded, kUnbounded);
    ASSERT_TRUE(ends.ok) << ends.reason;
    const BounceSpec spec = pick_sweep.spec(MovementType::kPick);
    const Solved s = solve_and_check(pick_sweep, faded, spec, q_target, true);
    ASSERT_TRUE(s.result) << to_string(s.result.status) << ": " << s.result.message;
    const Eigen::VectorXd& b = s.result.theta_b;
    EXPECT_EQ(b[7], 0.0);
    EXPECT_EQ(b[8], b[9]);
    EXPECT_EQ(b[9], b[10]);
    EXPECT_TRUE(s.dense.ok) << s.dense.reason;
  }
}

TEST(BounceAros, NoCollisionMeansNoBounce) {
  const Sweep sw(/*with_box=*/false);
  const ClearanceSet set = sw.clearances();
  EXPECT_FALSE(direct_movement_collides(sw.kin, set, sw.direct(), sw.steps, 10));
  // Solved anyway, the working set is empty and θ_b = θ₀ at zero cost, without IPOPT.
  const BounceResult r =
      solve_bounce_posture(sw.kin, set, sw.direct(), sw.spec(), bounce_options());
  ASSERT_TRUE(r) << r.message;
  EXPECT_EQ(r.solves, 0);
  EXPECT_TRUE(r.theta_b == sw.q_start);
  // The record names the configured backend, not a default (it said "ipopt" with dense).
  for (const SolverBackend b : {SolverBackend::kDense, SolverBackend::kIpopt}) {
    SolverOptions o = bounce_options();
    o.backend = b;
    EXPECT_EQ(solve_bounce_posture(sw.kin, set, sw.direct(), sw.spec(), o).record.backend, b);
  }
}

TEST(BounceAros, AnAbsurdClearanceIsReportedInfeasible) {
  const Sweep sw;
  const ClearanceSet set = sw.clearances(/*obstacle_clearance=*/1.0);
  const BounceResult r =
      solve_bounce_posture(sw.kin, set, sw.direct(), sw.spec(), bounce_options());
  EXPECT_EQ(r.status, BounceStatus::kInfeasible);
  EXPECT_NE(r.message.find("no collision-free bounce posture"), std::string::npos) << r.message;
  EXPECT_FALSE(r);
}

TEST(BounceAros, AnUnavoidableBoxIsReportedAsAFailure) {
  // Every joint but joint 2 frozen by its limits, and a big slab across the hand's arc:
  // joint 2 alone cannot leave the arc. The bounds do not prove it (joint 2 may still swing
  // far); IPOPT has to give up.
  Sweep sw;
  sw.scene.objects.back() = make_object("box", Box{{0.24, 0.05, 0.30}}, {-0.64, 0.435, 1.10});
  const ClearanceSet set = sw.clearances(0.01);
  const PhaseCheck ends = check_phase(sw.direct(), 1, 1, sw.kin, set, -kUnbounded, kUnbounded);
  ASSERT_TRUE(ends.ok) << ends.reason;
  BounceSpec spec = sw.spec(MovementType::kPlace);
  for (int k = 0; k < 7; ++k)
    if (k != 1) spec.q_min[k] = spec.q_max[k] = sw.q_start[k];
  const BounceResult r = solve_bounce_posture(sw.kin, set, sw.direct(), spec, bounce_options());
  std::cout << "[bounce] unavoidable box: " << to_string(r.status) << " after " << r.solves
            << " runs: " << r.message << "\n";
  EXPECT_FALSE(r);
  EXPECT_TRUE(r.status == BounceStatus::kInfeasible || r.status == BounceStatus::kSolverFailed)
      << to_string(r.status);
}

// Regression: a repair margin (constraint_floor) asked uniformly was a certificate of
// infeasibility, or a local one, wherever the direct movement ends close to an obstacle: near the
// ends the back-and-forth term vanishes and no θ_b moves the composite (T1O2TY's place, random
// moves past a post). The floor now tapers with the term: all of it wherever s is at least a
// quarter of its peak, nothing at the ends. Here a ball stands just past the hand's end
// position, the direct movement ending 1 mm beyond its clearance, and a 3 mm floor.
TEST(BounceAros, TheRepairMarginTapersWhereTheBounceVanishes) {
  Sweep sw;  // the box in the way mid-movement
  KinematicsData d = sw.kin.make_data();
  sw.kin.forward(sw.q_target, d);
  Eigen::Vector3d centre = sw.kin.point(d, kPalm) + Eigen::Vector3d(0.0, -0.12, 0.0);
  sw.scene.objects.push_back(make_object("stop", Sphere{0.03}, centre));
  // Slide the ball along y until the nearest pair at the target posture is 1 mm clear.
  double g_end = 0.0;
  for (int i = 0; i < 20; ++i) {
    const ClearanceSet set = sw.clearances();
    Eigen::VectorXd g(set.size());
    set.evaluate(d, g);
    g_end = g.minCoeff();
    if (std::abs(g_end - 0.001) < 1e-7) break;
    centre.y() += g_end - 0.001;
    sw.scene.objects.back().X_WO.translation() = centre;
  }
  ASSERT_NEAR(g_end, 0.001, 1e-7);
  const ClearanceSet set = sw.clearances();
  BounceSpec spec = sw.spec();
  spec.constraint_floor = 0.003;
  spec.substeps = 4;  // a repair's: samples close to the end, where the hand is all but there

  const BouncePostureProblem problem(sw.kin, set, sw.direct(), spec);
  ASSERT_EQ(problem.setup(), BounceSetup::kOk) << problem.setup_message();
  const int last = problem.samples() - 1;
  EXPECT_EQ(problem.floor(0), 0.0);
  EXPECT_EQ(problem.floor(last), 0.0);
  for (int j = 0; j <= last; ++j) {
    const bool full = 4.0 * std::abs(problem.shape(j)) >= 1.0 - 1e-12;  // the peak s is ≤ 1
    if (full) {
      EXPECT_DOUBLE_EQ(problem.floor(j), 0.003) << "τ = " << problem.tau(j);
    }
    EXPECT_LE(problem.floor(j), 0.003);
    EXPECT_GE(problem.floor(j), 0.0);
  }

  const BounceResult r = solve_bounce_posture(sw.kin, set, sw.direct(), spec, bounce_options());
  ASSERT_TRUE(r) << to_string(r.status) << ": " << r.message;
  // Independently of the re-check: every pair at every interior sample keeps its floor.
  KinematicsData dj = sw.kin.make_data();
  Eigen::VectorXd g(set.size());
  for (int j = 1; j < last; ++j) {
    sw.kin.forward(problem.composite(j, r.theta_b), dj);
    set.evaluate(dj, g);
    EXPECT_GE(g.minCoeff(), problem.floor(j) - 1e-9) << "τ = " << problem.tau(j);
  }
}

}  // namespace
}  // namespace hump
