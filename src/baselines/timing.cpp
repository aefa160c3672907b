// Trapezoidal time parametrization of a waypoint path, synchronised across joints.
#include <algorithm>
#include <cmath>
#include <string>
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

double TimedPath::waypoint_time(int j) const {
  if (j < 0 || j > segments()) throw std::out_of_range("TimedPath::waypoint_time: no waypoint " + std::to_string(j));
  return j < segments() ? start_[static_cast<size_t>(j)] : duration();
}

}  // namespace hump
