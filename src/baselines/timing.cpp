// Trapezoidal time parametrization of a waypoint path, synchronised across joints, and the
// 1 ms check of the result on the true geometry and the joint limits.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "hump/baselines/baselines.hpp"

namespace hump {

TimedPath::TimedPath(Eigen::MatrixXd waypoints, const Eigen::VectorXd& omega_max,
                     const Eigen::VectorXd& alpha_max)
    : waypoints_(std::move(waypoints)) {
  const Eigen::Index dof = waypoints_.rows();
  if (waypoints_.cols() < 1 || omega_max.size() != dof || alpha_max.size() != dof)
    throw std::invalid_argument("TimedPath: sizes of the waypoints and limits differ");
  if ((omega_max.array() <= 0.0).any() || (alpha_max.array() <= 0.0).any())
    throw std::invalid_argument("TimedPath: limits must be positive");
  double t = 0.0;
  for (Eigen::Index k = 0; k + 1 < waypoints_.cols(); ++k) {
    const Eigen::VectorXd d = waypoints_.col(k + 1) - waypoints_.col(k);
    // Path parameter s ∈ [0, 1]: q = w_k + s·d, so joint i moves at ṡ·|d_i| and s̈·|d_i|.
    double v = std::numeric_limits<double>::infinity(), a = v;
    for (Eigen::Index i = 0; i < dof; ++i) {
      if (d[i] == 0.0) continue;
      v = std::min(v, omega_max[i] / std::abs(d[i]));
      a = std::min(a, alpha_max[i] / std::abs(d[i]));
    }
    if (!std::isfinite(v)) continue;  // repeated waypoint: nothing to time
    double ramp, T;
    if (v * v / a >= 1.0) {  // triangle: never reaches v
      ramp = std::sqrt(1.0 / a);
      v = a * ramp;
      T = 2.0 * ramp;
    } else {
      ramp = v / a;
      T = 2.0 * ramp + (1.0 - v * ramp) / v;
    }
    start_.push_back(t);
    length_.push_back(T);
    ramp_.push_back(ramp);
    peak_.push_back(v);
    accel_.push_back(a);
    t += T;
  }
  // Keep only the waypoints that start a timed segment (and the last one).
  if (!start_.empty()) {
    Eigen::MatrixXd kept(dof, static_cast<Eigen::Index>(start_.size()) + 1);
    Eigen::Index c = 0;
    for (Eigen::Index k = 0; k + 1 < waypoints_.cols(); ++k)
      if (waypoints_.col(k + 1) != waypoints_.col(k)) kept.col(c++) = waypoints_.col(k);
    kept.col(c) = waypoints_.col(waypoints_.cols() - 1);
    waypoints_ = kept;
  } else {
    waypoints_ = waypoints_.col(0).eval();
  }
}

void TimedPath::evaluate(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd,
                         Eigen::Ref<Eigen::VectorXd> qdd) const {
  if (start_.empty()) {
    q = waypoints_.col(0);
    qd.setZero();
    qdd.setZero();
    return;
  }
  t = std::clamp(t, 0.0, duration());
  const auto it = std::upper_bound(start_.begin(), start_.end(), t);
  const size_t k = it == start_.begin() ? 0 : static_cast<size_t>(it - start_.begin()) - 1;
  const double tau = t - start_[k], T = length_[k], r = ramp_[k], v = peak_[k], a = accel_[k];
  double s, sd, sdd;
  if (tau < r) {
    s = 0.5 * a * tau * tau, sd = a * tau, sdd = a;
  } else if (tau <= T - r) {
    s = 0.5 * a * r * r + v * (tau - r), sd = v, sdd = 0.0;
  } else {
    const double u = std::max(T - tau, 0.0);
    s = 1.0 - 0.5 * a * u * u, sd = a * u, sdd = -a;
  }
  const auto i = static_cast<Eigen::Index>(k);
  const Eigen::VectorXd d = waypoints_.col(i + 1) - waypoints_.col(i);
  q = waypoints_.col(i) + s * d;
  qd = sd * d;
  qdd = sdd * d;
}

SampledTrajectory TimedPath::sample(double period) const {
  if (!(period > 0.0)) throw std::invalid_argument("TimedPath::sample: period must be positive");
  const double T = duration();
  const int n = std::max(1, static_cast<int>(std::ceil(T / period - 1e-9)));
  const Eigen::Index dof = waypoints_.rows();
  SampledTrajectory s;
  s.t.resize(n + 1);
  s.q.resize(dof, n + 1);
  s.qd.resize(dof, n + 1);
  s.qdd.resize(dof, n + 1);
  for (int j = 0; j <= n; ++j) {
    const double t = T * j / n;
    s.t[j] = t;
    evaluate(t, s.q.col(j), s.qd.col(j), s.qdd.col(j));
  }
  return s;
}

BaselineCheck check_baseline_trajectory(const RobotModel& robot, TrueGeometry& geometry,
                                        const TimedPath& path, const BaselineCheckOptions& o) {
  const SampledTrajectory s = path.sample(o.sample_period);
  BaselineCheck check;
  check.samples = s.samples();
  // Per obstacle: scene objects, body parts by name, and "self".
  std::map<std::string, BaselineDistance> by_obstacle;
  char line[256];
  int limit_samples = 0, speed_samples = 0, accel_samples = 0;
  std::string first_limit;
  for (int j = 0; j < s.samples(); ++j) {
    const Eigen::VectorXd q = s.q.col(j);
    geometry.set_posture(q);
    for (int p = 0; p < geometry.pair_count(); ++p) {
      if (!geometry.pair_active(p) || geometry.pair_is_grasp(p)) continue;
      const GeometryPair& gp = geometry.pair(p);
      const std::string key = gp.kind == PairKind::kRobotSelf ? "self" : gp.b_name;
      BaselineDistance& bd = by_obstacle[key];
      const double d = geometry.pair_distance(p, bd.distance);  // bound above bd: not closer
      if (d < bd.distance) {
        bd = {key, d, gp.a_name, s.t[j]};
      }
    }
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      const double lim_excess = std::max(robot.q_min[i] - q[i], q[i] - robot.q_max[i]);
      check.worst_limit_excess = std::max(check.worst_limit_excess, lim_excess);
      if (lim_excess > o.slack && limit_samples++ == 0) {
        std::snprintf(line, sizeof line, "position limit: joint %d at %.6f rad, t = %.3f s",
                      static_cast<int>(i), q[i], s.t[j]);
        first_limit = line;
      }
      const double vr = std::abs(s.qd(i, j)) / robot.omega_max[i];
      const double ar = std::abs(s.qdd(i, j)) / robot.alpha_max[i];
      check.peak_velocity_ratio = std::max(check.peak_velocity_ratio, vr);
      check.peak_acceleration_ratio = std::max(check.peak_acceleration_ratio, ar);
      if (std::abs(s.qd(i, j)) > robot.omega_max[i] + o.slack) ++speed_samples;
      if (std::abs(s.qdd(i, j)) > robot.alpha_max[i] + o.slack) ++accel_samples;
    }
  }
  for (auto& [name, bd] : by_obstacle) {
    check.min_distance = std::min(check.min_distance, bd.distance);
    if (bd.distance < o.distance_tolerance) {
      std::snprintf(line, sizeof line, "collision %s / %s %.2f mm at %.3f s", bd.part.c_str(),
                    name.c_str(), bd.distance * 1e3, bd.time);
      check.violations.push_back(line);
    }
    check.distances.push_back(std::move(bd));
  }
  if (limit_samples > 0) check.violations.push_back(first_limit);
  if (speed_samples > 0) {
    std::snprintf(line, sizeof line, "velocity limit: %d samples, peak %.4f × ω_max", speed_samples,
                  check.peak_velocity_ratio);
    check.violations.push_back(line);
  }
  if (accel_samples > 0) {
    std::snprintf(line, sizeof line, "acceleration limit: %d samples, peak %.4f × α_max",
                  accel_samples, check.peak_acceleration_ratio);
    check.violations.push_back(line);
  }
  return check;
}

}  // namespace hump
