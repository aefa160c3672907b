// Issue 7, "same answers": the dense interior-point backend against IPOPT on the planner's
// own problems — target postures at seeded random reachable poses among the drink scene's
// objects, and whole movements (transport with bounce postures where the direct movement
// collides) on the repository's scenarios and on seeded random targets behind an obstacle.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "../support/ipopt_required.hpp"
#include "../support/property_env.hpp"
#include "../support/random_posture.hpp"
#include "hump/io/scenario_file.hpp"
#include "hump/detail/phase_check.hpp"
#include "hump/plan/planner.hpp"
#include "hump/plan/target_posture.hpp"

namespace hump {
namespace {

std::string scenario(const std::string& name) {
  return std::string(HUMP_SOURCE_DIR) + "/examples/scenarios/" + name + ".yaml";
}

// The dense backend alone (no IPOPT fallback), or IPOPT.
void use_backend(PlannerSettings& s, SolverBackend b, bool fallback = false) {
  s.target_solver.backend = b;
  s.bounce_solver.backend = b;
  s.target_solver.ipopt_fallback = fallback;
  s.bounce_solver.ipopt_fallback = fallback;
}

// A local optimum may differ between solvers; "agree" is |Δcost| ≤ 1e-3 rad² or 1 % of the
// cost (λ-weighted squared joint distances, typically 0.05–3 rad²).
bool no_worse(double dense, double ipopt) {
  return dense <= ipopt + std::max(1e-3, 0.01 * std::abs(ipopt));
}

TEST(BackendAgreementProperty, TargetPosturesAtRandomReachablePoses) {
  HUMP_SKIP_WITHOUT_IPOPT();
  Problem problem = read_scenario_file(scenario("drink_pick"));
  const Kinematics kin(problem.robot);
  KinematicsData d = kin.make_data();
  std::mt19937 rng(test::property_seed(71));
  const int cases = test::property_cases(200);
  const ClearanceSet cs =
      make_target_clearances(problem.robot, problem.scene, {}, problem.settings);
  int ok_ipopt = 0, ok_dense = 0, both = 0, worse = 0, better = 0;
  double ms_ipopt = 0.0, ms_dense = 0.0;
  for (int i = 0; i < cases; ++i) {
    Eigen::VectorXd q;
    do {
      q = test::random_posture(problem.robot, rng);
      kin.forward(q, d);
    } while (kin.point(d, kPalm).x() > -0.2 || kin.point(d, kPalm).z() < 0.95);
    TargetPostureRequest req;
    req.robot = &problem.robot;
    req.start = problem.start_posture;
    req.hand = q.tail(RobotModel::kHandJoints);
    req.X_WP = d.X_WF[kin.palm_frame()];
    req.clearances = cs;
    req.phase = "transport";
    PlannerSettings s = problem.settings;
    use_backend(s, SolverBackend::kIpopt);
    const TargetPostureResult a = solve_target_posture(req, s);
    use_backend(s, SolverBackend::kDense);
    const TargetPostureResult b = solve_target_posture(req, s);
    ok_ipopt += a.ok();
    ok_dense += b.ok();
    ms_ipopt += a.total_ms;
    ms_dense += b.total_ms;
    if (b.ok()) {
      // The dense answer is checked by the same re-check as IPOPT's: pose and clearances hold.
      EXPECT_LE(b.check.position_error, problem.settings.position_tolerance + 2e-6) << "case " << i;
    }
    if (a.ok() && b.ok()) {
      ++both;
      better += !no_worse(a.solve.objective, b.solve.objective);
      if (!no_worse(b.solve.objective, a.solve.objective)) {
        ++worse;
        std::cout << "case " << i << ": dense cost " << b.solve.objective << " > ipopt "
                  << a.solve.objective << "\n";
      }
    }
  }
  std::cout << "target postures: ipopt " << ok_ipopt << ", dense " << ok_dense << " of " << cases
            << "; both " << both << ", dense worse " << worse << ", better " << better
            << "; total ms ipopt " << ms_ipopt << ", dense " << ms_dense << "\n";
  // Two local solvers of a nonconvex problem land in different optima now and then; the rule
  // (as for bounce postures, bounce_agreement_test.cpp): dense worse in at most 5 % of the
  // cases both solve, and no more often than IPOPT is worse than dense. Measured at 500 cases
  // (seed 71): dense 396 solved, IPOPT 370; dense worse in 10 of 354, better in 30; at the
  // default 200: dense 158, IPOPT 145, worse in 6 of 141, better in 14.
  EXPECT_GE(ok_dense, ok_ipopt);
  EXPECT_LE(worse, both / 20) << "dense lands in a worse local optimum in more than 5 % of cases";
  EXPECT_LE(worse, better) << "dense lands in worse local optima more often than IPOPT does";
}

TEST(BackendAgreement, ExampleScenariosPlanAlikeWithBothBackends) {
  HUMP_SKIP_WITHOUT_IPOPT();
  for (const char* name : {"move_free", "drink_pick", "pick_place_move"}) {
    Problem problem = read_scenario_file(scenario(name));
    use_backend(problem.settings, SolverBackend::kIpopt);
    const Plan a = plan_task(problem);
    use_backend(problem.settings, SolverBackend::kDense);
    const Plan b = plan_task(problem);
    ASSERT_TRUE(a.ok()) << name;
    ASSERT_TRUE(b.ok()) << name << ": " << b.movements.back().failure_reason;
    ASSERT_EQ(a.movements.size(), b.movements.size());
    for (std::size_t k = 0; k < a.movements.size(); ++k) {
      const auto& ma = a.movements[k];
      const auto& mb = b.movements[k];
      ASSERT_EQ(ma.phases.size(), mb.phases.size()) << name << "/" << ma.name;
      for (std::size_t p = 0; p < ma.phases.size(); ++p) {
        const JointState ea = ma.phases[p].trajectory.end_state();
        const JointState eb = mb.phases[p].trajectory.end_state();
        // Same target postures up to the solvers' tolerances (rad).
        EXPECT_LT((ea.q - eb.q).cwiseAbs().maxCoeff(), 2e-2)
            << name << "/" << ma.name << "/" << ma.phases[p].name;
        EXPECT_GE(mb.phases[p].min_clearance, 0.0);
      }
    }
  }
}

TEST(BackendAgreementProperty, RandomMovesPastAnObstacle) {
  HUMP_SKIP_WITHOUT_IPOPT();
  Problem problem = read_scenario_file(scenario("move_free"));
  Object obstacle;
  obstacle.name = "post";
  obstacle.shape = Cylinder{0.04, 0.30};
  problem.scene.objects.push_back(obstacle);
  const Kinematics kin(problem.robot);
  KinematicsData d = kin.make_data();
  std::mt19937 rng(test::property_seed(73));
  const int cases = test::property_cases(20);
  int ok_ipopt = 0, ok_dense = 0, ok_fallback = 0, fallbacks = 0, bounces = 0, worse = 0;
  for (int i = 0; i < cases; ++i) {
    Eigen::VectorXd q;
    do {
      q = test::random_posture(problem.robot, rng);
      kin.forward(q, d);
    } while (kin.point(d, kPalm).x() > -0.3 || kin.point(d, kPalm).z() < 0.95);
    problem.scene.targets[0].X_WT = d.X_WF[kin.palm_frame()];
    // The post halfway between the home palm and the target, a little off the line.
    kin.forward(problem.start_posture, d);
    const Eigen::Vector3d mid =
        0.5 * (kin.point(d, kPalm) + problem.scene.targets[0].X_WT.translation());
    problem.scene.objects.back().X_WO =
        Eigen::Isometry3d(Eigen::Translation3d(mid + Eigen::Vector3d(0, 0.0, -0.12)));
    Problem pa = problem, pb = problem, pc = problem;
    use_backend(pa.settings, SolverBackend::kIpopt);
    use_backend(pb.settings, SolverBackend::kDense);
    use_backend(pc.settings, SolverBackend::kDense, true);
    const Plan a = plan_task(pa);
    const Plan b = plan_task(pb);
    const Plan fb = plan_task(pc);
    ok_ipopt += a.ok();
    ok_dense += b.ok();
    ok_fallback += fb.ok();
    for (const NlpRecord& r : fb.movements[0].nlps) fallbacks += r.fallbacks;
    if (b.ok()) {
      ClearanceSet cs = make_target_clearances(pb.robot, pb.scene, {}, pb.settings);
      // A post drawn within ζ of the start posture: the move may stay as near as it starts
      // (ClearanceSet::limit_to, 0.5 mm slack), as the planner allows.
      KinematicsData d0 = kin.make_data();
      kin.forward(pb.start_posture, d0);
      cs.limit_to(d0, 5e-4);
      for (const auto& ph : b.movements[0].phases) {
        const PhaseCheck c = check_phase(ph.trajectory, ph.timing.steps, 40, kin, cs,
                                         pb.robot.q_min, pb.robot.q_max);
        EXPECT_TRUE(c.ok) << "case " << i << ": " << ph.name << " T " << ph.trajectory.duration()
                          << " bounce " << ph.bounce_used << ": " << c.reason;
      }
    } else {
      EXPECT_FALSE(b.movements[0].failure_reason.empty());
      if (a.ok())
        std::cout << "case " << i << ": dense failed, ipopt not: " << b.movements[0].failure_phase
                  << " / " << b.movements[0].failure_nlp() << ": " << b.movements[0].failure_reason
                  << "\n";
    }
    if (a.ok() && b.ok() && a.movements[0].phases[0].bounce_used &&
        b.movements[0].phases[0].bounce_used) {
      ++bounces;
      const auto last_bounce = [](const MovementResult& m) {
        double f = 0.0;
        for (const NlpRecord& r : m.nlps)
          if (r.name == "bounce posture") f = r.objective;
        return f;
      };
      if (!no_worse(last_bounce(b.movements[0]), last_bounce(a.movements[0]))) ++worse;
    }
  }
  std::cout << "moves past a post: ipopt " << ok_ipopt << ", dense alone " << ok_dense
            << ", dense with fallback " << ok_fallback << " (" << fallbacks << " fallbacks) of "
            << cases << "; both bounced " << bounces << ", dense bounce cost worse " << worse
            << "\n";
  // The default (dense with the IPOPT fallback) plans at least 95 % of what IPOPT plans; the
  // dense backend alone is reported (docs/performance.md), not asserted.
  EXPECT_GE(ok_fallback, ok_ipopt - std::max(1, ok_ipopt / 20));
}

}  // namespace
}  // namespace hump
