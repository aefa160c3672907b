// Closed-form phases: boundary conditions, derivatives against finite differences, the
// back-and-forth term at its ends and at t_b, the paper's printed derivatives, hand-offs.
#include "hump/trajectory/phase.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "hump/trajectory/closed_forms.hpp"
#include "trajectory_test_util.hpp"

namespace hump {
namespace {

using test::derivatives_match_fd;
using test::max_abs_diff;
constexpr double kPi = std::numbers::pi;

Eigen::VectorXd vec(std::initializer_list<double> v) {
  Eigen::VectorXd x(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double e : v) x[i++] = e;
  return x;
}

JointState example_start() {
  return {vec({0.1, -0.4, 1.2}), vec({0.3, 0.0, -0.5}), vec({1.0, -2.0, 0.0})};
}
JointState example_target() {
  return {vec({1.3, 0.2, -0.7}), vec({-0.2, 0.6, 0.0}), vec({0.0, 1.5, -3.0})};
}

// ---------------------------------------------------------------- direct movement (22)

TEST(DirectMovement, MeetsAllSixBoundaryConditions) {
  const JointState a = example_start(), b = example_target();
  const Phase p = Phase::direct(a, b, 1.7);
  const JointState s = p.start_state(), e = p.end_state();
  EXPECT_LT(max_abs_diff(s.q, a.q), 1e-12);
  EXPECT_LT(max_abs_diff(s.qd, a.qd), 1e-12);
  EXPECT_LT(max_abs_diff(s.qdd, a.qdd), 1e-12);
  EXPECT_LT(max_abs_diff(e.q, b.q), 1e-12);
  EXPECT_LT(max_abs_diff(e.qd, b.qd), 1e-12);
  EXPECT_LT(max_abs_diff(e.qdd, b.qdd), 1e-12);
}

TEST(DirectMovement, NullBoundaryConditionsGiveMinimumJerkProfile) {
  // θ(t) = θ₀ + Δ(10τ³ − 15τ⁴ + 6τ⁵); peak speed 15Δ/(8T) at τ = 1/2.
  const Phase p =
      Phase::direct(JointState::at_rest(vec({0.0})), JointState::at_rest(vec({2.0})), 4.0);
  const JointSample m = p.evaluate(2.0);
  EXPECT_NEAR(m.q[0], 1.0, 1e-14);
  EXPECT_NEAR(m.qd[0], 15.0 * 2.0 / (8.0 * 4.0), 1e-14);
  EXPECT_NEAR(m.qdd[0], 0.0, 1e-14);
}

// The velocity, acceleration and jerk of (22) derived by hand in the paper's basis (see
// docs/trajectory.md), written out independently of the monomial form the library uses.
struct PaperBasis {
  double delta, w0, w1, a0, a1, T;
  double velocity(double x) const {
    return 30.0 / T * delta * (x * x - 2 * x * x * x + x * x * x * x) +
           w0 * (1 - 18 * x * x + 32 * x * x * x - 15 * x * x * x * x) +
           w1 * (-12 * x * x + 28 * x * x * x - 15 * x * x * x * x) +
           0.5 * a0 * T * (2 * x - 9 * x * x + 12 * x * x * x - 5 * x * x * x * x) +
           0.5 * a1 * T * (3 * x * x - 8 * x * x * x + 5 * x * x * x * x);
  }
  // (25) with the α_tar term corrected to +3τ (printed: −3τ). `printed` reproduces the misprint.
  double acceleration(double x, bool printed = false) const {
    const double first = printed ? -3.0 : 3.0;
    return 60.0 / (T * T) * delta * (x - 3 * x * x + 2 * x * x * x) +
           12.0 / T * w0 * (-3 * x + 8 * x * x - 5 * x * x * x) +
           12.0 / T * w1 * (-2 * x + 7 * x * x - 5 * x * x * x) +
           a0 * (1 - 9 * x + 18 * x * x - 10 * x * x * x) +
           a1 * (first * x - 12 * x * x + 10 * x * x * x);
  }
  double jerk(double x) const {
    return 60.0 / (T * T * T) * delta * (1 - 6 * x + 6 * x * x) +
           12.0 / (T * T) * w0 * (-3 + 16 * x - 15 * x * x) +
           12.0 / (T * T) * w1 * (-2 + 14 * x - 15 * x * x) + a0 / T * (-9 + 36 * x - 30 * x * x) +
           a1 / T * (3 - 24 * x + 30 * x * x);
  }
};

TEST(DirectMovement, MatchesDerivedPaperFormAndExposesTheAlphaTargetMisprint) {
  const JointState a = example_start(), b = example_target();
  const double T = 1.3;
  const Phase p = Phase::direct(a, b, T);
  for (int k = 0; k < 3; ++k) {
    const PaperBasis f{b.q[k] - a.q[k], a.qd[k], b.qd[k], a.qdd[k], b.qdd[k], T};
    for (double x : {0.0, 0.13, 0.5, 0.77, 1.0}) {
      const JointMotion m = p.evaluate_joint(k, x * T);
      EXPECT_NEAR(m.qd, f.velocity(x), 1e-12);
      EXPECT_NEAR(m.qdd, f.acceleration(x), 1e-11);
      EXPECT_NEAR(m.qddd, f.jerk(x), 1e-10);
    }
  }
  // As printed, (25) gives q̈(T) = α_tar·(−3 − 12 + 10) = −5·α_tar instead of α_tar.
  const PaperBasis f{0.0, 0.0, 0.0, 0.0, 1.0, T};
  EXPECT_NEAR(f.acceleration(1.0), 1.0, 1e-12);
  EXPECT_NEAR(f.acceleration(1.0, /*printed=*/true), -5.0, 1e-12);
}

TEST(DirectMovement, WithDurationKeepsAbsoluteBoundaryConditions) {
  const JointState a = example_start(), b = example_target();
  const Phase p = Phase::direct(a, b, 1.0).with_duration(3.0);
  EXPECT_EQ(p.duration(), 3.0);
  EXPECT_LT(max_abs_diff(p.start_state().qd, a.qd), 1e-12);
  EXPECT_LT(max_abs_diff(p.end_state().qdd, b.qdd), 1e-12);
  EXPECT_LT(max_abs_diff(p.end_state().q, b.q), 1e-12);
}

// --------------------------------------------------------------- back-and-forth (14)

TEST(BackAndForthShape, ExponentMakesTbMapToOneHalf) {
  for (double tb : {0.1, 0.25, 0.3, 0.5, 0.7, 0.95}) {
    const double theta = back_and_forth_exponent(tb);
    EXPECT_NEAR(std::pow(tb, theta), 0.5, 1e-15) << tb;
  }
  EXPECT_EQ(back_and_forth_exponent(0.5), 1.0);
  EXPECT_THROW(back_and_forth_exponent(0.0), std::invalid_argument);
  EXPECT_THROW(back_and_forth_exponent(1.0), std::invalid_argument);
}

TEST(BackAndForthShape, ValueAndTwoDerivativesVanishAtBothEnds) {
  for (double tb : {0.3, 0.4, 0.5, 0.6, 0.7, 0.9}) {
    for (double x : {0.0, 1.0}) {
      const ShapeDerivatives d = back_and_forth_shape(x, tb);
      EXPECT_EQ(d.s, 0.0) << "t_b " << tb << " tau " << x;
      EXPECT_NEAR(d.ds, 0.0, 1e-12) << "t_b " << tb << " tau " << x;
      EXPECT_NEAR(d.d2s, 0.0, 1e-12) << "t_b " << tb << " tau " << x;
    }
  }
}

TEST(BackAndForthShape, PassesBouncePostureAtTbWhichIsThePeakOnlyAtOneHalf) {
  for (double tb : {0.3, 0.5, 0.7}) {
    const ShapeDerivatives d = back_and_forth_shape(tb, tb);
    // τ(1−τ)/(t_b(1−t_b)) = 1 and sin²(π t_b^ϑ) = sin²(π/2) = 1.
    EXPECT_NEAR(d.s, 1.0, 1e-14) << tb;
    // ds/dτ = (1 − 2t_b)/(t_b(1 − t_b)) there (the sin(2π·½) term vanishes).
    EXPECT_NEAR(d.ds, (1 - 2 * tb) / (tb * (1 - tb)), 1e-12) << tb;
    double peak = 0.0;
    for (int i = 0; i <= 10000; ++i) peak = std::max(peak, back_and_forth_shape(i / 1e4, tb).s);
    if (tb == 0.5)
      EXPECT_NEAR(peak, 1.0, 1e-12);
    else
      EXPECT_GT(peak, 1.01) << "the trajectory overshoots θ_b for t_b = " << tb;
  }
}

TEST(BackAndForthShape, DerivativesMatchFiniteDifferences) {
  for (double tb : {0.27, 0.3, 0.45, 0.5, 0.6, 0.7, 0.9}) {
    for (double x : {0.05, 0.2, 0.5, 0.71, 0.95}) {
      const double h = 1e-6;
      const ShapeDerivatives lo = back_and_forth_shape(x - h, tb);
      const ShapeDerivatives mid = back_and_forth_shape(x, tb);
      const ShapeDerivatives hi = back_and_forth_shape(x + h, tb);
      const double scale = 1.0 + std::abs(mid.d3s);
      EXPECT_NEAR((hi.s - lo.s) / (2 * h), mid.ds, 1e-7 * scale) << tb << " " << x;
      EXPECT_NEAR((hi.ds - lo.ds) / (2 * h), mid.d2s, 1e-6 * scale) << tb << " " << x;
      EXPECT_NEAR((hi.d2s - lo.d2s) / (2 * h), mid.d3s, 1e-5 * scale) << tb << " " << x;
    }
  }
}

TEST(BackAndForthShape, PrintedVelocityTermHasTheWrongPowerOfTau) {
  // (24) prints (1−τ)πϑ τ^(ϑ−1) sin(2πτ^ϑ); the derivative of (14) has τ^ϑ.
  const double tb = 0.5, x = 0.3, theta = 1.0, c = 4.0;
  const double h = std::pow(std::sin(kPi * x), 2);
  const double printed = c * ((1 - 2 * x) * h + (1 - x) * kPi * theta * std::pow(x, theta - 1) *
                                                    std::sin(2 * kPi * x));
  const double derived =
      c * ((1 - 2 * x) * h + (1 - x) * kPi * theta * std::pow(x, theta) * std::sin(2 * kPi * x));
  const ShapeDerivatives d = back_and_forth_shape(x, tb);
  EXPECT_NEAR(d.ds, derived, 1e-13);
  EXPECT_GT(std::abs(d.ds - printed), 1.0);
}

TEST(BackAndForthShape, PrintedAccelerationIsRightOnlyForTbOneHalf) {
  // (25) as printed, bracket times 2/(t_b(1−t_b)), in τ units.
  auto printed = [](double x, double tb) {
    const double th = back_and_forth_exponent(tb), u = std::pow(x, th);
    return 2.0 / (tb * (1 - tb)) *
           (-std::pow(std::sin(kPi * u), 2) +
            kPi * kPi * th * th * (1 - x) * std::pow(x, 2 * th - 1) * std::cos(2 * kPi * u) +
            (1 - 2 * x) * kPi * th * std::pow(x, th - 1) * std::sin(2 * kPi * u));
  };
  EXPECT_NEAR(back_and_forth_shape(0.3, 0.5).d2s, printed(0.3, 0.5), 1e-12);
  // For ϑ ≠ 1 it misses (1−τ)πϑ(ϑ−1)τ^(ϑ−1) sin(2πτ^ϑ) inside the bracket.
  for (double tb : {0.3, 0.7}) {
    const double x = 0.2, th = back_and_forth_exponent(tb);
    const double missing = 2.0 / (tb * (1 - tb)) * 0.5 * kPi * th * (th - 1) * (1 - x) *
                           std::pow(x, th - 1) * std::sin(2 * kPi * std::pow(x, th));
    EXPECT_GT(std::abs(missing), 0.1);
    EXPECT_NEAR(back_and_forth_shape(x, tb).d2s, printed(x, tb) + missing, 1e-11) << tb;
  }
}

TEST(BackAndForthShape, LimitsAtTauZeroAreFiniteOrSignedInfinityNeverNaN) {
  for (double tb : {0.01, 0.1, 0.2, 0.25, 0.3, 0.45, 0.5, 0.55, 0.9, 0.99}) {
    for (double x : {0.0, 1e-300, 1e-12, 1e-6, 0.5, 1.0 - 1e-12, 1.0}) {
      const ShapeDerivatives d = back_and_forth_shape(x, tb);
      EXPECT_FALSE(std::isnan(d.s) || std::isnan(d.ds) || std::isnan(d.d2s) || std::isnan(d.d3s))
          << "t_b " << tb << " tau " << x;
      EXPECT_TRUE(std::isfinite(d.s) && std::isfinite(d.ds)) << "t_b " << tb << " tau " << x;
    }
  }
  // s ≈ cπ²τ^(1+2ϑ) near 0: t_b < 1/4 (ϑ < 1/2) has unbounded acceleration at the start.
  EXPECT_EQ(back_and_forth_shape(0.0, 0.2).d2s, std::numeric_limits<double>::infinity());
  // t_b = 1/4: s ≈ cπ²τ², so s''(0) = 2cπ² with c = 1/(¼·¾) = 16/3.
  EXPECT_NEAR(back_and_forth_shape(0.0, 0.25).d2s, 2 * kPi * kPi * 16.0 / 3.0, 1e-12);
  // t_b ∈ (1/4, 1/2): acceleration starts at 0, jerk is unbounded there.
  EXPECT_EQ(back_and_forth_shape(0.0, 0.3).d2s, 0.0);
  EXPECT_EQ(back_and_forth_shape(0.0, 0.3).d3s, std::numeric_limits<double>::infinity());
  EXPECT_EQ(back_and_forth_shape(0.0, 0.7).d3s, 0.0);
}

TEST(BackAndForthShape, FiniteJerkLimitsAtTauZeroMatchOneSidedDifferences) {
  // t_b = 1/2: s'''(0) = 6cπ², c = 4. t_b = 1/4: s'''(0) = −6c(π² + π⁴/3), c = 16/3.
  for (double tb : {0.5, 0.25}) {
    const double h = 1e-7;
    const ShapeDerivatives zero = back_and_forth_shape(0.0, tb);
    const double one_sided = (back_and_forth_shape(h, tb).d2s - zero.d2s) / h;
    EXPECT_NEAR(one_sided, zero.d3s, 1e-4 * std::abs(zero.d3s)) << tb;
  }
  EXPECT_NEAR(back_and_forth_shape(0.0, 0.5).d3s, 24 * kPi * kPi, 1e-11);
}

TEST(BackAndForthPhase, ZeroAmplitudeJointsStayFiniteWhereTheShapeIsSingular) {
  // A place movement keeps the hand joints at θ₀: amplitude 0 there, even with t_b < 1/4.
  const Phase p = Phase::back_and_forth(vec({0.0, 1.0}), Bounce{vec({0.5, 1.0}), 0.2}, 2.0);
  const JointSample m = p.evaluate(0.0);
  EXPECT_EQ(m.qdd[1], 0.0);
  EXPECT_EQ(m.qddd[1], 0.0);
  EXPECT_TRUE(std::isinf(m.qdd[0]));
  EXPECT_EQ(p.evaluate_joint(1, 0.0).qdd, 0.0);
}

TEST(BackAndForthPhase, ReturnsToStartAndReachesBounceAtTb) {
  const Eigen::VectorXd q0 = vec({0.2, -0.3}), qb = vec({0.9, -1.0});
  for (double tb : {0.3, 0.5, 0.7}) {
    const Phase p = Phase::back_and_forth(q0, Bounce{qb, tb}, 2.5);
    EXPECT_LT(max_abs_diff(p.evaluate(tb * 2.5).q, qb), 1e-12);
    const JointState e = p.end_state();
    EXPECT_LT(max_abs_diff(e.q, q0), 1e-12);
    EXPECT_LT(e.qd.cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT(e.qdd.cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT(max_abs_diff(p.target_position(), q0), 1e-15);
  }
}

// ---------------------------------------------------------------- approach (26), retreat (29)

// The paper's (26) stops with q̈(T) = −5Δ/T²: an acceleration jump at the grasp, unbounded jerk.
// The approach keeps (26)'s start — q̇ = 5Δ/(4T), q̈ = 0, what the transport hands over — and
// stops at rest with zero acceleration: the quintic (22) with those ends.
TEST(Approach, StartsAsTheFormula26AndStopsAtRestWithZeroAcceleration) {
  const Eigen::VectorXd q0 = vec({0.4, -0.2}), qa = vec({0.6, -0.5});
  const double T = 0.8;
  const Eigen::VectorXd delta = qa - q0;
  const Phase p = Phase::approach(q0, qa, T);
  const JointState s = p.start_state(), e = p.end_state();
  const Eigen::VectorXd w0 = 5.0 / (4.0 * T) * delta;
  EXPECT_LT(max_abs_diff(s.q, q0), 1e-15);
  EXPECT_LT(max_abs_diff(s.qd, w0), 1e-14);
  EXPECT_LT(s.qdd.cwiseAbs().maxCoeff(), 1e-14);  // not α₀ = 4ω₀/T as the text claims
  EXPECT_LT(max_abs_diff(e.q, qa), 1e-14);
  EXPECT_LT(e.qd.cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT(e.qdd.cwiseAbs().maxCoeff(), 1e-13);  // (26) has −5Δ/T² here
  // q̇ = (Δ/T)(1 − τ)²(5/4 + 5τ/2 + 45τ²/4): the sign of Δ throughout (monotone in position),
  // at most 1.19 × the start speed, and from τ = 0.4 on falling to rest.
  double peak = 0.0, previous = 1e300;
  for (int i = 0; i <= 200; ++i) {
    const double x = i / 200.0;
    const JointSample m = p.evaluate(x * T);
    const double f = (1 - x) * (1 - x) * (1.25 + 2.5 * x + 11.25 * x * x);
    EXPECT_LT(max_abs_diff(m.qd, delta * (f / T)), 1e-13);
    EXPECT_GE(m.qd[0] * delta[0], -1e-15);
    EXPECT_GE(m.qd[1] * delta[1], -1e-15);
    peak = std::max(peak, std::abs(m.qd[1]));
    if (x >= 0.4) {
      EXPECT_LE(std::abs(m.qd[1]), previous + 1e-15);
      previous = std::abs(m.qd[1]);
    }
  }
  EXPECT_LT(peak, 1.19 * std::abs(w0[1]));
  // It is the direct movement (22) from (26)'s start state to rest.
  const Phase d = Phase::direct(s, JointState::at_rest(qa), T);
  for (double x : {0.1, 0.37, 0.8})
    EXPECT_LT(max_abs_diff(d.evaluate(x * T).q, p.evaluate(x * T).q), 1e-14);
}

TEST(Retreat, EndsWithTenThirdsSpeedAndTwentyThirdsAcceleration) {
  const Eigen::VectorXd q0 = vec({0.4, -0.2}), qr = vec({0.7, -0.1});
  const double T = 0.6;
  const Eigen::VectorXd delta = qr - q0;
  const Phase p = Phase::retreat(q0, qr, T);
  const JointState s = p.start_state(), e = p.end_state();
  EXPECT_LT(max_abs_diff(s.q, q0), 1e-15);
  EXPECT_LT(s.qd.cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT(s.qdd.cwiseAbs().maxCoeff(), 1e-15);
  const Eigen::VectorXd w_tar = 10.0 / (3.0 * T) * delta;
  EXPECT_LT(max_abs_diff(e.q, qr), 1e-14);
  EXPECT_LT(max_abs_diff(e.qd, w_tar), 1e-13);
  EXPECT_LT(max_abs_diff(e.qdd, 20.0 / (3.0 * T * T) * delta), 1e-12);
  // (30) and (31) hold as printed: q̇ = ω_tar(2τ³ − τ⁴), q̈ = α_tar(3τ² − 2τ³), α_tar = 2ω_tar/T.
  for (double x : {0.25, 0.5, 0.9}) {
    const JointSample m = p.evaluate(x * T);
    EXPECT_LT(max_abs_diff(m.qd, w_tar * (2 * std::pow(x, 3) - std::pow(x, 4))), 1e-13);
    EXPECT_LT(max_abs_diff(m.qdd, (2.0 / T) * w_tar * (3 * x * x - 2 * std::pow(x, 3))), 1e-12);
  }
}

// -------------------------------------------------------------- derivatives of every phase

TEST(AllPhases, DerivativesMatchCentralFiniteDifferences) {
  const JointState a = example_start(), b = example_target();
  const Eigen::VectorXd qb = vec({0.9, 0.8, 0.1});
  std::vector<Phase> phases = {
      Phase::direct(a, b, 1.4),
      Phase::approach(a.q, b.q, 0.7),
      Phase::retreat(a.q, b.q, 0.9),
  };
  for (double tb : {0.3, 0.5, 0.7}) {
    phases.push_back(Phase::back_and_forth(a.q, Bounce{qb, tb}, 1.8));
    phases.push_back(Phase::composite(a, b, Bounce{qb, tb}, 2.1));
  }
  for (const Phase& p : phases)
    for (double x : {0.02, 0.1, 0.33, 0.5, 0.66, 0.9, 0.98})
      EXPECT_TRUE(derivatives_match_fd(p, x * p.duration()));
}

TEST(Composite, IsDirectPlusBackAndForthAndKeepsTheDirectBoundaryConditions) {
  const JointState a = example_start(), b = example_target();
  const Bounce bounce{vec({0.9, 0.8, 0.1}), 0.4};
  const double T = 2.0;
  const Phase c = Phase::composite(a, b, bounce, T);
  const Phase d = Phase::direct(a, b, T);
  const Phase f = Phase::back_and_forth(a.q, bounce, T);
  for (double t : {0.3, 1.0, 1.7}) {
    const JointSample mc = c.evaluate(t), md = d.evaluate(t), mf = f.evaluate(t);
    EXPECT_LT(max_abs_diff(mc.q, md.q + mf.q - a.q), 1e-14);
    EXPECT_LT(max_abs_diff(mc.qd, md.qd + mf.qd), 1e-13);
    EXPECT_LT(max_abs_diff(mc.qddd, md.qddd + mf.qddd), 1e-11);
  }
  const JointState s = c.start_state(), e = c.end_state();
  EXPECT_LT(max_abs_diff(s.qd, a.qd), 1e-12);
  EXPECT_LT(max_abs_diff(s.qdd, a.qdd), 1e-12);
  EXPECT_LT(max_abs_diff(e.q, b.q), 1e-12);
  EXPECT_LT(max_abs_diff(e.qd, b.qd), 1e-12);
  EXPECT_LT(max_abs_diff(e.qdd, b.qdd), 1e-12);
}

// ------------------------------------------------------------------------- hand-offs

TEST(HandOff, RetreatTransportApproachJoinContinuouslyUpToAcceleration) {
  const Eigen::VectorXd q_grasp = vec({0.2, 0.5, -0.3, 1.0});
  const Eigen::VectorXd q_ret = vec({0.3, 0.45, -0.2, 1.0});
  const Eigen::VectorXd q_tran = vec({-0.8, 1.1, 0.4, 0.6});
  const Eigen::VectorXd q_app = vec({-0.85, 1.2, 0.45, 0.6});
  const Eigen::VectorXd q_b = vec({-0.2, 1.4, 0.9, 0.8});
  const Phase retreat = Phase::retreat(q_grasp, q_ret, 0.6);
  const Phase approach = Phase::approach(q_tran, q_app, 0.5);
  for (double tb : {0.3, 0.5, 0.7}) {
    // The transport starts in the retreat's end state and ends in the approach's start state.
    const JointState from = retreat.end_state(), to = approach.start_state();
    const Phase transport = Phase::composite(from, to, Bounce{q_b, tb}, 2.3);
    const JointState t0 = transport.start_state(), t1 = transport.end_state();
    EXPECT_LT(max_abs_diff(t0.q, from.q), 1e-9);
    EXPECT_LT(max_abs_diff(t0.qd, from.qd), 1e-9);
    EXPECT_LT(max_abs_diff(t0.qdd, from.qdd), 1e-9);
    EXPECT_LT(max_abs_diff(t1.q, to.q), 1e-9);
    EXPECT_LT(max_abs_diff(t1.qd, to.qd), 1e-9);
    EXPECT_LT(max_abs_diff(t1.qdd, to.qdd), 1e-9);
    // The hand-off values are the ones DESIGN.md states.
    EXPECT_LT(max_abs_diff(from.qd, 10.0 / (3 * 0.6) * (q_ret - q_grasp)), 1e-12);
    EXPECT_LT(max_abs_diff(from.qdd, 20.0 / (3 * 0.36) * (q_ret - q_grasp)), 1e-12);
    EXPECT_LT(max_abs_diff(to.qd, 5.0 / (4 * 0.5) * (q_app - q_tran)), 1e-12);
    EXPECT_LT(to.qdd.cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(HandOff, ADirectTransportFromRestIntoTheApproachIsContinuous) {
  const Eigen::VectorXd q0 = vec({0.0, 0.0}), q_tran = vec({1.0, -0.5}), q_app = vec({1.1, -0.6});
  const Phase approach = Phase::approach(q_tran, q_app, 0.4);
  const Phase transport = Phase::direct(JointState::at_rest(q0), approach.start_state(), 1.5);
  const JointState end = transport.end_state(), start = approach.start_state();
  EXPECT_LT(max_abs_diff(end.q, start.q), 1e-9);
  EXPECT_LT(max_abs_diff(end.qd, start.qd), 1e-9);
  EXPECT_LT(max_abs_diff(end.qdd, start.qdd), 1e-9);
  // Handing over an acceleration of the paper's "α₀ = 4ω₀/T" would leave a jump of that size.
  EXPECT_GT((4.0 / 0.4 * start.qd - end.qdd).cwiseAbs().maxCoeff(), 1.0);
  // The whole movement ends at rest: q̇ = q̈ = 0 at the grasp.
  const JointState stop = approach.end_state();
  EXPECT_LT(stop.qd.cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(stop.qdd.cwiseAbs().maxCoeff(), 1e-12);
}

// ------------------------------------------------------------------- sampling, errors

TEST(Sampling, StepsPlusOneSamplesEndingExactlyAtT) {
  const Phase p =
      Phase::composite(example_start(), example_target(), Bounce{vec({0.9, 0.8, 0.1}), 0.5}, 0.7);
  const SampledTrajectory s = p.sample(7);
  ASSERT_EQ(s.samples(), 8);
  EXPECT_EQ(s.q.rows(), 3);
  EXPECT_EQ(s.t[0], 0.0);
  EXPECT_EQ(s.t[7], 0.7);
  for (int i = 0; i <= 7; ++i) {
    EXPECT_NEAR(s.t[i], i * 0.1, 1e-15);
    const JointSample m = p.evaluate(s.t[i]);
    EXPECT_EQ(s.q.col(i), m.q);
    EXPECT_EQ(s.qdd.col(i), m.qdd);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(p.evaluate_joint(k, s.t[i]).qddd, m.qddd[k], 1e-12 * std::abs(m.qddd[k]));
  }
  const SampledTrajectory dense = p.sample_at(Eigen::VectorXd::LinSpaced(71, 0.0, 0.7));
  EXPECT_EQ(dense.qd.cols(), 71);
  EXPECT_LT(max_abs_diff(dense.qd.col(70), s.qd.col(7)), 1e-15);
}

TEST(Errors, ContractViolationsThrowWithTheOffendingValue) {
  const JointState a = example_start(), b = example_target();
  try {
    Phase::direct(a, b, -1.0);
    FAIL() << "negative duration accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("-1"), std::string::npos) << e.what();
  }
  JointState short_target = b;
  short_target.qd = vec({0.0, 0.0});
  EXPECT_THROW(Phase::direct(a, short_target, 1.0), std::invalid_argument);
  JointState nan_start = a;
  nan_start.qdd[1] = std::nan("");
  EXPECT_THROW(Phase::direct(nan_start, b, 1.0), std::invalid_argument);
  EXPECT_THROW(Phase::composite(a, b, Bounce{a.q, 1.0}, 1.0), std::invalid_argument);
  const Phase p = Phase::retreat(a.q, b.q, 1.0);
  EXPECT_THROW(p.evaluate(1.01), std::out_of_range);
  EXPECT_THROW(p.evaluate(-1e-3), std::out_of_range);
  EXPECT_NO_THROW(p.evaluate(1.0 + 1e-14));
  EXPECT_THROW(p.evaluate_joint(3, 0.5), std::out_of_range);
  EXPECT_THROW(p.sample(0), std::invalid_argument);
  EXPECT_THROW(back_and_forth_shape(1.5, 0.5), std::out_of_range);
}

TEST(PhaseKindNames, AreStable) {
  EXPECT_EQ(to_string(PhaseKind::kComposite), "composite");
  EXPECT_EQ(to_string(PhaseKind::kBackAndForth), "back_and_forth");
  EXPECT_EQ(Phase::approach(vec({0.0}), vec({1.0}), 1.0).kind(), PhaseKind::kApproach);
}

}  // namespace
}  // namespace hump
