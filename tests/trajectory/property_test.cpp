// Seeded randomized properties of the closed-form phases. Case count and seed come from the
// environment: HUMP_PROPERTY_CASES (default 1000), HUMP_PROPERTY_SEED (default 20240611);
// a long run is e.g. `HUMP_PROPERTY_CASES=1000000 trajectory_property_test`.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "hump/trajectory/phase.hpp"
#include "hump/trajectory/timing.hpp"
#include "../support/property_env.hpp"
#include "trajectory_test_util.hpp"

namespace hump {
namespace {

using test::derivatives_match_fd;
using test::max_abs_diff;
using test::RandomJoints;

int case_count() { return test::property_cases(1000); }
unsigned seed() { return test::property_seed(); }

// Scale of the k-th derivative of a direct movement: the terms of (22) divided by T^k.
double bc_scale(const JointState& a, const JointState& b, double T, int k) {
  const double terms = 1.0 + (b.q - a.q).cwiseAbs().maxCoeff() +
                       T * (a.qd.cwiseAbs().maxCoeff() + b.qd.cwiseAbs().maxCoeff()) +
                       T * T * (a.qdd.cwiseAbs().maxCoeff() + b.qdd.cwiseAbs().maxCoeff());
  return 10.0 * terms / std::pow(T, k);
}

TEST(PhaseProperties, DirectBoundaryConditionsHoldForRandomStates) {
  RandomJoints rng(seed());
  for (int c = 0; c < case_count(); ++c) {
    const int dof = rng.integer(1, 11);
    const JointState a = rng.state(dof), b = rng.state(dof);
    const double T = rng.scalar(0.3, 4.0);
    const Phase p = Phase::direct(a, b, T);
    const JointState s = p.start_state(), e = p.end_state();
    const double tol0 = 1e-12 * bc_scale(a, b, T, 0), tol1 = 1e-12 * bc_scale(a, b, T, 1),
                 tol2 = 1e-12 * bc_scale(a, b, T, 2);
    ASSERT_LT(max_abs_diff(s.q, a.q), tol0) << "case " << c;
    ASSERT_LT(max_abs_diff(s.qd, a.qd), tol1) << "case " << c;
    ASSERT_LT(max_abs_diff(s.qdd, a.qdd), tol2) << "case " << c;
    ASSERT_LT(max_abs_diff(e.q, b.q), tol0) << "case " << c;
    ASSERT_LT(max_abs_diff(e.qd, b.qd), tol1) << "case " << c;
    ASSERT_LT(max_abs_diff(e.qdd, b.qdd), tol2) << "case " << c;
  }
}

TEST(PhaseProperties, DerivativesOfRandomPhasesMatchFiniteDifferences) {
  RandomJoints rng(seed() + 1);
  for (int c = 0; c < case_count(); ++c) {
    const int dof = rng.integer(1, 11);
    const JointState a = rng.state(dof), b = rng.state(dof);
    const Bounce bounce{rng.vector(dof, -2.0, 2.0), rng.scalar(0.3, 0.9)};
    const double T = rng.scalar(0.3, 4.0);
    Phase p = Phase::direct(a, b, T);
    switch (c % 5) {
      case 1:
        p = Phase::back_and_forth(a.q, bounce, T);
        break;
      case 2:
        p = Phase::composite(a, b, bounce, T);
        break;
      case 3:
        p = Phase::approach(a.q, b.q, T);
        break;
      case 4:
        p = Phase::retreat(a.q, b.q, T);
        break;
      default:
        break;
    }
    const double t = rng.scalar(0.02, 0.98) * T;
    ASSERT_TRUE(derivatives_match_fd(p, t)) << "case " << c << " t_b " << bounce.t_b;
  }
}

TEST(PhaseProperties, RetreatTransportApproachChainsAreContinuous) {
  RandomJoints rng(seed() + 2);
  for (int c = 0; c < case_count(); ++c) {
    const int dof = rng.integer(1, 11);
    const Eigen::VectorXd q_grasp = rng.vector(dof, -2.0, 2.0);
    const Eigen::VectorXd q_ret = q_grasp + rng.vector(dof, -0.3, 0.3);
    const Eigen::VectorXd q_tran = rng.vector(dof, -2.0, 2.0);
    const Eigen::VectorXd q_app = q_tran + rng.vector(dof, -0.3, 0.3);
    const Phase retreat = Phase::retreat(q_grasp, q_ret, rng.scalar(0.3, 1.5));
    const Phase approach = Phase::approach(q_tran, q_app, rng.scalar(0.3, 1.5));
    const Bounce bounce{rng.vector(dof, -2.0, 2.0), rng.scalar(0.3, 0.9)};
    const Phase transport =
        Phase::composite(retreat.end_state(), approach.start_state(), bounce, rng.scalar(0.5, 4.0));
    const JointState r1 = retreat.end_state(), t0 = transport.start_state();
    const JointState t1 = transport.end_state(), a0 = approach.start_state();
    ASSERT_LT(max_abs_diff(r1.q, t0.q), 1e-9) << "case " << c;
    ASSERT_LT(max_abs_diff(r1.qd, t0.qd), 1e-9) << "case " << c;
    ASSERT_LT(max_abs_diff(r1.qdd, t0.qdd), 1e-9) << "case " << c;
    ASSERT_LT(max_abs_diff(t1.q, a0.q), 1e-9) << "case " << c;
    ASSERT_LT(max_abs_diff(t1.qd, a0.qd), 1e-9) << "case " << c;
    ASSERT_LT(max_abs_diff(t1.qdd, a0.qdd), 1e-9) << "case " << c;
  }
}

TEST(PhaseProperties, BackAndForthIsNeverNaNAndMeetsBounceAtTb) {
  RandomJoints rng(seed() + 3);
  for (int c = 0; c < case_count(); ++c) {
    const int dof = rng.integer(1, 11);
    const Eigen::VectorXd q0 = rng.vector(dof, -2.0, 2.0);
    Bounce bounce{rng.vector(dof, -2.0, 2.0), rng.scalar(0.01, 0.99)};
    bounce.q[0] = q0[0];  // one joint not bounced, as the hand in a place movement
    const double T = rng.scalar(0.3, 4.0);
    const Phase p = Phase::back_and_forth(q0, bounce, T);
    for (double t : {0.0, T}) {
      const JointSample m = p.evaluate(t);
      ASSERT_FALSE(m.q.hasNaN() || m.qd.hasNaN() || m.qdd.hasNaN() || m.qddd.hasNaN())
          << "case " << c << " t_b " << bounce.t_b << " t " << t;
      ASSERT_TRUE(m.qdd.tail(dof - 1).allFinite() || bounce.t_b <= 0.25) << "case " << c;
      ASSERT_EQ(m.qdd[0], 0.0);
    }
    ASSERT_LT(max_abs_diff(p.evaluate(bounce.t_b * T).q, bounce.q), 1e-12) << "case " << c;
  }
}

TEST(TimingProperties, FinalStepMeetsTheLimitsAndThePreviousGridPointDoesNot) {
  RandomJoints rng(seed() + 4);
  const int cases = std::max(1, case_count() / 5);  // each case times a phase several times
  for (int c = 0; c < cases; ++c) {
    const int dof = rng.integer(1, 7);
    TimingOptions o;
    o.q_min = Eigen::VectorXd::Constant(dof, -2.5);
    o.q_max = Eigen::VectorXd::Constant(dof, 2.5);
    o.lambda = rng.vector(dof, 0.0, 1.0);
    o.omega_max = rng.vector(dof, 0.3, 1.5);
    o.alpha_max = rng.vector(dof, 0.05, 1.0);
    o.units = (c % 2) ? TimingUnits::kDegrees : TimingUnits::kRadians;
    const Eigen::VectorXd q0 = rng.vector(dof, -2.0, 2.0), q1 = rng.vector(dof, -2.0, 2.0);
    const Bounce bounce{rng.vector(dof, -2.0, 2.0), rng.scalar(0.3, 0.8)};
    const Phase p = Phase::composite(JointState::at_rest(q0), JointState::at_rest(q1), bounce, 1.0);
    const TimingResult r = compute_timing(p, o);
    ASSERT_EQ(r.status, TimingStatus::kOk) << "case " << c;
    ASSERT_NEAR(r.time_step, r.initial_time_step + r.rounds * o.epsilon_t, 1e-12);
    ASSERT_TRUE((r.peak_velocity.array() <= o.omega_max.array()).all()) << "case " << c;
    ASSERT_TRUE((r.peak_acceleration.array() <= o.alpha_max.array()).all()) << "case " << c;
    if (r.rounds > 0) {
      const RatePeaks before = find_rate_peaks(
          p.with_duration(r.steps * (r.time_step - o.epsilon_t)), r.steps * o.checks_per_step);
      const bool violated = (before.velocity.array() > o.omega_max.array()).any() ||
                            (before.acceleration.array() > o.alpha_max.array()).any();
      ASSERT_TRUE(violated) << "case " << c;
    }
  }
}

}  // namespace
}  // namespace hump
