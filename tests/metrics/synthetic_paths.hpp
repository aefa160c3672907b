// Synthetic hand paths with known measures (the test vectors of human-likeness.md).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

#include "hump/metrics/hand_path.hpp"

namespace hump::test {

/// Minimum-jerk position profile s(τ) = 10τ³ − 15τ⁴ + 6τ⁵, held at 0 / 1 outside [0, 1].
inline double min_jerk(double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  return tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
}

/// n = round(T·rate) + 1 times from 0 to T (s).
inline Eigen::VectorXd uniform_times(double duration_s, double rate_hz) {
  const auto n = static_cast<Eigen::Index>(std::lround(duration_s * rate_hz)) + 1;
  return Eigen::VectorXd::LinSpaced(n, 0.0, duration_s);
}

/// Straight minimum-jerk reach from start to goal (m) in T seconds.
inline HandPath straight_min_jerk(double duration_s, double rate_hz,
                                  const Eigen::Vector3d& start = Eigen::Vector3d::Zero(),
                                  const Eigen::Vector3d& goal = Eigen::Vector3d(0.3, 0, 0)) {
  const Eigen::VectorXd t = uniform_times(duration_s, rate_hz);
  Eigen::Matrix3Xd p(3, t.size());
  for (Eigen::Index i = 0; i < t.size(); ++i)
    p.col(i) = start + min_jerk(t(i) / duration_s) * (goal - start);
  return HandPath(t, p);
}

/// Transport + lift vector: x a minimum-jerk stroke of `transport` m over T; z goes up to
/// `height` over the first half and back down over the second, each half a minimum-jerk
/// stroke. The path lies in the x–z plane.
inline Eigen::Vector3d transport_lift_point(double t, double height, double duration_s,
                                            double transport) {
  const double tau = t / duration_s;
  const double z =
      tau <= 0.5 ? height * min_jerk(2.0 * tau) : height * (1.0 - min_jerk(2.0 * tau - 1.0));
  return {transport * min_jerk(tau), 0.0, z};
}

inline HandPath transport_lift(double height, double duration_s = 1.2, double rate_hz = 500.0,
                               double transport = 0.30) {
  const Eigen::VectorXd t = uniform_times(duration_s, rate_hz);
  Eigen::Matrix3Xd p(3, t.size());
  for (Eigen::Index i = 0; i < t.size(); ++i)
    p.col(i) = transport_lift_point(t(i), height, duration_s, transport);
  return HandPath(t, p);
}

/// One minimum-jerk sub-movement: starts at onset (s), lasts duration (s), moves by
/// displacement (m).
struct SubMovement {
  double onset = 0.0;
  double duration = 1.0;
  Eigen::Vector3d displacement = Eigen::Vector3d::Zero();
};

/// Superposition of sub-movements sampled on the given times.
inline HandPath sub_movements(const std::vector<SubMovement>& parts, const Eigen::VectorXd& t) {
  Eigen::Matrix3Xd p = Eigen::Matrix3Xd::Zero(3, t.size());
  for (Eigen::Index i = 0; i < t.size(); ++i)
    for (const SubMovement& s : parts)
      p.col(i) += min_jerk((t(i) - s.onset) / s.duration) * s.displacement;
  return HandPath(t, p);
}

/// Helix r = (a cos ωt, a sin ωt, c ωt) (m), torsion c / (a² + c²) (1/m).
inline HandPath helix(double a, double c, double omega, double duration_s, double rate_hz) {
  const Eigen::VectorXd t = uniform_times(duration_s, rate_hz);
  Eigen::Matrix3Xd p(3, t.size());
  for (Eigen::Index i = 0; i < t.size(); ++i)
    p.col(i) << a * std::cos(omega * t(i)), a * std::sin(omega * t(i)), c * omega * t(i);
  return HandPath(t, p);
}

/// The path moved rigidly by X, scaled in space by `scale` (about the origin, before X) and
/// with time stretched by `time_scale` (t → time_scale · t).
inline HandPath transformed(const HandPath& path, const Eigen::Isometry3d& X, double scale,
                            double time_scale) {
  Eigen::Matrix3Xd p(3, path.size());
  for (Eigen::Index i = 0; i < path.size(); ++i) p.col(i) = X * (scale * path.position().col(i));
  return HandPath(time_scale * path.t(), p);
}

}  // namespace hump::test
