// Issue 7, "same answers", for the bounce posture NLP alone: seeded random moves between two
// random postures in front of ARoS with an obstacle (box, cylinder or sphere) on the direct
// movement's hand path, each bounce NLP solved by IPOPT, by the dense backend alone and by the
// dense backend with its IPOPT fallback (the planner's default). Every answer is
// re-checked by solve_bounce_posture itself (every pair at every constraint sample). Cases
// where the direct movement is clear or the bounce cannot be posed are not counted.
// HUMP_PROPERTY_CASES / _SEED override 300 / 91 (500 cases take about 2.5 min here). With
// the 200 target postures and 20 whole moves of backend_agreement_test.cpp and the 40
// polytopes of dense_solver_test.cpp, the default run compares the backends on 560 seeded
// random problems.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "../support/ipopt_required.hpp"
#include "../support/example_problem.hpp"
#include "../support/property_env.hpp"
#include "../support/random_posture.hpp"
#include "hump/detail/bounce_posture.hpp"
#include "hump/plan/target_posture.hpp"

namespace hump {
namespace {

double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

Shape random_shape(std::mt19937& rng) {
  switch (std::uniform_int_distribution<int>(0, 2)(rng)) {
    case 0:
      return Box{{uniform(rng, 0.03, 0.15), uniform(rng, 0.03, 0.15), uniform(rng, 0.03, 0.15)}};
    case 1:
      return Cylinder{uniform(rng, 0.02, 0.06), uniform(rng, 0.05, 0.25)};
    default:
      return Sphere{uniform(rng, 0.02, 0.07)};
  }
}

// A random posture whose palm is in front of the torso, above the table height.
Eigen::VectorXd posture_in_front(const Problem& p, const Kinematics& kin, KinematicsData& d,
                                 std::mt19937& rng) {
  Eigen::VectorXd q;
  do {
    q = test::random_posture(p.robot, rng);
    kin.forward(q, d);
  } while (kin.point(d, kPalm).x() > -0.25 || kin.point(d, kPalm).z() < 0.95);
  return q;
}

bool ok(const BounceResult& r) { return r.status == BounceStatus::kOk; }

// The objective's agreement, as in backend_agreement_test.cpp: |Δcost| ≤ 1e-3 rad² or 1 %.
bool no_worse(double dense, double ipopt) {
  return dense <= ipopt + std::max(1e-3, 0.01 * std::abs(ipopt));
}

struct Agreement {
  int cases = 0, posed = 0, ok_ipopt = 0, ok_dense = 0, ok_fallback = 0;
  int both = 0, worse = 0, both_fallback = 0, worse_fallback = 0;
};

// Runs the cases; feasibility and explanations are asserted per case.
Agreement run_cases() {
  Problem problem = test::load_example("move_free.yaml");
  const Kinematics kin(problem.robot);
  KinematicsData d = kin.make_data();
  std::mt19937 rng(test::property_seed(91));
  const int cases = test::property_cases(300);
  SolverOptions ipopt = problem.settings.bounce_solver, dense = ipopt, fallback = ipopt;
  ipopt.backend = SolverBackend::kIpopt;
  dense.backend = fallback.backend = SolverBackend::kDense;
  dense.ipopt_fallback = false;
  fallback.ipopt_fallback = true;
  Agreement n;
  n.cases = cases;
  for (int i = 0; i < cases; ++i) {
    const Eigen::VectorXd q0 = posture_in_front(problem, kin, d, rng);
    const Eigen::VectorXd q1 = posture_in_front(problem, kin, d, rng);
    const double T = uniform(rng, 1.5, 4.0);
    const int steps = std::uniform_int_distribution<int>(10, 40)(rng);
    const Phase direct = Phase::direct(JointState::at_rest(q0), JointState::at_rest(q1), T);
    // The obstacle on the hand's path, at a random instant, a little off it.
    JointSample s;
    direct.evaluate(T * uniform(rng, 0.3, 0.7), s);
    kin.forward(s.q, d);
    Object obstacle;
    obstacle.name = "obstacle";
    obstacle.shape = random_shape(rng);
    obstacle.X_WO = Eigen::Isometry3d(Eigen::Translation3d(
        kin.point(d, kPalm) + Eigen::Vector3d(uniform(rng, -0.04, 0.04), uniform(rng, -0.04, 0.04),
                                              uniform(rng, -0.06, 0.0))));
    Scene scene = problem.scene;
    scene.objects.push_back(obstacle);
    const ClearanceSet cs = make_target_clearances(problem.robot, scene, {}, problem.settings);
    if (!direct_movement_collides(kin, cs, direct, steps, 1)) continue;
    const BounceSpec spec =
        make_bounce_spec(problem.robot, problem.settings, MovementType::kMove, q0, steps);
    const BounceResult a = solve_bounce_posture(kin, cs, direct, spec, ipopt);
    if (a.status == BounceStatus::kDirectOutOfLimits || a.status == BounceStatus::kLimitsInfeasible)
      continue;
    ++n.posed;
    const BounceResult b = solve_bounce_posture(kin, cs, direct, spec, dense);
    const BounceResult c = solve_bounce_posture(kin, cs, direct, spec, fallback);
    n.ok_ipopt += ok(a);
    n.ok_dense += ok(b);
    n.ok_fallback += ok(c);
    for (const BounceResult* r : {&a, &b, &c})
      if (ok(*r)) {
        EXPECT_GE(r->min_clearance, -1e-9) << "case " << i;
      }
    if (ok(a) && ok(b)) {
      ++n.both;
      n.worse += !no_worse(b.record.objective, a.record.objective);
    }
    if (ok(a) && ok(c)) {
      ++n.both_fallback;
      n.worse_fallback += !no_worse(c.record.objective, a.record.objective);
    }
    // A failure is explained.
    for (const BounceResult* r : {&a, &b, &c})
      if (!ok(*r)) {
        EXPECT_FALSE(r->message.empty()) << "case " << i;
      }
  }
  std::cout << "bounce postures: " << n.posed << " posed of " << cases << "; solved by ipopt "
            << n.ok_ipopt << ", dense alone " << n.ok_dense << ", dense with fallback "
            << n.ok_fallback << "; both solved " << n.both << " (dense worse " << n.worse
            << "), with fallback " << n.both_fallback << " (worse " << n.worse_fallback << ")\n";
  return n;
}

// The dense bounce (two starts, the better answer kept) solves every bounce IPOPT solves and
// is worse than IPOPT's in at most 5 % of the cases both solve (a nonconvex problem: either
// solver may pass an obstacle on the costlier side). Measured: 3 of 233 worse (seed 91, the
// default 300 cases); 2 of 151, 19 better (seed 91, 200); 1 of 89 (seed 5, 120); 9 of 404,
// 81 better (seed 7, 500). Before the
// elastic rows (one start): 25 of 89 solved, 10 of 89 worse with the IPOPT fallback.
TEST(BackendAgreementProperty, BouncePosturesOfRandomMovesPastAnObstacle) {
  HUMP_SKIP_WITHOUT_IPOPT();
  const Agreement n = run_cases();
  RecordProperty("posed", n.posed);
  RecordProperty("ok_ipopt", n.ok_ipopt);
  RecordProperty("ok_dense", n.ok_dense);
  RecordProperty("ok_fallback", n.ok_fallback);
  RecordProperty("worse", n.worse);
  // Enough cases collide to mean something.
  ASSERT_GE(n.posed, n.cases / 4);
  EXPECT_GE(n.ok_dense, n.ok_ipopt);
  EXPECT_GE(n.ok_fallback, n.ok_ipopt);
  EXPECT_LE(n.worse, n.both / 20);
  EXPECT_LE(n.worse_fallback, n.both_fallback / 20);
}

}  // namespace
}  // namespace hump
