// Human-like time parametrization (32)–(37) and the ε_t safety loop. See timing.hpp for the
// contract and docs/trajectory.md for the choices the paper leaves open.
#include "hump/trajectory/timing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace hump {
namespace {

constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;
// T counts as the fixed point of (32)–(35) once |F(T) − T| is below this fraction of T.
constexpr double kDurationTolerance = 1e-12;
// Halvings of one grid cell: its width / 2^40 puts the root within ~1e-12 of the cell, and
// the peak value (quadratic in the time error) to rounding.
constexpr int kBisectionIterations = 40;

void check_size(const char* name, const Eigen::VectorXd& v, Eigen::Index dof) {
  if (v.size() != dof)
    throw std::invalid_argument(std::string("compute_timing: ") + name + " has " +
                                std::to_string(v.size()) + " entries, expected " +
                                std::to_string(dof) + " (one per joint)");
}

void check_positive(const char* name, const Eigen::VectorXd& v, bool allow_zero) {
  for (Eigen::Index k = 0; k < v.size(); ++k) {
    const bool ok = std::isfinite(v[k]) && (allow_zero ? v[k] >= 0.0 : v[k] > 0.0);
    if (!ok)
      throw std::invalid_argument(
          std::string("compute_timing: ") + name + "[" + std::to_string(k) +
          "] = " + std::to_string(v[k]) +
          (allow_zero ? " should be finite and >= 0" : " should be finite and > 0"));
  }
}

void validate(const TimingOptions& o, Eigen::Index dof) {
  check_size("lambda", o.lambda, dof);
  check_size("omega_max", o.omega_max, dof);
  check_size("alpha_max", o.alpha_max, dof);
  check_positive("lambda", o.lambda, true);
  check_positive("omega_max", o.omega_max, false);
  check_positive("alpha_max", o.alpha_max, false);
  if (!(o.epsilon_t > 0.0 && std::isfinite(o.epsilon_t)))
    throw std::invalid_argument("compute_timing: epsilon_t = " + std::to_string(o.epsilon_t) +
                                " s should be positive");
  if (o.max_rounds < 0 || o.checks_per_step < 1 || o.max_duration_iterations < 2)
    throw std::invalid_argument(
        "compute_timing: need max_rounds >= 0, checks_per_step >= 1 and "
        "max_duration_iterations >= 2");
}

bool opposite_signs(double a, double b) { return (a < 0.0 && b > 0.0) || (a > 0.0 && b < 0.0); }

// Root of f on [lo, hi] where f(lo), f(hi) have opposite signs.
template <class F>
double bisect(F f, double lo, double hi) {
  const bool lo_negative = f(lo) < 0.0;
  for (int i = 0; i < kBisectionIterations && hi - lo > 0.0; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    if ((f(mid) < 0.0) == lo_negative)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

// Δθ_k (33), Δθ_max,k (34) and T_k (32) on the samples of `phase`; returns T (35), or 0 for
// a zero movement.
struct JointLaw {
  Eigen::VectorXd variation, max_step, durations;
  double duration = 0.0;
};

JointLaw apply_law(const Phase& phase, int steps, const TimingOptions& o) {
  const SampledTrajectory s = phase.sample(steps);
  const Eigen::Index n = phase.dof();
  const Eigen::MatrixXd increments =
      (s.q.rightCols(steps) - s.q.leftCols(steps)).cwiseAbs();  // n × steps
  JointLaw law;
  law.variation = increments.rowwise().sum();
  law.max_step = increments.rowwise().maxCoeff();
  law.durations.resize(n);
  const double unit = o.units == TimingUnits::kDegrees ? kDegreesPerRadian : 1.0;
  for (Eigen::Index k = 0; k < n; ++k)
    law.durations[k] = steps * law.max_step[k] / o.omega_max[k] +
                       o.lambda[k] * std::log1p(law.variation[k] * unit);
  // (35) with weights λ_k Δθ_k (the unit cancels in the ratio). If every moving joint has
  // λ_k = 0 the weights vanish: fall back to weights Δθ_k rather than divide 0 by 0.
  Eigen::VectorXd weights = o.lambda.cwiseProduct(law.variation);
  if (weights.sum() <= 0.0) weights = law.variation;
  const double total = weights.sum();
  law.duration = total > 0.0 ? weights.dot(law.durations) / total : 0.0;
  return law;
}

// Cheap early reject on the grid alone: some value already over a limit.
bool grid_exceeds_limits(const SampledTrajectory& s, const TimingOptions& o) {
  for (Eigen::Index k = 0; k < s.q.rows(); ++k)
    if (s.qd.row(k).cwiseAbs().maxCoeff() > o.omega_max[k] ||
        s.qdd.row(k).cwiseAbs().maxCoeff() > o.alpha_max[k])
      return true;
  return false;
}

bool within_limits(const RatePeaks& peaks, const TimingOptions& o) {
  return (peaks.velocity.array() <= o.omega_max.array()).all() &&
         (peaks.acceleration.array() <= o.alpha_max.array()).all();
}

}  // namespace

std::string_view to_string(TimingStatus status) {
  switch (status) {
    case TimingStatus::kOk:
      return "ok";
    case TimingStatus::kZeroMovement:
      return "zero_movement";
    case TimingStatus::kLimitsNotMet:
      return "limits_not_met";
    case TimingStatus::kNoDurationFixedPoint:
      return "no_duration_fixed_point";
  }
  return "unknown";
}

int steps_from_distance(const Eigen::VectorXd& q0, const Eigen::VectorXd& q_target,
                        const Eigen::VectorXd& q_min, const Eigen::VectorXd& q_max, int n_min,
                        int n_max) {
  const Eigen::Index n = q0.size();
  if (q_target.size() != n || q_min.size() != n || q_max.size() != n)
    throw std::invalid_argument("steps_from_distance: q0, q_target, q_min, q_max need " +
                                std::to_string(n) + " entries each");
  if (n_min < 1 || n_max < n_min)
    throw std::invalid_argument("steps_from_distance: need 1 <= n_min (" + std::to_string(n_min) +
                                ") <= n_max (" + std::to_string(n_max) + ")");
  const double span = (q_max - q_min).norm();
  if (!(span > 0.0 && std::isfinite(span)))
    throw std::invalid_argument("steps_from_distance: ||q_max - q_min|| = " + std::to_string(span) +
                                " rad should be positive and finite");
  const double x = n_min + (n_max - n_min) * (q_target - q0).norm() / span;
  const double steps = std::ceil(x - 1e-9);
  return static_cast<int>(
      std::clamp(steps, static_cast<double>(n_min), static_cast<double>(n_max)));
}

RatePeaks find_rate_peaks(const Phase& phase, int intervals) {
  if (intervals < 1)
    throw std::invalid_argument("find_rate_peaks: intervals = " + std::to_string(intervals) +
                                " should be at least 1");
  const SampledTrajectory s = phase.sample(intervals);
  const Eigen::Index n = phase.dof();
  RatePeaks peaks;
  peaks.velocity.setZero(n);
  peaks.velocity_time.setZero(n);
  peaks.acceleration.setZero(n);
  peaks.acceleration_time.setZero(n);
  for (int k = 0; k < static_cast<int>(n); ++k) {
    auto consider = [](double value, double t, double& peak, double& when) {
      if (std::abs(value) > peak) {
        peak = std::abs(value);
        when = t;
      }
    };
    for (int j = 0; j <= intervals; ++j) {
      consider(s.qd(k, j), s.t[j], peaks.velocity[k], peaks.velocity_time[k]);
      consider(s.qdd(k, j), s.t[j], peaks.acceleration[k], peaks.acceleration_time[k]);
    }
    // Interior extrema: |q̇| peaks where q̈ = 0, |q̈| peaks where q⃛ = 0.
    for (int j = 0; j < intervals; ++j) {
      if (opposite_signs(s.qdd(k, j), s.qdd(k, j + 1))) {
        const double t =
            bisect([&](double x) { return phase.evaluate_joint(k, x).qdd; }, s.t[j], s.t[j + 1]);
        consider(phase.evaluate_joint(k, t).qd, t, peaks.velocity[k], peaks.velocity_time[k]);
      }
      if (opposite_signs(s.qddd(k, j), s.qddd(k, j + 1))) {
        const double t =
            bisect([&](double x) { return phase.evaluate_joint(k, x).qddd; }, s.t[j], s.t[j + 1]);
        consider(phase.evaluate_joint(k, t).qdd, t, peaks.acceleration[k],
                 peaks.acceleration_time[k]);
      }
    }
  }
  return peaks;
}

TimingResult compute_timing(const PhaseFactory& phase_of_duration, const TimingOptions& options,
                            double seed_duration) {
  if (!phase_of_duration) throw std::invalid_argument("compute_timing: empty phase factory");
  Phase phase = phase_of_duration(seed_duration);
  const Eigen::Index n = phase.dof();
  validate(options, n);

  TimingResult r;
  r.steps = steps_from_distance(phase.start_position(), phase.target_position(), options.q_min,
                                options.q_max, options.n_min, options.n_max);
  r.peak_velocity.setZero(n);
  r.peak_acceleration.setZero(n);

  // T as the fixed point T = F(T) of (32)–(35): the samples of phase(T) depend on T through
  // the boundary velocities and accelerations. F is close to affine in T with slope about
  // |boundary speed|/ω_max, so plain iteration crawls when that nears 1; secant steps on
  // G(T) = F(T) − T solve the affine case exactly. When the shape does not depend on T,
  // F is constant and the second evaluation confirms it.
  auto evaluate_law = [&](double T) {
    JointLaw law = apply_law(phase_of_duration(T), r.steps, options);
    ++r.duration_iterations;
    r.variation = law.variation;
    r.max_step = law.max_step;
    r.joint_durations = law.durations;
    r.duration = law.duration;
    return law.duration;
  };
  double t_old = seed_duration;
  double g_old = evaluate_law(t_old) - t_old;
  bool settled = false;
  if (r.duration > 0.0) {
    double t_cur = r.duration;
    while (r.duration_iterations < options.max_duration_iterations) {
      const double f_cur = evaluate_law(t_cur);
      const double g_cur = f_cur - t_cur;
      if (std::abs(g_cur) <= kDurationTolerance * std::max(t_cur, f_cur)) {
        settled = f_cur > 0.0;
        break;
      }
      const double slope = g_cur - g_old;
      const double t_next = slope != 0.0 ? t_cur - g_cur * (t_cur - t_old) / slope : f_cur;
      if (!(t_next > 0.0 && std::isfinite(t_next))) break;  // no positive fixed point
      t_old = t_cur;
      g_old = g_cur;
      t_cur = t_next;
    }
  }
  if (r.duration <= 0.0 && r.variation.sum() == 0.0) {
    r.status = TimingStatus::kZeroMovement;
    r.limits_met = true;
    r.duration = 0.0;
    return r;
  }
  r.initial_time_step = r.duration / r.steps;
  if (!settled) {
    r.status = TimingStatus::kNoDurationFixedPoint;
    r.time_step = r.initial_time_step;
    r.final_duration = r.duration;
    return r;
  }

  // ε_t loop. Δt is recomputed from the round count (not accumulated) so it stays on the
  // grid initial + r·ε_t exactly.
  const int intervals = r.steps * options.checks_per_step;
  for (int round = 0; round <= options.max_rounds; ++round) {
    r.rounds = round;
    r.time_step = r.initial_time_step + round * options.epsilon_t;
    r.final_duration = r.steps * r.time_step;
    const Phase candidate = phase_of_duration(r.final_duration);
    const SampledTrajectory grid = candidate.sample(intervals);
    const bool unbounded = !grid.qd.allFinite() || !grid.qdd.allFinite();
    const bool last = round == options.max_rounds || unbounded;
    if (!last && grid_exceeds_limits(grid, options)) continue;
    const RatePeaks peaks = find_rate_peaks(candidate, intervals);
    r.peak_velocity = peaks.velocity;
    r.peak_acceleration = peaks.acceleration;
    if (within_limits(peaks, options)) {
      r.status = TimingStatus::kOk;
      r.limits_met = true;
      return r;
    }
    // An unbounded rate (back-and-forth with t_b ≤ 1/4) cannot be cured by a longer step.
    if (unbounded) break;
  }
  r.status = TimingStatus::kLimitsNotMet;
  return r;
}

TimingResult compute_timing(const Phase& phase, const TimingOptions& options) {
  return compute_timing([&phase](double T) { return phase.with_duration(T); }, options,
                        phase.duration());
}

}  // namespace hump
