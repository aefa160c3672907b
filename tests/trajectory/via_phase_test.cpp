// The via movement (Phase::via): seeded random cases (HUMP_PROPERTY_CASES, HUMP_PROPERTY_SEED)
// for its boundary conditions, passing the vias, C² (and C⁴) joins, derivatives against finite
// differences, and minimum jerk against C² alternatives through the same vias.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "../support/property_env.hpp"
#include "hump/trajectory/phase.hpp"
#include "trajectory_test_util.hpp"

namespace hump {
namespace {

using test::derivatives_match_fd;
using test::max_abs_diff;
using test::RandomJoints;

int case_count() { return test::property_cases(300); }
unsigned seed() { return test::property_seed(); }

struct Case {
  JointState start, target;
  Eigen::MatrixXd vias;
  Eigen::VectorXd times;
  double T = 1.0;
};

// Random vias at sorted times at least 0.04 apart; half the cases start and end at rest.
Case random_case(RandomJoints& rng, int c) {
  Case x;
  const int dof = rng.integer(1, 8);
  const int k = rng.integer(1, 6);
  x.start = rng.state(dof);
  x.target = rng.state(dof);
  if (c % 2 == 0) {
    x.start = JointState::at_rest(x.start.q);
    x.target = JointState::at_rest(x.target.q);
  }
  x.vias = Eigen::MatrixXd(dof, k);
  for (int i = 0; i < k; ++i) x.vias.col(i) = rng.vector(dof, -2.5, 2.5);
  std::vector<double> t;
  while (static_cast<int>(t.size()) < k) {
    const double v = rng.scalar(0.04, 0.96);
    bool spaced = true;
    for (double u : t) spaced = spaced && std::abs(u - v) >= 0.04;
    if (spaced) t.push_back(v);
  }
  std::sort(t.begin(), t.end());
  x.times = Eigen::Map<Eigen::VectorXd>(t.data(), k);
  x.T = rng.scalar(0.5, 5.0);
  return x;
}

Phase build(const Case& x) { return Phase::via(x.start, x.target, x.vias, x.times, x.T); }

// Scale of the d-th time derivative: positions over T^d, times a factor for the short pieces.
double scale(const Case& x, int d) {
  const double q = 1.0 + x.vias.cwiseAbs().maxCoeff() + x.start.q.cwiseAbs().maxCoeff() +
                   x.target.q.cwiseAbs().maxCoeff() +
                   x.T * (x.start.qd.cwiseAbs().maxCoeff() + x.target.qd.cwiseAbs().maxCoeff()) +
                   x.T * x.T * (x.start.qdd.cwiseAbs().maxCoeff() + x.target.qdd.cwiseAbs().maxCoeff());
  return q / std::pow(x.T, d);
}

TEST(ViaPhase, StartsAndEndsWithItsBoundaryStatesAndPassesTheVias) {
  RandomJoints rng(seed());
  for (int c = 0; c < case_count(); ++c) {
    const Case x = random_case(rng, c);
    const Phase p = build(x);
    ASSERT_EQ(p.kind(), PhaseKind::kVia);
    const JointState s = p.start_state(), e = p.end_state();
    ASSERT_LT(max_abs_diff(s.q, x.start.q), 1e-9 * scale(x, 0)) << "case " << c;
    ASSERT_LT(max_abs_diff(s.qd, x.start.qd), 1e-9 * scale(x, 1)) << "case " << c;
    ASSERT_LT(max_abs_diff(s.qdd, x.start.qdd), 1e-9 * scale(x, 2)) << "case " << c;
    ASSERT_LT(max_abs_diff(e.q, x.target.q), 1e-9 * scale(x, 0)) << "case " << c;
    ASSERT_LT(max_abs_diff(e.qd, x.target.qd), 1e-9 * scale(x, 1)) << "case " << c;
    ASSERT_LT(max_abs_diff(e.qdd, x.target.qdd), 1e-9 * scale(x, 2)) << "case " << c;
    for (Eigen::Index i = 0; i < x.times.size(); ++i)
      ASSERT_LT(max_abs_diff(p.evaluate(x.times[i] * x.T).q, x.vias.col(i)), 1e-9 * scale(x, 0))
          << "case " << c << ", via " << i;
  }
}

TEST(ViaPhase, IsTwiceContinuouslyDifferentiableAtEveryVia) {
  RandomJoints rng(seed() + 1);
  for (int c = 0; c < case_count(); ++c) {
    const Case x = random_case(rng, c);
    const Phase p = build(x);
    for (Eigen::Index i = 0; i < x.times.size(); ++i) {
      // At τ_i the left piece is evaluated, just after it the right one.
      const double t = x.times[i] * x.T;
      const JointSample left = p.evaluate(t);
      const JointSample right = p.evaluate(std::nextafter(t, 2.0 * t));
      const auto tol = [&](const Eigen::VectorXd& v, int d) {
        return 1e-9 * (scale(x, d) + v.cwiseAbs().maxCoeff());
      };
      ASSERT_LT(max_abs_diff(left.q, right.q), tol(left.q, 0)) << "case " << c << " via " << i;
      ASSERT_LT(max_abs_diff(left.qd, right.qd), tol(left.qd, 1)) << "case " << c << " via " << i;
      ASSERT_LT(max_abs_diff(left.qdd, right.qdd), tol(left.qdd, 2)) << "case " << c << " via " << i;
      // Minimum jerk makes the jerk continuous too (a weaker solution would be only C²).
      ASSERT_LT(max_abs_diff(left.qddd, right.qddd), 1e3 * tol(left.qddd, 3))
          << "case " << c << " via " << i;
    }
  }
}

TEST(ViaPhase, DerivativesMatchFiniteDifferences) {
  RandomJoints rng(seed() + 2);
  for (int c = 0; c < case_count(); ++c) {
    const Case x = random_case(rng, c);
    const Phase p = build(x);
    // An instant away from the vias (the fifth derivative jumps there).
    double tau = rng.scalar(0.01, 0.99);
    for (Eigen::Index i = 0; i < x.times.size(); ++i)
      if (std::abs(tau - x.times[i]) < 1e-3) tau = std::min(0.99, x.times[i] + 2e-3);
    ASSERT_TRUE(derivatives_match_fd(p, tau * x.T, 1e-5)) << "case " << c;
  }
}

// The quintic with q, dq/dx, d²q/dx² given at x = 0 and 1 (the direct movement's (22)).
Eigen::Matrix<double, 1, 6> hermite(double y0, double v0, double a0, double y1, double v1, double a1) {
  const double d = y1 - y0;
  Eigen::Matrix<double, 1, 6> c;
  c << y0, v0, 0.5 * a0, 10.0 * d - 6.0 * v0 - 4.0 * v1 - 1.5 * a0 + 0.5 * a1,
      -15.0 * d + 8.0 * v0 + 7.0 * v1 + 1.5 * a0 - a1, 6.0 * d - 3.0 * v0 - 3.0 * v1 - 0.5 * a0 + 0.5 * a1;
  return c;
}

// ∫₀¹ |q⃛(τ)|² dτ of the C² piecewise quintic through the same knots with velocity and
// acceleration (τ units) `v`, `a` at the vias; by its own quadrature, independently of the
// phase's exact integral.
double alternative_jerk(const Case& x, const Eigen::MatrixXd& v, const Eigen::MatrixXd& a) {
  const Eigen::Index k = x.times.size(), dof = x.start.q.size();
  std::vector<double> knots{0.0};
  for (Eigen::Index i = 0; i < k; ++i) knots.push_back(x.times[i]);
  knots.push_back(1.0);
  double sum = 0.0;
  for (Eigen::Index s = 0; s <= k; ++s) {
    const double h = knots[s + 1] - knots[s];
    for (Eigen::Index j = 0; j < dof; ++j) {
      const double y0 = s == 0 ? x.start.q[j] : x.vias(j, s - 1);
      const double y1 = s == k ? x.target.q[j] : x.vias(j, s);
      const double v0 = s == 0 ? x.start.qd[j] * x.T : v(j, s - 1);
      const double v1 = s == k ? x.target.qd[j] * x.T : v(j, s);
      const double a0 = s == 0 ? x.start.qdd[j] * x.T * x.T : a(j, s - 1);
      const double a1 = s == k ? x.target.qdd[j] * x.T * x.T : a(j, s);
      const auto c = hermite(y0, v0 * h, a0 * h * h, y1, v1 * h, a1 * h * h);
      // |p'''|^2 is a quartic: three Gauss-Legendre points on each half of the piece are exact.
      const double r = 0.25 * std::sqrt(0.6);
      const double nodes[] = {0.25 - r, 0.25, 0.25 + r, 0.75 - r, 0.75, 0.75 + r};
      const double weights[] = {5.0, 8.0, 5.0, 5.0, 8.0, 5.0};
      for (int g = 0; g < 6; ++g) {
        const double u = nodes[g];
        const double jerk = (6.0 * c[3] + 24.0 * c[4] * u + 60.0 * c[5] * u * u) / (h * h * h);
        sum += jerk * jerk * h * weights[g] / 36.0;
      }
    }
  }
  return sum;
}

TEST(ViaPhase, HasNoMoreJerkThanAnyPerturbedC2MovementThroughTheSameVias) {
  RandomJoints rng(seed() + 3);
  for (int c = 0; c < case_count(); ++c) {
    const Case x = random_case(rng, c);
    const Phase p = build(x);
    const Eigen::Index k = x.times.size(), dof = x.start.q.size();
    // The phase's own via velocities and accelerations in τ units.
    Eigen::MatrixXd v(dof, k), a(dof, k);
    for (Eigen::Index i = 0; i < k; ++i) {
      const JointSample s = p.evaluate(x.times[i] * x.T);
      v.col(i) = s.qd * x.T;
      a.col(i) = s.qdd * x.T * x.T;
    }
    const double own = p.squared_jerk_integral();
    // The same knots rebuilt by Hermite pieces agree with it: the comparison is meaningful.
    ASSERT_NEAR(alternative_jerk(x, v, a), own, 1e-6 * own + 1e-9) << "case " << c;
    for (double size : {1e-3, 0.1, 1.0}) {
      Eigen::MatrixXd dv(dof, k), da(dof, k);
      for (Eigen::Index i = 0; i < k; ++i) {
        dv.col(i) = rng.vector(static_cast<int>(dof), -size, size);
        da.col(i) = rng.vector(static_cast<int>(dof), -size, size);
      }
      const double other = alternative_jerk(x, v + dv.cwiseProduct(v.cwiseAbs() + Eigen::MatrixXd::Ones(dof, k)),
                                            a + da.cwiseProduct(a.cwiseAbs() + Eigen::MatrixXd::Ones(dof, k)));
      ASSERT_GE(other, own * (1.0 - 1e-6)) << "case " << c << ", perturbation " << size;
    }
  }
}

TEST(ViaPhase, JerkIntegralMatchesQuadratureOfTheJerk) {
  RandomJoints rng(seed() + 4);
  for (int c = 0; c < 50; ++c) {
    const Case x = random_case(rng, c);
    const Phase p = build(x);
    // Midpoint rule on the physical jerk: ∫|q⃛|² dt = (τ-units integral) / T⁵.
    const int n = 20000;
    double sum = 0.0;
    for (int m = 0; m < n; ++m) sum += p.evaluate((m + 0.5) / n * x.T).qddd.squaredNorm() * x.T / n;
    const double exact = p.squared_jerk_integral() / std::pow(x.T, 5);
    ASSERT_NEAR(sum, exact, 1e-4 * exact) << "case " << c;
  }
}

TEST(ViaPhase, WithoutViasIsTheDirectMovement) {
  RandomJoints rng(seed() + 5);
  for (int c = 0; c < 100; ++c) {
    const int dof = rng.integer(1, 8);
    const JointState a = rng.state(dof), b = rng.state(dof);
    const double T = rng.scalar(0.5, 4.0);
    const Phase v = Phase::via(a, b, Eigen::MatrixXd(dof, 0), Eigen::VectorXd(0), T);
    const Phase d = Phase::direct(a, b, T);
    for (double tau : {0.0, 0.13, 0.5, 0.77, 1.0}) {
      const JointSample x = v.evaluate(tau * T), y = d.evaluate(tau * T);
      ASSERT_LT(max_abs_diff(x.q, y.q), 1e-9 * (1.0 + y.q.cwiseAbs().maxCoeff())) << c;
      ASSERT_LT(max_abs_diff(x.qddd, y.qddd), 1e-9 * (1.0 + y.qddd.cwiseAbs().maxCoeff())) << c;
    }
    EXPECT_NEAR(v.squared_jerk_integral(), d.squared_jerk_integral(),
                1e-9 * (1.0 + d.squared_jerk_integral()));
  }
}

TEST(ViaPhase, KeepsItsViasAndBoundaryConditionsOverAnotherDuration) {
  RandomJoints rng(seed() + 6);
  const Case x = random_case(rng, 1);
  const Phase p = build(x).with_duration(2.0 * x.T);
  EXPECT_EQ(p.kind(), PhaseKind::kVia);
  EXPECT_DOUBLE_EQ(p.duration(), 2.0 * x.T);
  EXPECT_EQ(p.via_postures(), x.vias);
  EXPECT_EQ(p.via_times(), x.times);
  EXPECT_LT(max_abs_diff(p.start_state().qd, x.start.qd), 1e-9 * scale(x, 1));
  EXPECT_LT(max_abs_diff(p.end_state().qdd, x.target.qdd), 1e-9 * scale(x, 2));
  EXPECT_EQ(to_string(p.kind()), "via");
}

TEST(ViaPhase, RejectsTimesThatDoNotIncreaseWithinTheMovement) {
  const JointState a = JointState::at_rest(Eigen::VectorXd::Zero(2));
  const Eigen::MatrixXd vias = Eigen::MatrixXd::Ones(2, 2);
  EXPECT_THROW(Phase::via(a, a, vias, Eigen::Vector2d(0.6, 0.4), 1.0), std::invalid_argument);
  EXPECT_THROW(Phase::via(a, a, vias, Eigen::Vector2d(0.0, 0.4), 1.0), std::invalid_argument);
  EXPECT_THROW(Phase::via(a, a, vias, Eigen::Vector2d(0.4, 1.0), 1.0), std::invalid_argument);
  EXPECT_THROW(Phase::via(a, a, vias, Eigen::Vector3d(0.2, 0.4, 0.6), 1.0), std::invalid_argument);
  EXPECT_THROW(Phase::via(a, a, vias, Eigen::Vector2d(0.2, 0.4), 0.0), std::invalid_argument);
  EXPECT_NO_THROW(Phase::via(a, a, vias, Eigen::Vector2d(0.2, 0.4), 1.0));
}

}  // namespace
}  // namespace hump
