// Helpers shared by the trajectory tests: finite-difference checks of a phase's derivatives
// and seeded random boundary conditions.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <random>

#include "hump/trajectory/phase.hpp"

namespace hump::test {

// Central differences of q, q̇, q̈ at t against q̇, q̈, q⃛, Richardson-extrapolated (steps h and
// h/2, error O(h⁴)) so that truncation stays far below the tolerance even where the
// back-and-forth term oscillates fast (t_b near 1). Tolerance: `rel` times the scale of the
// compared quantity (its magnitude at t plus the position-based scale |Δq|/T^k), so that
// near-zero derivatives are not held to 1e-6 of 0.
inline ::testing::AssertionResult derivatives_match_fd(const Phase& phase, double t,
                                                       double rel = 1e-6) {
  const double T = phase.duration();
  const double h = 2e-4 * T;
  const JointSample lo = phase.evaluate(t - h), hi = phase.evaluate(t + h);
  const JointSample lo2 = phase.evaluate(t - h / 2), hi2 = phase.evaluate(t + h / 2);
  const JointSample mid = phase.evaluate(t);
  auto fd = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& a2,
                const Eigen::VectorXd& b2) -> Eigen::VectorXd {
    return (4.0 * (b2 - a2) / h - (b - a) / (2 * h)) / 3.0;
  };
  const double q_scale =
      1.0 + (phase.target_position() - phase.start_position()).norm() + mid.q.cwiseAbs().maxCoeff();
  struct Check {
    const char* name;
    Eigen::VectorXd fd, exact;
    double scale;
  };
  const Check checks[] = {
      {"qd", fd(lo.q, hi.q, lo2.q, hi2.q), mid.qd, q_scale / T + mid.qd.cwiseAbs().maxCoeff()},
      {"qdd", fd(lo.qd, hi.qd, lo2.qd, hi2.qd), mid.qdd,
       q_scale / (T * T) + mid.qdd.cwiseAbs().maxCoeff()},
      {"qddd", fd(lo.qdd, hi.qdd, lo2.qdd, hi2.qdd), mid.qddd,
       q_scale / (T * T * T) + mid.qddd.cwiseAbs().maxCoeff()},
  };
  for (const Check& c : checks) {
    const double err = (c.fd - c.exact).cwiseAbs().maxCoeff();
    if (!(err <= rel * c.scale))
      return ::testing::AssertionFailure()
             << to_string(phase.kind()) << " at t = " << t << " of T = " << T << ": " << c.name
             << " exact " << c.exact.transpose() << " vs finite difference " << c.fd.transpose()
             << " (error " << err << ", allowed " << rel * c.scale << ")";
  }
  return ::testing::AssertionSuccess();
}

inline double max_abs_diff(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

// Seeded source of random joint vectors.
class RandomJoints {
 public:
  explicit RandomJoints(unsigned seed) : gen_(seed) {}
  Eigen::VectorXd vector(int dof, double lo, double hi) {
    std::uniform_real_distribution<double> d(lo, hi);
    Eigen::VectorXd v(dof);
    for (int k = 0; k < dof; ++k) v[k] = d(gen_);
    return v;
  }
  double scalar(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(gen_);
  }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(gen_); }
  JointState state(int dof) {
    return {vector(dof, -2.0, 2.0), vector(dof, -1.5, 1.5), vector(dof, -4.0, 4.0)};
  }

 private:
  std::mt19937 gen_;
};

}  // namespace hump::test
