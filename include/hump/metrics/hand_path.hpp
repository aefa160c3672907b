// A hand path sampled in time, with its derivatives up to jerk. The derivatives are estimated
// once, at construction, by 7-point finite differences on the (possibly non-uniform) sample
// times; every measure of measures.hpp reads them from here.
#pragma once

#include <Eigen/Core>

namespace hump {

/// Positions p_W (m) of the hand at strictly increasing times t (s).
///
/// Derivatives: at sample i the velocity, acceleration and jerk are the exact derivatives of
/// the degree-6 polynomial through the 7 samples nearest to i (centred where possible, shifted
/// to one side at the ends; Fornberg weights, so non-uniform times are handled). Exact for
/// polynomial paths up to degree 6, e.g. minimum-jerk (degree 5) strokes. No filtering is
/// done: smooth noisy measurements before constructing a HandPath.
class HandPath {
 public:
  /// The third derivative needs 4 samples; fewer than 7 use a stencil of all samples.
  static constexpr Eigen::Index kMinSamples = 4;
  static constexpr Eigen::Index kStencilSize = 7;

  /// t_s: sample times (s), p_W: positions (m), column i at t_s(i).
  /// Throws std::invalid_argument, naming the sample index, when the sizes differ, there are
  /// fewer than kMinSamples samples, a value is not finite or t_s is not strictly increasing.
  HandPath(Eigen::VectorXd t_s, Eigen::Matrix3Xd p_W);

  Eigen::Index size() const { return t_.size(); }
  /// Sample times (s).
  const Eigen::VectorXd& t() const { return t_; }
  /// Positions (m), one column per sample.
  const Eigen::Matrix3Xd& position() const { return p_; }
  /// Velocity (m/s).
  const Eigen::Matrix3Xd& velocity() const { return v_; }
  /// Acceleration (m/s²).
  const Eigen::Matrix3Xd& acceleration() const { return a_; }
  /// Jerk (m/s³).
  const Eigen::Matrix3Xd& jerk() const { return j_; }

  /// Hand speed |v| (m/s) at each sample.
  Eigen::VectorXd speed() const;
  /// t_end − t_start (s).
  double duration() const { return t_(t_.size() - 1) - t_(0); }
  /// True when every step is within rel_tol of the mean step.
  bool uniformly_sampled(double rel_tol = 1e-6) const;

 private:
  Eigen::VectorXd t_;
  Eigen::Matrix3Xd p_;
  Eigen::Matrix3Xd v_;
  Eigen::Matrix3Xd a_;
  Eigen::Matrix3Xd j_;
};

/// Trapezoid-rule integral of samples y over times t (same sizes, t increasing).
double trapezoid(const Eigen::VectorXd& t, const Eigen::VectorXd& y);

}  // namespace hump
