// The toy vehicle's move home (examples/scenarios/toy_vehicle.yaml): its bounce NLPs, the first
// solve and the repair the planner makes from IPOPT's first answer (4× the constraint samples,
// a margin), solved by the dense backend alone. Before the dense solver's limited-memory BFGS,
// second-order corrections and the bounce's small μ₀, both stalled (max_iterations, or
// "infeasible" after ‖W‖ grew to 1e14) and fell back to IPOPT (7.5 s of the plan's 10.8 s).
#include <gtest/gtest.h>

#include <algorithm>

#include "hump/detail/phase_check.hpp"
#include "hump/robot/kinematics.hpp"
#include "../support/ipopt_required.hpp"
#include "nlp_support.hpp"

namespace hump {
namespace {

// As tests/plan/backend_agreement_test.cpp: another local optimum within 1e-3 rad² or 1 %.
bool no_worse(double dense, double ipopt) {
  return dense <= ipopt + std::max(1e-3, 0.01 * std::abs(ipopt));
}

struct ToyMove {
  Problem problem;
  bench::MovementNlps nlps;
};

const ToyMove& toy_move() {
  static const ToyMove m = [] {
    ToyMove t{bench::load_scenario("examples/scenarios/toy_vehicle.yaml"), {}};
    // The movements before the move: all dense (with the fallback) is fast and ends them where
    // the default solvers do (their ends are target postures, dense in both).
    Problem p = t.problem;
    apply_solver_choice(p.settings, SolverChoice::kDense);
    const Plan plan = plan_task(p);
    t.nlps = bench::movement_nlps(t.problem, plan, bench::movement_index(t.problem, "move"));
    return t;
  }();
  return m;
}

SolverOptions options(SolverBackend backend) {
  SolverOptions o = toy_move().problem.settings.bounce_solver;
  o.backend = backend;
  o.ipopt_fallback = false;
  return o;
}

void expect_dense_matches_ipopt(const Kinematics& kin, const ClearanceSet& cs, const Phase& direct,
                                const BounceSpec& spec, BounceResult* ipopt_out = nullptr) {
  const BounceResult ipopt = solve_bounce_posture(kin, cs, direct, spec, options(SolverBackend::kIpopt));
  ASSERT_TRUE(ipopt) << ipopt.message;
  const BounceResult dense = solve_bounce_posture(kin, cs, direct, spec, options(SolverBackend::kDense));
  ASSERT_TRUE(dense) << to_string(dense.status) << ": " << dense.message;
  EXPECT_TRUE(succeeded(dense.record.status));
  EXPECT_EQ(dense.record.backend, SolverBackend::kDense);
  EXPECT_EQ(dense.record.fallbacks, 0);
  EXPECT_LE(dense.record.max_violation, options(SolverBackend::kDense).constraint_tolerance);
  // The re-check over every active pair at every constraint sample: the floor holds.
  EXPECT_GE(dense.min_clearance, spec.constraint_floor);
  EXPECT_TRUE(no_worse(dense.record.objective, ipopt.record.objective))
      << "dense " << dense.record.objective << ", ipopt " << ipopt.record.objective;
  if (ipopt_out != nullptr) *ipopt_out = ipopt;
}

TEST(DenseBounce, ToyMoveFirstSolveMatchesIpopt) {
  HUMP_SKIP_WITHOUT_IPOPT();
  const ToyMove& t = toy_move();
  ASSERT_TRUE(t.nlps.direct && t.nlps.bounce && t.nlps.clearances);
  ASSERT_TRUE(t.nlps.bounce_used_in_plan);
  const Kinematics kin(t.problem.robot);
  expect_dense_matches_ipopt(kin, *t.nlps.clearances, *t.nlps.direct, *t.nlps.bounce);
}

// The repair as plan_transport makes it from IPOPT's first answer: the composite is timed, its
// dense check's shortfall sets the margin, the constraints go 4× denser (1400+ screened rows).
TEST(DenseBounce, ToyMoveRepairSolveMatchesIpopt) {
  HUMP_SKIP_WITHOUT_IPOPT();
  const ToyMove& t = toy_move();
  ASSERT_TRUE(t.nlps.direct && t.nlps.bounce && t.nlps.clearances);
  const Kinematics kin(t.problem.robot);
  const PlannerSettings& s = t.problem.settings;
  const ClearanceSet& cs = *t.nlps.clearances;
  const BounceResult first =
      solve_bounce_posture(kin, cs, *t.nlps.direct, *t.nlps.bounce, options(SolverBackend::kIpopt));
  ASSERT_TRUE(first) << first.message;
  const JointState start = t.nlps.start, end = t.nlps.direct->end_state();
  const Bounce bounce = first.bounce(s.bounce_time);
  const TimingResult timing =
      compute_timing([&](double T) { return Phase::composite(start, end, bounce, T); },
                     planner_timing_options(t.problem.robot, s), 1.0);
  ASSERT_TRUE(timing);
  const PhaseCheck check =
      check_phase(Phase::composite(start, end, bounce, timing.final_duration), timing.steps,
                  std::max(10, s.dense_check_factor), kin, cs, t.problem.robot.q_min,
                  t.problem.robot.q_max);
  ASSERT_FALSE(check.ok) << "the first answer passes the dense check: no repair to test";
  BounceSpec repair = *t.nlps.bounce;
  repair.steps = timing.steps;
  repair.substeps = 4;
  repair.constraint_floor += 0.002 + std::max(0.0, -check.min_clearance) / 16.0;
  repair.start_posture = first.theta_b;
  const Phase direct = Phase::direct(start, end, timing.final_duration);
  expect_dense_matches_ipopt(kin, cs, direct, repair);
}

}  // namespace
}  // namespace hump
