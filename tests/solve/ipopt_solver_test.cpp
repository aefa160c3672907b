// solve_ipopt end to end, on small NLPs with known solutions (test_problems.hpp).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "hump/solve/solver.hpp"
#include "test_problems.hpp"

namespace hump {
namespace {

using test::BoundedQuadratic;
using test::Hs71;
using test::InfeasibleLinear;
using test::Rosenbrock;

constexpr double kHs71Objective = 17.0140173;
const Eigen::Vector4d kHs71Solution(1.0, 4.7429994, 3.8211503, 1.3794082);

SolverOptions options_with(HessianMode hessian) {
  SolverOptions o;
  o.hessian = hessian;
  return o;
}

// ∇f + Jᵀλ − z_L + z_U at the result's x, from the problem's own derivatives.
Eigen::VectorXd kkt_stationarity(NlpProblem& p, const SolveResult& r) {
  const int n = p.num_variables();
  p.new_point(r.x);
  Eigen::VectorXd grad(n);
  p.gradient(grad);
  const SparsityPattern s = p.jacobian_structure();
  Eigen::VectorXd values(s.nonzeros());
  p.jacobian_values(values);
  Eigen::VectorXd residual = grad - r.multipliers_xl + r.multipliers_xu;
  for (int k = 0; k < s.nonzeros(); ++k)
    residual[s.cols[k]] += values[k] * r.multipliers_g[s.rows[k]];
  return residual;
}

void expect_hs71_solution(const SolveResult& r) {
  ASSERT_EQ(r.status, SolveStatus::kSolved) << r.message;
  EXPECT_TRUE(static_cast<bool>(r));
  EXPECT_EQ(r.message, "Solve_Succeeded");
  EXPECT_NEAR(r.objective, kHs71Objective, 1e-6);
  ASSERT_EQ(r.x.size(), 4);
  EXPECT_LT((r.x - kHs71Solution).norm(), 1e-5) << r.x.transpose();
  ASSERT_EQ(r.g.size(), 2);
  EXPECT_NEAR(r.g[0], 25.0, 1e-6);  // both constraints are active at x*
  EXPECT_NEAR(r.g[1], 40.0, 1e-6);
  EXPECT_LT(r.max_violation, 1e-6);
  EXPECT_GT(r.iterations, 0);
  EXPECT_GT(r.solve_ms, 0.0);
  EXPECT_TRUE(r.derivative_errors.empty());
}

TEST(SolveIpopt, Hs71WithLimitedMemoryHessian) {
  Hs71 p;
  const SolveResult r = solve_ipopt(p, options_with(HessianMode::kLimitedMemory));
  expect_hs71_solution(r);
  EXPECT_LT(kkt_stationarity(p, r).norm(), 1e-5);
}

TEST(SolveIpopt, Hs71WithExactHessian) {
  Hs71 p;
  const SolveResult exact = solve_ipopt(p, options_with(HessianMode::kExact));
  expect_hs71_solution(exact);
  EXPECT_LT(kkt_stationarity(p, exact).norm(), 1e-5);
  // Newton steps: HS71 takes IPOPT 8 iterations with the exact Hessian.
  EXPECT_LE(exact.iterations, 10);
}

TEST(SolveIpopt, MultipliersHaveIpoptsSigns) {
  Hs71 p;
  const SolveResult r = solve_ipopt(p, options_with(HessianMode::kExact));
  ASSERT_TRUE(r) << r.message;
  // g0 ≥ 25 active at its lower bound → λ0 < 0 (IPOPT's L = f + gᵀλ); x1 = 1 at its bound.
  EXPECT_LT(r.multipliers_g[0], -0.1);
  EXPECT_GT(r.multipliers_xl[0], 0.1);
  EXPECT_LT(r.multipliers_xu.cwiseAbs().maxCoeff(), 1e-6);
}

TEST(SolveIpopt, BoundsOnlyQuadraticLandsOnTheClampedCenter) {
  for (const HessianMode mode : {HessianMode::kLimitedMemory, HessianMode::kExact}) {
    BoundedQuadratic p;
    const SolveResult r = solve_ipopt(p, options_with(mode));
    ASSERT_EQ(r.status, SolveStatus::kSolved) << r.message;
    const Eigen::Vector3d expected(-1.0, 0.5, 1.0);
    EXPECT_LT((r.x - expected).norm(), 1e-6) << r.x.transpose();
    EXPECT_NEAR(r.objective, 1.0 + 0.0 + 4.0, 1e-6);
    EXPECT_EQ(r.g.size(), 0);
    EXPECT_EQ(r.multipliers_g.size(), 0);
    // Active bounds carry |∂f/∂x| = 2|bound − c|; inactive ones ~0.
    EXPECT_NEAR(r.multipliers_xl[0], 2.0, 1e-5);
    EXPECT_NEAR(r.multipliers_xu[2], 4.0, 1e-5);
    EXPECT_LT(std::abs(r.multipliers_xl[1]) + std::abs(r.multipliers_xu[1]), 1e-5);
    EXPECT_LT(r.max_violation, 1e-8);
  }
}

TEST(SolveIpopt, ZeroConstraintsAndNoBounds) {
  Rosenbrock p;
  SolverOptions o;
  o.tolerance = 1e-10;
  const SolveResult r = solve_ipopt(p, o);
  ASSERT_EQ(r.status, SolveStatus::kSolved) << r.message;
  EXPECT_LT((r.x - Eigen::Vector2d(1.0, 1.0)).norm(), 1e-6) << r.x.transpose();
  EXPECT_EQ(r.g.size(), 0);
  EXPECT_EQ(r.max_violation, 0.0);
}

// Records the order of new_point and evaluations.
class RecordingHs71 : public Hs71 {
 public:
  enum class Event { kNewPoint, kEvaluation };
  std::vector<Event> events;
  std::vector<Eigen::VectorXd> points;

