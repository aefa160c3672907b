// solve_dense on the small NLPs with known solutions that test IPOPT (test_problems.hpp), and
// against IPOPT itself on seeded random polytope projections: same points, same statuses.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "../support/ipopt_required.hpp"
#include "../support/property_env.hpp"
#include "hump/solve/solver.hpp"
#include "test_problems.hpp"

namespace hump {
namespace {

using test::BoundedQuadratic;
using test::HalfSpaces;
using test::Hs71;
using test::InfeasibleLinear;
using test::Rosenbrock;

constexpr double kHs71Objective = 17.0140173;
const Eigen::Vector4d kHs71Solution(1.0, 4.7429994, 3.8211503, 1.3794082);

SolverOptions dense_options(HessianMode hessian = HessianMode::kLimitedMemory) {
  SolverOptions o;
  o.backend = SolverBackend::kDense;
  o.hessian = hessian;
  return o;
}

// ∇f + Jᵀλ − z_L + z_U at the result's x (IPOPT's sign convention for the multipliers).
Eigen::VectorXd kkt_stationarity(NlpProblem& p, const SolveResult& r) {
  p.new_point(r.x);
  Eigen::VectorXd grad(p.num_variables());
  p.gradient(grad);
  const SparsityPattern s = p.jacobian_structure();
  Eigen::VectorXd values(s.nonzeros());
  p.jacobian_values(values);
  Eigen::VectorXd residual = grad - r.multipliers_xl + r.multipliers_xu;
  for (int k = 0; k < s.nonzeros(); ++k) residual[s.cols[k]] += values[k] * r.multipliers_g[s.rows[k]];
  return residual;
}

TEST(SolveDense, Hs71WithBfgsAndWithExactHessian) {
  for (const HessianMode mode : {HessianMode::kLimitedMemory, HessianMode::kExact}) {
    Hs71 p;
    const SolveResult r = solve(p, dense_options(mode));
    ASSERT_EQ(r.status, SolveStatus::kSolved) << r.message;
    EXPECT_NEAR(r.objective, kHs71Objective, 1e-6);
    EXPECT_LT((r.x - kHs71Solution).norm(), 1e-5) << r.x.transpose();
    EXPECT_NEAR(r.g[0], 25.0, 1e-6);
    EXPECT_NEAR(r.g[1], 40.0, 1e-6);
    EXPECT_LT(r.max_violation, 1e-6);
    EXPECT_GT(r.iterations, 0);
    EXPECT_LT(kkt_stationarity(p, r).lpNorm<Eigen::Infinity>(), 1e-5);
    // IPOPT's signs: g0 ≥ 25 active (λ < 0), g1 = 40 (λ ≠ 0), x1 ≥ 1 active (z_L > 0).
    EXPECT_LT(r.multipliers_g[0], 0.0);
    EXPECT_GT(r.multipliers_xl[0], 0.1);
  }
}

TEST(SolveDense, BoundsOnlyAndUnconstrained) {
  BoundedQuadratic q;
  const SolveResult r = solve_dense(q, dense_options());
  ASSERT_TRUE(r) << r.message;
  if (ipopt_available()) {  // IPOPT's answer as the reference, where there is one
    SolveResult ref = solve_ipopt(q, SolverOptions{});
    ASSERT_TRUE(ref);
    EXPECT_LT((r.x - ref.x).norm(), 1e-5);
  }
  Rosenbrock rb;
  const SolveResult rr = solve_dense(rb, dense_options());
  ASSERT_TRUE(rr) << rr.message;
  EXPECT_LT((rr.x - Eigen::Vector2d(1.0, 1.0)).norm(), 1e-4) << rr.x.transpose();
}

TEST(SolveDense, InfeasibleIterationAndTimeLimits) {
  InfeasibleLinear p;
  const SolveResult r = solve_dense(p, dense_options());
  EXPECT_EQ(r.status, SolveStatus::kInfeasible) << r.message;
  EXPECT_GE(r.max_violation, 1.0 - 1e-6);

  Hs71 h;
  SolverOptions o = dense_options();
  o.max_iterations = 3;
  const SolveResult limited = solve_dense(h, o);
  EXPECT_EQ(limited.status, SolveStatus::kMaxIterations);
  EXPECT_EQ(limited.iterations, 3);
  EXPECT_EQ(limited.x.size(), 4);
}

// min −k x s.t. x ≤ 1, x ∈ [−10, 10]: the row's multiplier is k, far above the elastic
// penalty's first ν = 1, so the penalised problem's first answer sits at x's bound with the
// row violated; ν must grow past k before the answer is x = 1.
class SteepPull : public NlpProblem {
 public:
  explicit SteepPull(double k) : k_(k) {}
  int num_variables() const override { return 1; }
  int num_constraints() const override { return 1; }
  void bounds(Eigen::Ref<Eigen::VectorXd> xl, Eigen::Ref<Eigen::VectorXd> xu,
              Eigen::Ref<Eigen::VectorXd> gl, Eigen::Ref<Eigen::VectorXd> gu) const override {
    xl << -10.0;
    xu << 10.0;
    gl << -kNlpInfinity;
    gu << 1.0;
  }
  void initial_point(Eigen::Ref<Eigen::VectorXd> x0) const override { x0 << 0.0; }
  SparsityPattern jacobian_structure() const override { return {{0}, {0}}; }
  void new_point(const Eigen::VectorXd& x) override { x_ = x[0]; }
  double objective() override { return -k_ * x_; }
  void gradient(Eigen::Ref<Eigen::VectorXd> g) override { g << -k_; }
  void constraints(Eigen::Ref<Eigen::VectorXd> g) override { g << x_; }
  void jacobian_values(Eigen::Ref<Eigen::VectorXd> v) override { v << 1.0; }
  std::string name() const override { return "steep_pull"; }

