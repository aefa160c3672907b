// Timing law (32)–(37): hand-computed cases. Expected values are computed here from the
// formulas (the minimum-jerk profile s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ and its known peaks), with the
// numbers worked out in the comments; they never come from the code under test.
#include "hump/trajectory/timing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <stdexcept>

namespace hump {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const double kSqrt3 = std::sqrt(3.0);

double min_jerk(double x) { return x * x * x * (10.0 - 15.0 * x + 6.0 * x * x); }

// Largest |s(τ_i) − s(τ_{i−1})| over τ_i = i/N, for a unit minimum-jerk move.
double largest_min_jerk_step(int steps) {
  double best = 0.0;
  for (int i = 1; i <= steps; ++i)
    best = std::max(best, min_jerk(double(i) / steps) - min_jerk(double(i - 1) / steps));
  return best;
}

// Rest-to-rest direct movement of the first joint by `delta` rad.
Phase single_move(int dof, double from, double delta) {
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(dof);
  q0[0] = from;
  Eigen::VectorXd q1 = q0;
  q1[0] += delta;
  return Phase::direct(JointState::at_rest(q0), JointState::at_rest(q1), 1.0);
}

TimingOptions uniform_options(int dof, double half_range, double omega, double alpha, double lambda,
                              TimingUnits units) {
  TimingOptions o;
  o.q_min = Eigen::VectorXd::Constant(dof, -half_range);
  o.q_max = Eigen::VectorXd::Constant(dof, half_range);
  o.omega_max = Eigen::VectorXd::Constant(dof, omega);
  o.alpha_max = Eigen::VectorXd::Constant(dof, alpha);
  o.lambda = Eigen::VectorXd::Constant(dof, lambda);
  o.units = units;
  return o;
}

// ------------------------------------------------------------------------ (36)

TEST(StepsFromDistance, HandComputedCases) {
  const Eigen::VectorXd lo = Eigen::VectorXd::Constant(1, -5.0), hi = -lo;
  auto one = [](double v) { return Eigen::VectorXd::Constant(1, v); };
  // 5 + 45·1/10 = 9.5 → 10
  EXPECT_EQ(steps_from_distance(one(0.0), one(1.0), lo, hi, 5, 50), 10);
  // 5 + 45·2/10 = 14 exactly → 14, not 15
  EXPECT_EQ(steps_from_distance(one(0.0), one(2.0), lo, hi, 5, 50), 14);
  EXPECT_EQ(steps_from_distance(one(0.0), one(0.0), lo, hi, 5, 50), 5);
  // Beyond the limit span (posture outside the limits): clamped to N_max.
  EXPECT_EQ(steps_from_distance(one(-9.0), one(9.0), lo, hi, 5, 50), 50);
  EXPECT_THROW(steps_from_distance(one(0.0), one(1.0), hi, hi, 5, 50), std::invalid_argument);
  EXPECT_THROW(steps_from_distance(one(0.0), one(1.0), lo, hi, 6, 5), std::invalid_argument);
}

TEST(StepsFromDistance, DesignNoteTwoRadianTransportGivesTwelve) {
  // 11 joints of range 4 rad: ‖θ_M − θ_m‖ = 4√11 = 13.2665; a 2 rad move:
  // 5 + 45·2/13.2665 = 11.784 → 12, whether one joint moves 2 rad or all share it.
  const Eigen::VectorXd lo = Eigen::VectorXd::Constant(11, -2.0), hi = -lo;
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(11);
  Eigen::VectorXd one_joint = q0;
  one_joint[0] = 2.0;
  const Eigen::VectorXd shared = Eigen::VectorXd::Constant(11, 2.0 / std::sqrt(11.0));
  EXPECT_EQ(steps_from_distance(q0, one_joint, lo, hi, 5, 50), 12);
  EXPECT_EQ(steps_from_distance(q0, shared, lo, hi, 5, 50), 12);
}

// ------------------------------------------------------------------ (32)–(37)

TEST(Timing, SingleJointRadiansHandComputed) {
  // Limits ±5 rad, a 1 rad rest-to-rest move: N = 10 (above). For even N the largest step is
  // s(1/2) − s(2/5) = 0.5 − 0.31744 = 0.18256 rad. ω_max = 1 rad/s, λ = 1 s:
  // T = 10·0.18256/1 + ln(1 + 1) = 1.82560 + 0.69315 = 2.51875 s, Δt = 0.251875 s.
  const TimingOptions o = uniform_options(1, 5.0, 1.0, 10.0, 1.0, TimingUnits::kRadians);
  const TimingResult r = compute_timing(single_move(1, 0.0, 1.0), o);
  const double step = 0.5 - min_jerk(0.4);
  const double T = 10 * step / 1.0 + std::log(2.0);
  ASSERT_EQ(r.status, TimingStatus::kOk);
  EXPECT_EQ(r.steps, 10);
  EXPECT_NEAR(step, 0.18256, 1e-12);
  EXPECT_NEAR(r.variation[0], 1.0, 1e-12);
  EXPECT_NEAR(r.max_step[0], step, 1e-12);
  EXPECT_NEAR(r.joint_durations[0], T, 1e-12);
  EXPECT_NEAR(r.duration, 2.518747, 1e-6);
  EXPECT_NEAR(r.initial_time_step, T / 10, 1e-12);
  // Peaks 15/(8T) = 0.744 rad/s and (10/√3)/T² = 0.910 rad/s² are within the limits.
  EXPECT_EQ(r.rounds, 0);
  EXPECT_EQ(r.time_step, r.initial_time_step);
  EXPECT_NEAR(r.final_duration, T, 1e-12);
  EXPECT_NEAR(r.peak_velocity[0], 15.0 / (8.0 * T), 1e-12);
  EXPECT_NEAR(r.peak_acceleration[0], 10.0 / kSqrt3 / (T * T), 1e-12);
  EXPECT_TRUE(r);
}

TEST(Timing, SingleJointDegreesHandComputed) {
  // Same move in degrees: Δθ = 57.29578°, the ratio N·Δθ_max/ω_max is unit-free, so
  // T = 1.82560 + ln(1 + 57.29578) = 1.82560 + 4.06553 = 5.89113 s, Δt = 0.589113 s.
  const TimingOptions o = uniform_options(1, 5.0, 1.0, 10.0, 1.0, TimingUnits::kDegrees);
  const TimingResult r = compute_timing(single_move(1, 0.0, 1.0), o);
  const double T = 10 * (0.5 - min_jerk(0.4)) + std::log(1.0 + 180.0 / std::numbers::pi);
  ASSERT_EQ(r.status, TimingStatus::kOk);
  EXPECT_EQ(r.steps, 10);
  EXPECT_NEAR(r.duration, T, 1e-12);
  EXPECT_NEAR(r.duration, 5.891130, 1e-6);
  EXPECT_NEAR(r.initial_time_step, T / 10, 1e-12);
  EXPECT_EQ(r.rounds, 0);
}

TEST(Timing, WeightedMeanOverJoints) {
  // Two joints in ±5 rad: Δ = (1, −0.5) rad, ‖Δ‖ = 1.1180, span = 10√2 = 14.142:
  // 5 + 45·0.079057 = 8.558 → N = 9. Odd N: largest step s(5/9) − s(4/9) = 0.206625 per rad.
  // ω_max = (1, 0.5) rad/s, λ = (1, 2) s, radians:
  //   T₁ = 9·0.206625/1 + 1·ln 2 = 1.859625 + 0.693147 = 2.552772 s
  //   T₂ = 9·0.103313/0.5 + 2·ln 1.5 = 1.859625 + 0.810930 = 2.670555 s
  //   T = (1·1·T₁ + 2·0.5·T₂)/(1·1 + 2·0.5) = 2.611664 s
  TimingOptions o = uniform_options(2, 5.0, 1.0, 10.0, 1.0, TimingUnits::kRadians);
  o.omega_max[1] = 0.5;
  o.lambda[1] = 2.0;
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(2);
  Eigen::VectorXd q1(2);
  q1 << 1.0, -0.5;
  const Phase p = Phase::direct(JointState::at_rest(q0), JointState::at_rest(q1), 1.0);
  const TimingResult r = compute_timing(p, o);
  const double step = largest_min_jerk_step(9);
  const double T1 = 9 * step / 1.0 + 1.0 * std::log(2.0);
  const double T2 = 9 * 0.5 * step / 0.5 + 2.0 * std::log(1.5);
  ASSERT_EQ(r.status, TimingStatus::kOk);
  EXPECT_EQ(r.steps, 9);
  EXPECT_NEAR(step, 1.0 - 2.0 * min_jerk(4.0 / 9.0), 1e-12);
  EXPECT_NEAR(r.joint_durations[0], T1, 1e-12);
  EXPECT_NEAR(r.joint_durations[1], T2, 1e-12);
  EXPECT_NEAR(r.variation[1], 0.5, 1e-12);
  EXPECT_NEAR(r.duration, (T1 + T2) / 2.0, 1e-12);
  EXPECT_NEAR(r.duration, 2.611664, 1e-6);
  EXPECT_NEAR(r.initial_time_step, r.duration / 9, 1e-12);
}

TEST(Timing, EpsilonLoopStopsAtTheFirstGridPointMeetingTheLimits) {
  // A 2 rad move in ±6 rad: 5 + 45·2/12 = 12.5 → N = 13; largest step 2·0.143663 rad.
  // ω_max = 2 rad/s, α_max = 0.1 rad/s², λ = 0.5 s, radians:
  //   T = 13·0.287326/2 + 0.5·ln 3 = 1.867608 + 0.549306 = 2.416923 s, Δt₀ = 0.185917 s.
  // Peak |q̈| = (10/√3)·2/(13Δt)² ≤ 0.1 needs 13Δt ≥ 10.7457 s, Δt ≥ 0.826592 s:
  //   rounds = ⌈(0.826592 − 0.185917)/0.02⌉ = ⌈32.03⌉ = 33, Δt = 0.845917 s.
  const TimingOptions o = uniform_options(1, 6.0, 2.0, 0.1, 0.5, TimingUnits::kRadians);
  const TimingResult r = compute_timing(single_move(1, -1.0, 2.0), o);
  const double T = 13 * 2.0 * largest_min_jerk_step(13) / 2.0 + 0.5 * std::log(3.0);
  const double dt0 = T / 13;
  const double dt_needed = std::sqrt(10.0 / kSqrt3 * 2.0 / 0.1) / 13;
  const int rounds = static_cast<int>(std::ceil((dt_needed - dt0) / 0.02));
  ASSERT_EQ(r.status, TimingStatus::kOk);
  EXPECT_EQ(r.steps, 13);
  EXPECT_NEAR(r.duration, T, 1e-12);
  EXPECT_NEAR(r.initial_time_step, 0.185917, 1e-6);
  EXPECT_EQ(rounds, 33);
  EXPECT_EQ(r.rounds, rounds);
  EXPECT_NEAR(r.time_step, dt0 + rounds * 0.02, 1e-12);
  EXPECT_NEAR(r.time_step, 0.845917, 1e-6);
  EXPECT_NEAR(r.final_duration, 13 * r.time_step, 1e-12);
  // Met at this grid point, violated at the previous one (closed-form peak).
  auto peak_acc = [](double dt) { return 10.0 / kSqrt3 * 2.0 / std::pow(13 * dt, 2); };
  EXPECT_LE(peak_acc(r.time_step), 0.1);
  EXPECT_GT(peak_acc(r.time_step - 0.02), 0.1);
  EXPECT_NEAR(r.peak_acceleration[0], peak_acc(r.time_step), 1e-12);
  // The dense check agrees at the previous grid point.
  const Phase previous = single_move(1, -1.0, 2.0).with_duration(13 * (r.time_step - 0.02));
  EXPECT_GT(find_rate_peaks(previous, 130).acceleration[0], 0.1);
}

TEST(Timing, DesignNoteShape) {
  // DESIGN.md: ω_max = 50°/s, a 2 rad transport, N = 12, T ≈ 5.2 s, Δt 0.433 s raised by the
  // ε_t loop. Here: 11 joints of range 4 rad, joint 0 moves 2 rad (N = 12, above), degrees,
  // λ = 0.2 s, α_max = 10°/s² (ARoS). Largest step 2·0.153381 = 0.306761 rad:
  //   T = 12·0.306761/0.872665 + 0.2·ln(1 + 114.5916) = 4.218222 + 0.950060 = 5.168282 s,
  //   Δt₀ = 0.430690 s. Peak |q̈| = (10/√3)·2/T² ≤ 0.174533 needs T ≥ 8.1338 s,
  //   Δt ≥ 0.677821 s: ⌈12.36⌉ = 13 rounds, Δt = 0.690690 s.
  const TimingOptions o =
      uniform_options(11, 2.0, 50 * kDeg, 10 * kDeg, 0.2, TimingUnits::kDegrees);
  const TimingResult r = compute_timing(single_move(11, -1.0, 2.0), o);
  const double T =
      12 * 2.0 * largest_min_jerk_step(12) / (50 * kDeg) + 0.2 * std::log(1.0 + 2.0 / kDeg);
  const double dt_needed = std::sqrt(10.0 / kSqrt3 * 2.0 / (10 * kDeg)) / 12;
  const int rounds = static_cast<int>(std::ceil((dt_needed - T / 12) / 0.02));
  ASSERT_EQ(r.status, TimingStatus::kOk);
  EXPECT_EQ(r.steps, 12);
  EXPECT_NEAR(r.duration, T, 1e-12);
  EXPECT_NEAR(r.duration, 5.168282, 1e-6);
  EXPECT_NEAR(r.initial_time_step, 0.430690, 1e-6);
  EXPECT_EQ(rounds, 13);
  EXPECT_EQ(r.rounds, 13);
  EXPECT_NEAR(r.time_step, 0.690690, 1e-6);
  for (int k = 1; k < 11; ++k) EXPECT_EQ(r.joint_durations[k], 0.0);
}

TEST(Timing, ZeroMovementIsReportedNotDividedByZero) {
  const TimingOptions o = uniform_options(3, 2.0, 1.0, 1.0, 1.0, TimingUnits::kDegrees);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(3, 0.4);
  const TimingResult r =
      compute_timing(Phase::direct(JointState::at_rest(q), JointState::at_rest(q), 1.0), o);
  EXPECT_EQ(r.status, TimingStatus::kZeroMovement);
  EXPECT_EQ(r.steps, 5);
  EXPECT_EQ(r.duration, 0.0);
  EXPECT_EQ(r.time_step, 0.0);
  EXPECT_TRUE(r.limits_met);
  EXPECT_FALSE(std::isnan(r.duration));
}

TEST(Timing, AllMovingJointsWithZeroLambdaFallBackToVariationWeights) {
  // λ = 0: T_k = N·Δθ_max/ω_max = 10·0.18256/1 = 1.8256 s, and Σλ_kΔθ_k = 0.
  const TimingOptions o = uniform_options(1, 5.0, 1.0, 10.0, 0.0, TimingUnits::kDegrees);
  const TimingResult r = compute_timing(single_move(1, 0.0, 1.0), o);
  ASSERT_EQ(r.status, TimingStatus::kOk);
  EXPECT_NEAR(r.duration, 10 * (0.5 - min_jerk(0.4)), 1e-12);
}

TEST(Timing, NonZeroBoundaryConditionsGiveASeedIndependentFixedPoint) {
  // The transport into an approach ends moving: its samples depend on T, so T = F(T).
  Eigen::VectorXd q0(2), q1(2), w1(2);
  q0 << 0.0, 0.3;
  q1 << 1.2, -0.4;
  w1 << 0.25, -0.1;
  const JointState start = JointState::at_rest(q0);
  const JointState target{q1, w1, Eigen::VectorXd::Zero(2)};
  const TimingOptions o = uniform_options(2, 3.0, 1.0, 1.0, 1.0, TimingUnits::kRadians);
  const PhaseFactory factory = [&](double T) { return Phase::direct(start, target, T); };
  const TimingResult a = compute_timing(factory, o, 0.5);
  const TimingResult b = compute_timing(factory, o, 7.0);
  ASSERT_EQ(a.status, TimingStatus::kOk);
  EXPECT_GT(a.duration_iterations, 2);
  EXPECT_NEAR(a.duration, b.duration, 1e-9);
  // Recompute (32)–(35) here from the samples of phase(T).
  const SampledTrajectory s = factory(a.duration).sample(a.steps);
  double num = 0.0, den = 0.0;
  for (int k = 0; k < 2; ++k) {
    double var = 0.0, big = 0.0;
    for (int i = 1; i <= a.steps; ++i) {
      const double d = std::abs(s.q(k, i) - s.q(k, i - 1));
      var += d;
      big = std::max(big, d);
    }
    const double Tk = a.steps * big / 1.0 + std::log(1.0 + var);
    EXPECT_NEAR(a.joint_durations[k], Tk, 1e-9);
    num += var * Tk;
    den += var;
  }
  EXPECT_NEAR(a.duration, num / den, 1e-9);
}

TEST(Timing, BoundarySpeedAboveTheLimitHasNoDurationFixedPoint) {
  // Ending at 0.5 rad/s with ω_max = 0.4 rad/s: N·Δθ_max/ω_max alone grows faster than T
  // (slope ≈ 0.5/0.4 > 1), so T = F(T) has no positive solution.
  Eigen::VectorXd q0(1), q1(1), w(1), z(1);
  q0 << 0.0;
  q1 << 1.0;
  w << 0.5;
  z << 0.0;
  const TimingOptions o = uniform_options(1, 5.0, 0.4, 10.0, 1.0, TimingUnits::kRadians);
  const TimingResult r = compute_timing(
      [&](double T) {
        return Phase::direct({q0, z, z}, {q1, w, z}, T);
      },
      o);
  EXPECT_EQ(r.status, TimingStatus::kNoDurationFixedPoint);
  EXPECT_FALSE(r);
  EXPECT_LE(r.duration_iterations, o.max_duration_iterations);
  // Just below the limit the fixed point exists (secant steps find it where plain
  // iteration would crawl at rate ≈ 0.39/0.4) and the end speed is the peak.
  w << 0.39;
  const TimingResult ok = compute_timing(
      [&](double T) {
        return Phase::direct({q0, z, z}, {q1, w, z}, T);
      },
      o);
  ASSERT_EQ(ok.status, TimingStatus::kOk);
  EXPECT_LT(ok.duration_iterations, 20);
  EXPECT_NEAR(ok.peak_velocity[0], 0.39, 1e-12);
}

TEST(Timing, BoundaryAccelerationAboveTheLimitFailsAfterTheCap) {
  // Ending at 0.5 rad/s² with α_max = 0.3 rad/s²: no Δt helps; the loop stops at the cap.
  Eigen::VectorXd q0(1), q1(1), a(1), z(1);
  q0 << 0.0;
  q1 << 1.0;
  a << 0.5;
  z << 0.0;
  TimingOptions o = uniform_options(1, 5.0, 1.0, 0.3, 1.0, TimingUnits::kRadians);
  o.max_rounds = 7;
  const TimingResult r = compute_timing(
      [&](double T) {
        return Phase::direct({q0, z, z}, {q1, z, a}, T);
      },
      o);
  EXPECT_EQ(r.status, TimingStatus::kLimitsNotMet);
  EXPECT_FALSE(r.limits_met);
  EXPECT_EQ(r.rounds, 7);
  EXPECT_NEAR(r.time_step, r.initial_time_step + 7 * 0.02, 1e-12);
  EXPECT_GE(r.peak_acceleration[0], 0.5 - 1e-12);
}

TEST(Timing, UnboundedBackAndForthAccelerationStopsAtOnce) {
  // t_b = 0.2 < 1/4: q̈(0) = +∞ for the bounced joint, whatever the duration.
  Eigen::VectorXd q0(1), q1(1), qb(1);
  q0 << 0.0;
  q1 << 1.0;
  qb << 0.3;
  const Phase p =
      Phase::composite(JointState::at_rest(q0), JointState::at_rest(q1), Bounce{qb, 0.2}, 1.0);
  const TimingResult r =
      compute_timing(p, uniform_options(1, 5.0, 1.0, 1.0, 1.0, TimingUnits::kDegrees));
  EXPECT_EQ(r.status, TimingStatus::kLimitsNotMet);
  EXPECT_EQ(r.rounds, 0);
  EXPECT_TRUE(std::isinf(r.peak_acceleration[0]));
}

TEST(RatePeaks, FoundBetweenGridPointsByRootRefinement) {
  // Minimum jerk over T = 2 s, Δ = 1 rad: |q̈| peaks at τ = (3 − √3)/6 with (10/√3)/T², but
  // q̈ = 0 at every point of a 2-interval grid (τ = 0, ½, 1).
  const Phase p = single_move(1, 0.0, 1.0).with_duration(2.0);
  for (int intervals : {2, 3, 7}) {
    const RatePeaks peaks = find_rate_peaks(p, intervals);
    EXPECT_NEAR(peaks.velocity[0], 15.0 / 16.0, 1e-12) << intervals;
    EXPECT_NEAR(peaks.velocity_time[0], 1.0, 1e-9) << intervals;
    EXPECT_NEAR(peaks.acceleration[0], 10.0 / kSqrt3 / 4.0, 1e-12) << intervals;
    const double t_peak = 2.0 * (3.0 - kSqrt3) / 6.0;
    const double t_found = peaks.acceleration_time[0];
    EXPECT_TRUE(std::abs(t_found - t_peak) < 1e-9 || std::abs(t_found - (2.0 - t_peak)) < 1e-9)
        << t_found;
  }
}

TEST(Timing, PhaseOverloadEqualsFactoryOverload) {
  const Phase p = single_move(2, 0.1, -0.8);
  const TimingOptions o = uniform_options(2, 2.5, 0.7, 0.3, 1.0, TimingUnits::kDegrees);
  const TimingResult a = compute_timing(p, o);
  const TimingResult b = compute_timing([&](double T) { return p.with_duration(T); }, o, 1.0);
  EXPECT_EQ(a.duration, b.duration);
  EXPECT_EQ(a.time_step, b.time_step);
  EXPECT_EQ(a.rounds, b.rounds);
}

TEST(Timing, MalformedOptionsThrowNamingTheEntry) {
  const Phase p = single_move(2, 0.0, 1.0);
  TimingOptions o = uniform_options(2, 2.0, 1.0, 1.0, 1.0, TimingUnits::kDegrees);
  o.omega_max[1] = 0.0;
  try {
    compute_timing(p, o);
    FAIL() << "omega_max = 0 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("omega_max[1]"), std::string::npos) << e.what();
  }
  o = uniform_options(2, 2.0, 1.0, 1.0, 1.0, TimingUnits::kDegrees);
  o.lambda = Eigen::VectorXd::Ones(3);
  EXPECT_THROW(compute_timing(p, o), std::invalid_argument);
  o = uniform_options(2, 2.0, 1.0, 1.0, 1.0, TimingUnits::kDegrees);
  o.epsilon_t = 0.0;
  EXPECT_THROW(compute_timing(p, o), std::invalid_argument);
  EXPECT_EQ(to_string(TimingStatus::kZeroMovement), "zero_movement");
}

// Durations the two unit choices give for single-joint moves of an ARoS-sized arm; printed
// for docs/trajectory.md (run: build-traj/tests/trajectory/trajectory_timing_test
// --gtest_filter='DurationTable.*').
TEST(DurationTable, DegreesAreSlowerThanRadiansForEveryDisplacement) {
  // ARoS joint ranges (deg), right arm and Barrett hand: ‖θ_M − θ_m‖ = 12.14 rad.
  const double range_deg[11] = {240, 140, 230, 175, 330, 240, 255, 180, 140, 140, 140};
  TimingOptions o = uniform_options(11, 1.0, 50 * kDeg, 10 * kDeg, 1.0, TimingUnits::kDegrees);
  for (int k = 0; k < 11; ++k) {
    o.q_min[k] = -0.5 * range_deg[k] * kDeg;
    o.q_max[k] = 0.5 * range_deg[k] * kDeg;
  }
  std::cout << "  move(rad)  N   T_deg(s)  dt0_deg  T_final_deg   T_rad(s)  dt0_rad  T_final_rad\n";
  for (double d : {0.1, 0.25, 0.5, 1.0, 2.0}) {
    o.units = TimingUnits::kDegrees;
    const TimingResult deg = compute_timing(single_move(11, -0.5 * d, d), o);
    o.units = TimingUnits::kRadians;
    const TimingResult rad = compute_timing(single_move(11, -0.5 * d, d), o);
    ASSERT_TRUE(deg.limits_met && rad.limits_met);
    EXPECT_EQ(deg.steps, rad.steps);
    EXPECT_GT(deg.duration, rad.duration) << d;
    std::cout << std::fixed << std::setprecision(3) << std::setw(10) << d << std::setw(4)
              << deg.steps << std::setw(10) << deg.duration << std::setw(9) << deg.initial_time_step
              << std::setw(12) << deg.final_duration << std::setw(12) << rad.duration
              << std::setw(9) << rad.initial_time_step << std::setw(12) << rad.final_duration
              << "\n";
  }
}

}  // namespace
}  // namespace hump