  void new_point(const Eigen::VectorXd& x) override {
    events.push_back(Event::kNewPoint);
    points.push_back(x);
    Hs71::new_point(x);
  }
  double objective() override { return record(Hs71::objective()); }
  void gradient(Eigen::Ref<Eigen::VectorXd> g) override {
    record(0.0);
    Hs71::gradient(g);
  }
  void constraints(Eigen::Ref<Eigen::VectorXd> g) override {
    record(0.0);
    Hs71::constraints(g);
  }
  void jacobian_values(Eigen::Ref<Eigen::VectorXd> v) override {
    record(0.0);
    Hs71::jacobian_values(v);
  }
  void hessian_values(double sigma, const Eigen::VectorXd& lambda,
                      Eigen::Ref<Eigen::VectorXd> v) override {
    record(0.0);
    Hs71::hessian_values(sigma, lambda, v);
  }

 private:
  double record(double value) {
    events.push_back(Event::kEvaluation);
    return value;
  }
};

TEST(SolveIpopt, NewPointComesFirstAndIsNeverRedundant) {
  for (const HessianMode mode : {HessianMode::kLimitedMemory, HessianMode::kExact}) {
    RecordingHs71 p;
    const SolveResult r = solve_ipopt(p, options_with(mode));
    ASSERT_TRUE(r) << r.message;
    ASSERT_FALSE(p.events.empty());
    EXPECT_EQ(p.events.front(), RecordingHs71::Event::kNewPoint);
    // new_point only on IPOPT's request, which always comes with an evaluation: never two in
    // a row, never one left unused at the end.
    for (std::size_t k = 1; k < p.events.size(); ++k)
      EXPECT_FALSE(p.events[k] == RecordingHs71::Event::kNewPoint &&
                   p.events[k - 1] == RecordingHs71::Event::kNewPoint)
          << "event " << k;
    EXPECT_EQ(p.events.back(), RecordingHs71::Event::kEvaluation);
    // At least one point per iteration, and far fewer points than evaluations.
    const long points = static_cast<long>(p.points.size());
    const long evaluations = static_cast<long>(p.events.size()) - points;
    EXPECT_GE(points, r.iterations);
    EXPECT_GT(evaluations, 2 * points);
    // The last point is solve_ipopt's own look at the reported x (f, g, violation), and the
    // one before it is where IPOPT last evaluated, the same x.
    ASSERT_GE(p.points.size(), 2u);
    EXPECT_EQ(p.points.back(), r.x);
    EXPECT_EQ(p.points[p.points.size() - 2], r.x);
    Hs71 fresh;
    fresh.new_point(r.x);
    EXPECT_DOUBLE_EQ(fresh.objective(), r.objective);
  }
}

TEST(SolveIpopt, InfeasibleProblemIsReportedAsSuch) {
  InfeasibleLinear p;
  const SolveResult r = solve_ipopt(p, SolverOptions{});
  EXPECT_EQ(r.status, SolveStatus::kInfeasible) << r.message;
  EXPECT_EQ(r.message, "Infeasible_Problem_Detected");
  EXPECT_FALSE(static_cast<bool>(r));
  EXPECT_GE(r.max_violation, 1.0 - 1e-6);  // x1 + x2 ≤ 2 < 3
}

TEST(SolveIpopt, IterationLimit) {
  Hs71 p;
  SolverOptions o;
  o.max_iterations = 3;
  const SolveResult r = solve_ipopt(p, o);
  EXPECT_EQ(r.status, SolveStatus::kMaxIterations) << r.message;
  EXPECT_EQ(r.message, "Maximum_Iterations_Exceeded");
  EXPECT_EQ(r.iterations, 3);
  EXPECT_EQ(r.x.size(), 4);  // the last iterate is still reported
}

class SleepyRosenbrock : public Rosenbrock {
 public:
  void new_point(const Eigen::VectorXd& x) override {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    Rosenbrock::new_point(x);
  }
};

TEST(SolveIpopt, WallClockLimitStopsASleepingProblem) {
  SleepyRosenbrock p;
  SolverOptions o;
  o.max_wall_time = 0.05;  // s; sleeping costs no CPU, so only our wall clock can stop it
  const SolveResult r = solve_ipopt(p, o);
  EXPECT_EQ(r.status, SolveStatus::kMaxTime) << r.message;
  EXPECT_NE(r.message.find("User_Requested_Stop"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("wall-clock"), std::string::npos) << r.message;
  EXPECT_GE(r.solve_ms, 50.0);
  // The overrun is at most one iteration (the first takes ~17 points here); unhurried, the
  // solve visits ~100 points, over 1 s.
  EXPECT_LT(r.solve_ms, 600.0);
  // The same problem unhurried needs many more iterations than were allowed here.
  Rosenbrock quick;
  const SolveResult full = solve_ipopt(quick, SolverOptions{});
  ASSERT_TRUE(full) << full.message;
  EXPECT_LT(r.iterations, full.iterations);
}

// Throws `Error(message)` from the chosen callback at its `after`-th call; counts calls after.
template <class Error>
class ThrowingHs71 : public Hs71 {
 public:
  enum class Where { kNewPoint, kObjective, kJacobian, kHessian };
  ThrowingHs71(Where where, int after) : where_(where), after_(after) {}
  int calls_after_throw = 0;

  void new_point(const Eigen::VectorXd& x) override {
    maybe_throw(Where::kNewPoint);
    Hs71::new_point(x);
  }
  double objective() override {
    maybe_throw(Where::kObjective);
    return Hs71::objective();
  }
  void gradient(Eigen::Ref<Eigen::VectorXd> g) override {
    count();
    Hs71::gradient(g);
  }
  void constraints(Eigen::Ref<Eigen::VectorXd> g) override {
    count();
    Hs71::constraints(g);
  }
  void jacobian_values(Eigen::Ref<Eigen::VectorXd> v) override {
    maybe_throw(Where::kJacobian);
    Hs71::jacobian_values(v);
  }
  void hessian_values(double sigma, const Eigen::VectorXd& lambda,
                      Eigen::Ref<Eigen::VectorXd> v) override {
    maybe_throw(Where::kHessian);
    Hs71::hessian_values(sigma, lambda, v);
  }

 private:
  void count() {
    if (thrown_) ++calls_after_throw;
  }
  void maybe_throw(Where where) {
    count();
    if (where != where_ || thrown_) return;
    if (++calls_ == after_) {
      thrown_ = true;
      throw Error("thrown by the problem at call " + std::to_string(calls_));
    }
  }
  Where where_;
  int after_;
  int calls_ = 0;
  bool thrown_ = false;
};

template <class Error>
void expect_rethrown(typename ThrowingHs71<Error>::Where where, int after, HessianMode mode) {
  ThrowingHs71<Error> p(where, after);
  try {
    solve_ipopt(p, options_with(mode));
    ADD_FAILURE() << "no exception";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "thrown by the problem at call " + std::to_string(after));
  } catch (...) {
    ADD_FAILURE() << "wrong exception type";
  }
  EXPECT_EQ(p.calls_after_throw, 0) << "the problem was called after it threw";
}

TEST(SolveIpopt, ExceptionFromACallbackIsRethrownUnchanged) {
  using Range = ThrowingHs71<std::out_of_range>;
  using Runtime = ThrowingHs71<std::runtime_error>;
  expect_rethrown<std::out_of_range>(Range::Where::kObjective, 5, HessianMode::kLimitedMemory);
  expect_rethrown<std::out_of_range>(Range::Where::kNewPoint, 1, HessianMode::kLimitedMemory);
  expect_rethrown<std::runtime_error>(Runtime::Where::kNewPoint, 4, HessianMode::kLimitedMemory);
  expect_rethrown<std::runtime_error>(Runtime::Where::kJacobian, 3, HessianMode::kLimitedMemory);
  expect_rethrown<std::runtime_error>(Runtime::Where::kHessian, 2, HessianMode::kExact);
}

class NanHs71 : public Hs71 {
 public:
  double objective() override { return std::numeric_limits<double>::quiet_NaN(); }
};

TEST(SolveIpopt, NanObjectiveIsANumericalError) {
  NanHs71 p;
  const SolveResult r = solve_ipopt(p, SolverOptions{});
  EXPECT_FALSE(succeeded(r.status));
  EXPECT_EQ(r.status, SolveStatus::kNumericalError) << r.message;
  // Measured by us at the reported point (IPOPT's start, pushed into the box): there
  // Σ xi² ≈ 52 against = 40, whatever IPOPT left in its (never evaluated) g.
  ASSERT_EQ(r.x.size(), 4);
  EXPECT_LT((r.x - p.start).norm(), 0.1);
  EXPECT_NEAR(r.max_violation, r.x.squaredNorm() - 40.0, 1e-12);
  EXPECT_GT(r.max_violation, 11.0);
  EXPECT_TRUE(std::isnan(r.objective));
}

TEST(SolveIpopt, WarmStartNeedsFewerIterationsOnAPerturbedProblem) {
  for (const HessianMode mode : {HessianMode::kLimitedMemory, HessianMode::kExact}) {
    Hs71 p;
    const SolveResult first = solve_ipopt(p, options_with(mode));
    ASSERT_TRUE(first) << first.message;

    Hs71 perturbed;
    perturbed.sum_squares = 40.5;
    perturbed.start = first.x;
    const SolveResult cold = solve_ipopt(perturbed, options_with(mode));
    ASSERT_TRUE(cold) << cold.message;

    SolverOptions o = options_with(mode);
    o.warm_start = true;
    o.mu_init = 1e-6;
    const WarmStart warm{first.multipliers_g, first.multipliers_xl, first.multipliers_xu};
    const SolveResult hot = solve_ipopt(perturbed, o, warm);
    ASSERT_TRUE(hot) << hot.message;
    EXPECT_LT(hot.iterations, cold.iterations);
    EXPECT_NEAR(hot.objective, cold.objective, 1e-6);
    EXPECT_LT((hot.x - cold.x).norm(), 1e-5);
    EXPECT_NEAR(hot.g[1], 40.5, 1e-6);
  }
}

TEST(SolveIpopt, WarmStartIgnoredUnlessRequested) {
  Hs71 p;
  const SolveResult cold = solve_ipopt(p, SolverOptions{});
  // Garbage multipliers, but options.warm_start is false: same solve as without them.
  const WarmStart junk{Eigen::Vector2d(1e3, 1e3), Eigen::Vector4d::Constant(1e3),
                       Eigen::Vector4d::Constant(1e3)};
  const SolveResult again = solve_ipopt(p, SolverOptions{}, junk);
  EXPECT_EQ(again.iterations, cold.iterations);
  EXPECT_EQ(again.x, cold.x);
}

TEST(SolveIpopt, DerivativeCheckerPassesCorrectDerivatives) {
  RecordingHs71 p;
  SolverOptions o;
  o.derivative_test = true;
  const SolveResult r = solve_ipopt(p, o);
  expect_hs71_solution(r);
  EXPECT_TRUE(r.derivative_errors.empty());
}

TEST(SolveIpopt, DerivativeCheckerFlagsAWrongGradientEntry) {
  Hs71 p;
  p.gradient_error = 1.0;
  SolverOptions o;
  o.derivative_test = true;
  o.max_iterations = 5;  // the check runs first; the wrong solve after it does not matter
  const SolveResult r = solve_ipopt(p, o);
  ASSERT_EQ(r.derivative_errors.size(), 1u);
  const std::string& line = r.derivative_errors[0];
  EXPECT_EQ(line.rfind("grad_f[", 0), 0u) << line;
  EXPECT_NE(line.find(" 1] = "), std::string::npos) << line;
  EXPECT_NE(line.find('~'), std::string::npos) << line;
}

TEST(SolveIpopt, DerivativeCheckerFlagsAWrongJacobianEntry) {
  Hs71 p;
  p.jacobian_error = 0.5;
  SolverOptions o;
  o.derivative_test = true;
  o.max_iterations = 5;
  const SolveResult r = solve_ipopt(p, o);
  ASSERT_EQ(r.derivative_errors.size(), 1u);
  const std::string& line = r.derivative_errors[0];
  EXPECT_EQ(line.rfind("jac_g [", 0), 0u) << line;
  EXPECT_NE(line.find("0,    3]"), std::string::npos) << line;
}

TEST(SolveIpopt, NoDerivativeReportWithoutTheChecker) {
  Hs71 p;
  p.gradient_error = 1.0;
  SolverOptions o;
  o.max_iterations = 5;
  EXPECT_TRUE(solve_ipopt(p, o).derivative_errors.empty());
}

class BrokenJacobianHs71 : public Hs71 {
 public:
  SparsityPattern jacobian_structure() const override {
    SparsityPattern p = Hs71::jacobian_structure();
    p.cols[5] = 4;  // one past the last variable
    return p;
  }
};

class UpperTriangleHs71 : public Hs71 {
 public:
  SparsityPattern hessian_structure() const override {
    SparsityPattern p = Hs71::hessian_structure();
    std::swap(p.rows[1], p.cols[1]);  // (1,0) → (0,1)
    return p;
  }
};

class CrossedBoundsHs71 : public Hs71 {
 public:
  void bounds(Eigen::Ref<Eigen::VectorXd> xl, Eigen::Ref<Eigen::VectorXd> xu,
              Eigen::Ref<Eigen::VectorXd> gl, Eigen::Ref<Eigen::VectorXd> gu) const override {
    Hs71::bounds(xl, xu, gl, gu);
    xl[2] = 6.0;
  }
};

TEST(SolveIpopt, MalformedProblemsAreProblemErrorsNamingTheEntry) {
  BrokenJacobianHs71 jacobian;
  const SolveResult a = solve_ipopt(jacobian, SolverOptions{});
  EXPECT_EQ(a.status, SolveStatus::kProblemError);
  EXPECT_NE(a.message.find("jacobian_structure() entry 5 at (1, 4)"), std::string::npos)
      << a.message;

  UpperTriangleHs71 hessian;
  const SolveResult b = solve_ipopt(hessian, options_with(HessianMode::kExact));
  EXPECT_EQ(b.status, SolveStatus::kProblemError);
  EXPECT_NE(b.message.find("above the diagonal"), std::string::npos) << b.message;
  // The Hessian structure is not even read with L-BFGS.
  EXPECT_TRUE(solve_ipopt(hessian, SolverOptions{}));

  CrossedBoundsHs71 crossed;
  const SolveResult c = solve_ipopt(crossed, SolverOptions{});
  EXPECT_EQ(c.status, SolveStatus::kProblemError);
  EXPECT_NE(c.message.find("variable 2"), std::string::npos) << c.message;
  EXPECT_NE(c.message.find("hs71"), std::string::npos) << c.message;
}

TEST(SolveIpopt, TooFewDegreesOfFreedomIsAProblemError) {
  // Two equalities on one variable.
  class Overdetermined : public InfeasibleLinear {
   public:
    int num_variables() const override { return 1; }
    int num_constraints() const override { return 2; }
    void bounds(Eigen::Ref<Eigen::VectorXd> xl, Eigen::Ref<Eigen::VectorXd> xu,
                Eigen::Ref<Eigen::VectorXd> gl, Eigen::Ref<Eigen::VectorXd> gu) const override {
      xl << -kNlpInfinity;
      xu << kNlpInfinity;
      gl << 1.0, 2.0;
      gu << 1.0, 2.0;
    }
    void initial_point(Eigen::Ref<Eigen::VectorXd> x0) const override { x0 << 0.0; }
    SparsityPattern jacobian_structure() const override { return {{0, 1}, {0, 0}}; }
    void new_point(const Eigen::VectorXd& x) override { x_ = x; }
    double objective() override { return x_[0] * x_[0]; }
    void gradient(Eigen::Ref<Eigen::VectorXd> g) override { g << 2.0 * x_[0]; }
    void constraints(Eigen::Ref<Eigen::VectorXd> g) override { g << x_[0], 2.0 * x_[0]; }
    void jacobian_values(Eigen::Ref<Eigen::VectorXd> v) override { v << 1.0, 2.0; }

   private:
    Eigen::VectorXd x_;
  };
  Overdetermined p;
  const SolveResult r = solve_ipopt(p, SolverOptions{});
  EXPECT_EQ(r.status, SolveStatus::kProblemError) << r.message;
  EXPECT_EQ(r.message, "Not_Enough_Degrees_Of_Freedom");
}

TEST(SolveIpopt, ContractViolationsThrow) {
  Rosenbrock no_hessian;
  EXPECT_THROW(solve_ipopt(no_hessian, options_with(HessianMode::kExact)), std::invalid_argument);
  Hs71 p;
  SolverOptions o;
  o.max_wall_time = 0.0;
  EXPECT_THROW(solve_ipopt(p, o), std::invalid_argument);
  o = SolverOptions{};
  o.tolerance = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(solve_ipopt(p, o), std::invalid_argument);
  o = SolverOptions{};
  o.warm_start = true;
  const WarmStart short_lambda{Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(4),
                               Eigen::VectorXd::Zero(4)};
  try {
    solve_ipopt(p, o, short_lambda);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("multipliers_g has 1 entries, expected 2"),
              std::string::npos)
        << e.what();
  }
}

TEST(SolveStatusText, EveryStatusHasItsOwnName) {
  const std::vector<SolveStatus> all{SolveStatus::kSolved,       SolveStatus::kSolvedAcceptable,
                                     SolveStatus::kInfeasible,   SolveStatus::kMaxIterations,
                                     SolveStatus::kMaxTime,      SolveStatus::kNumericalError,
                                     SolveStatus::kProblemError, SolveStatus::kSolverError};
  std::vector<std::string_view> names;
  for (const SolveStatus s : all) {
    const std::string_view name = to_string(s);
    EXPECT_NE(name, "unknown");
    for (const std::string_view other : names) EXPECT_NE(name, other);
    names.push_back(name);
  }
  EXPECT_EQ(to_string(SolveStatus::kMaxTime), "max_time");
  EXPECT_TRUE(succeeded(SolveStatus::kSolvedAcceptable));
  EXPECT_FALSE(succeeded(SolveStatus::kMaxIterations));
}

}  // namespace
}  // namespace hump