 private:
  double k_;
  double x_ = 0.0;
};

TEST(SolveDense, ElasticPenaltyGrowsPastTheMultiplierARowNeeds) {
  for (const double k : {0.5, 100.0, 1e5}) {
    SteepPull p(k);
    const SolveResult r = solve_dense(p, dense_options());
    ASSERT_TRUE(r) << "k " << k << ": " << r.message;
    EXPECT_NEAR(r.x[0], 1.0, 1e-6) << "k " << k;
    EXPECT_NEAR(r.multipliers_g[0], k, 1e-3 * k) << "k " << k;
  }
  SolverOptions bad = dense_options();
  bad.dense_elastic_init = -1.0;
  SteepPull p(1.0);
  EXPECT_THROW(solve_dense(p, bad), std::invalid_argument);
}

// A start far outside the polytope (every violated row by up to several units) reaches the
// projection IPOPT finds: the elastic rows make the start a point of the penalised problem.
class HalfSpacesFarStart : public HalfSpaces {
 public:
  using HalfSpaces::HalfSpaces;
  void initial_point(Eigen::Ref<Eigen::VectorXd> x0) const override {
    x0 = Eigen::VectorXd::LinSpaced(7, 3.0, 9.0);
  }
};

TEST(SolveDense, StartFarOutsideTheFeasibleSetReachesIpoptsOptimum) {
  HUMP_SKIP_WITHOUT_IPOPT();
  for (const int m : {24, 200, 1000}) {
    HalfSpacesFarStart a(m), b(m);
    const SolveResult ref = solve_ipopt(a, SolverOptions{});
    const SolveResult r = solve_dense(b, dense_options());
    ASSERT_TRUE(ref) << m;
    ASSERT_TRUE(r) << m << ": " << r.message;
    EXPECT_LT(r.max_violation, 1e-6);
    EXPECT_NEAR(r.objective, ref.objective, 1e-4 * std::max(1.0, ref.objective)) << m;
  }
}

class ThrowingHs71 : public Hs71 {
 public:
  int calls = 0;
  void jacobian_values(Eigen::Ref<Eigen::VectorXd> v) override {
    if (++calls == 3) throw std::out_of_range("jacobian blew up");
    Hs71::jacobian_values(v);
  }
};

TEST(SolveDense, ExceptionsPropagateAndBadDataIsAProblemError) {
  ThrowingHs71 p;
  EXPECT_THROW(
      {
        try {
          solve_dense(p, dense_options());
        } catch (const std::out_of_range& e) {
          EXPECT_STREQ(e.what(), "jacobian blew up");
          throw;
        }
      },
      std::out_of_range);
  SolverOptions bad = dense_options();
  bad.tolerance = -1.0;
  Hs71 h;
  EXPECT_THROW(solve_dense(h, bad), std::invalid_argument);
  SolverOptions exact = dense_options(HessianMode::kExact);
  InfeasibleLinear no_hessian;
  EXPECT_THROW(solve_dense(no_hessian, exact), std::invalid_argument);
}

class WrongGradientHs71 : public Hs71 {
 public:
  void gradient(Eigen::Ref<Eigen::VectorXd> g) override {
    Hs71::gradient(g);
    g[1] += 1.0;
  }
};

TEST(SolveDense, DerivativeCheckFlagsExactlyTheWrongEntry) {
  Hs71 good;
  SolverOptions o = dense_options();
  o.derivative_test = true;
  EXPECT_TRUE(solve_dense(good, o).derivative_errors.empty());
  WrongGradientHs71 wrong;
  const SolveResult r = solve_dense(wrong, o);
  ASSERT_EQ(r.derivative_errors.size(), 1u);
  EXPECT_EQ(r.derivative_errors[0].rfind("grad_f[1]", 0), 0u) << r.derivative_errors[0];
}

TEST(SolveDense, WarmStartFromEitherBackendNeedsFewerIterations) {
  HUMP_SKIP_WITHOUT_IPOPT();
  Hs71 p;
  const SolveResult first = solve_ipopt(p, SolverOptions{});
  ASSERT_TRUE(first);
  Hs71 perturbed;
  perturbed.sum_squares = 40.5;
  perturbed.start = first.x;
  const SolveResult cold = solve_dense(perturbed, dense_options());
  ASSERT_TRUE(cold) << cold.message;
  SolverOptions o = dense_options();
  o.warm_start = true;
  o.mu_init = 1e-6;
  const SolveResult hot =
      solve_dense(perturbed, o, WarmStart{first.multipliers_g, first.multipliers_xl, first.multipliers_xu});
  ASSERT_TRUE(hot) << hot.message;
  EXPECT_LT(hot.iterations, cold.iterations);
  EXPECT_NEAR(hot.objective, cold.objective, 1e-6);
  EXPECT_NEAR(hot.g[1], 40.5, 1e-6);
}

// Seeded random projections onto polytopes (7 variables, 24–1000 half-spaces): the dense
// backend reaches the optimum (unique: the problem is strictly convex) as closely as IPOPT at
// the same tolerance. At tol 1e-6 both stop ~1e-4 inside the active set (measured: 0.8–2.3e-4
// from IPOPT at tol 1e-10), hence the 5e-4 on x against that tight reference.
TEST(SolveDenseProperty, SameOptimumAsIpoptOnRandomPolytopes) {
  HUMP_SKIP_WITHOUT_IPOPT();
  const int cases = test::property_cases(40);
  std::mt19937 rng(test::property_seed(11));
  std::uniform_int_distribution<int> rows(24, 1000);
  for (int c = 0; c < cases; ++c) {
    const int m = rows(rng);
    const unsigned seed = static_cast<unsigned>(rng());
    HalfSpaces a(m, seed), b(m, seed), t(m, seed);
    const SolveResult ref = solve_ipopt(a, SolverOptions{});
    SolverOptions tight;
    tight.tolerance = 1e-10;
    const SolveResult exact = solve_ipopt(t, tight);
    ASSERT_TRUE(exact) << "case " << c;
    const SolveResult r = solve_dense(b, dense_options());
    ASSERT_TRUE(ref) << "case " << c << " m " << m << ": ipopt " << ref.message;
    ASSERT_TRUE(r) << "case " << c << " m " << m << ": dense " << r.message;
    EXPECT_LT(r.max_violation, 1e-6) << "case " << c;
    EXPECT_LT(r.objective, ref.objective + 1e-6 * (1.0 + std::abs(ref.objective))) << "case " << c;
    EXPECT_LT((r.x - exact.x).norm(), 5e-4) << "case " << c << " m " << m;
  }
}

}  // namespace
}  // namespace hump
