// White-box tests of the internal IPOPT layer (src/solve): the adapter driven by hand the way
// IPOPT drives it, the derivative-checker parser, and the return-code mapping.
#include "ipopt_adapter.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "ipopt_journal.hpp"
#include "ipopt_status.hpp"
#include "test_problems.hpp"

namespace hump::detail {
namespace {

// HS71 that remembers, for every evaluation, the point it evaluated at.
class SpyHs71 : public test::Hs71 {
 public:
  std::vector<Eigen::VectorXd> new_points;
  std::vector<Eigen::VectorXd> evaluated_at;

  void new_point(const Eigen::VectorXd& x) override {
    new_points.push_back(x);
    Hs71::new_point(x);
  }
  double objective() override {
    evaluated_at.push_back(x_);
    return Hs71::objective();
  }
  void gradient(Eigen::Ref<Eigen::VectorXd> g) override {
    evaluated_at.push_back(x_);
    Hs71::gradient(g);
  }
  void constraints(Eigen::Ref<Eigen::VectorXd> g) override {
    evaluated_at.push_back(x_);
    Hs71::constraints(g);
  }
  void jacobian_values(Eigen::Ref<Eigen::VectorXd> v) override {
    evaluated_at.push_back(x_);
    Hs71::jacobian_values(v);
  }
  void hessian_values(double sigma, const Eigen::VectorXd& lambda,
                      Eigen::Ref<Eigen::VectorXd> v) override {
    evaluated_at.push_back(x_);
    Hs71::hessian_values(sigma, lambda, v);
  }
};

TEST(IpoptAdapter, NewPointExactlyWhenIpoptSaysNewX) {
  SpyHs71 p;
  IpoptAdapter a(p, /*exact_hessian=*/true, nullptr);
  ASSERT_EQ(a.validate(), "");
  const double x1[4] = {1.0, 2.0, 3.0, 4.0};
  const double x2[4] = {1.5, 2.5, 3.5, 4.5};
  const double lambda[2] = {0.5, -1.0};
  double f = 0.0;
  double grad[4], g[2], jac[8], hess[10];
  int rows[10], cols[10];

  // Structure calls carry no point and must not trigger new_point.
  EXPECT_TRUE(a.eval_jac_g(4, nullptr, false, 2, 8, rows, cols, nullptr));
  EXPECT_TRUE(a.eval_h(4, nullptr, false, 1.0, 2, nullptr, false, 10, rows, cols, nullptr));
  EXPECT_EQ(a.new_point_calls(), 0);
  // The very first evaluation gets a new_point even if IPOPT says new_x = false.
  EXPECT_TRUE(a.eval_g(4, x1, false, 2, g));
  EXPECT_TRUE(a.eval_f(4, x1, false, f));
  EXPECT_TRUE(a.eval_grad_f(4, x1, false, grad));
  EXPECT_EQ(a.new_point_calls(), 1);
  EXPECT_TRUE(a.eval_jac_g(4, x2, true, 2, 8, nullptr, nullptr, jac));
  EXPECT_TRUE(a.eval_f(4, x2, false, f));
  EXPECT_TRUE(a.eval_h(4, x2, false, 1.0, 2, lambda, true, 10, nullptr, nullptr, hess));
  EXPECT_EQ(a.new_point_calls(), 2);
  // new_x = true at a point equal to the last one still means new_point (IPOPT decides).
  EXPECT_TRUE(a.eval_f(4, x2, true, f));
  EXPECT_EQ(a.new_point_calls(), 3);

  ASSERT_EQ(p.new_points.size(), 3u);
  EXPECT_EQ(p.new_points[0], Eigen::Map<const Eigen::Vector4d>(x1));
  EXPECT_EQ(p.new_points[1], Eigen::Map<const Eigen::Vector4d>(x2));
  ASSERT_EQ(p.evaluated_at.size(), 7u);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(p.evaluated_at[k], p.new_points[0]) << k;
  for (int k = 3; k < 7; ++k) EXPECT_EQ(p.evaluated_at[k], p.new_points[1]) << k;
  // Values came through: f(x2), and the Hessian's (3,3) entry is 2 λ1.
  p.Hs71::new_point(p.new_points[1]);
  EXPECT_DOUBLE_EQ(f, p.Hs71::objective());
  EXPECT_DOUBLE_EQ(hess[9], -2.0);
}

TEST(IpoptAdapter, StructureIsReadOnceAndReturnedInOrder) {
  class CountingHs71 : public test::Hs71 {
   public:
    mutable int jacobian_structure_calls = 0;
    mutable int hessian_structure_calls = 0;
    SparsityPattern jacobian_structure() const override {
      ++jacobian_structure_calls;
      return Hs71::jacobian_structure();
    }
    SparsityPattern hessian_structure() const override {
      ++hessian_structure_calls;
      return Hs71::hessian_structure();
    }
  };
  CountingHs71 p;
  IpoptAdapter a(p, true, nullptr);
  int n = 0, m = 0, nnz_jac = 0, nnz_h = 0;
  Ipopt::TNLP::IndexStyleEnum style = Ipopt::TNLP::FORTRAN_STYLE;
  for (int repeat = 0; repeat < 3; ++repeat)
    ASSERT_TRUE(a.get_nlp_info(n, m, nnz_jac, nnz_h, style));
  EXPECT_EQ(n, 4);
  EXPECT_EQ(m, 2);
  EXPECT_EQ(nnz_jac, 8);
  EXPECT_EQ(nnz_h, 10);
  EXPECT_EQ(style, Ipopt::TNLP::C_STYLE);
  int rows[10], cols[10];
  ASSERT_TRUE(a.eval_h(4, nullptr, false, 1.0, 2, nullptr, false, 10, rows, cols, nullptr));
  EXPECT_EQ(rows[6], 3);
  EXPECT_EQ(cols[6], 0);
  EXPECT_EQ(p.jacobian_structure_calls, 1);
  EXPECT_EQ(p.hessian_structure_calls, 1);

  // With L-BFGS the Hessian is neither read nor offered.
  CountingHs71 q;
  IpoptAdapter b(q, false, nullptr);
  ASSERT_TRUE(b.get_nlp_info(n, m, nnz_jac, nnz_h, style));
  EXPECT_EQ(nnz_h, 0);
  EXPECT_EQ(q.hessian_structure_calls, 0);
  double h[1];
  EXPECT_FALSE(b.eval_h(4, nullptr, false, 1.0, 2, nullptr, false, 0, rows, cols, h));
}

TEST(IpoptAdapter, KeepsTheFirstExceptionAndLeavesTheProblemAlone) {
  class ThrowingGradient : public SpyHs71 {
   public:
    int gradient_calls = 0;
    void gradient(Eigen::Ref<Eigen::VectorXd>) override {
      ++gradient_calls;
      throw std::domain_error("first");
    }
  };
  ThrowingGradient p;
  IpoptAdapter a(p, false, nullptr);
  const double x[4] = {1.0, 2.0, 3.0, 4.0};
  double grad[4], f = 0.0;
  EXPECT_FALSE(a.eval_grad_f(4, x, true, grad));
  EXPECT_FALSE(a.eval_grad_f(4, x, false, grad));
  EXPECT_FALSE(a.eval_f(4, x, true, f));
  EXPECT_EQ(p.gradient_calls, 1);
  EXPECT_EQ(a.new_point_calls(), 1);
  EXPECT_TRUE(p.evaluated_at.empty());
  // IPOPT is told to stop at the next iteration boundary.
  EXPECT_FALSE(
      a.intermediate_callback(Ipopt::RegularMode, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, nullptr, nullptr));
  ASSERT_TRUE(a.error());
  EXPECT_THROW(std::rethrow_exception(a.error()), std::domain_error);
}

TEST(IpoptAdapter, WarmStartMultipliersGoToIpopt) {
  test::Hs71 p;
  const WarmStart warm{Eigen::Vector2d(-0.5, 0.25), Eigen::Vector4d(1, 2, 3, 4),
                       Eigen::Vector4d(5, 6, 7, 8)};
  IpoptAdapter a(p, false, &warm);
  double x[4], zl[4], zu[4], lambda[2];
  ASSERT_TRUE(a.get_starting_point(4, true, x, true, zl, zu, 2, true, lambda));
  EXPECT_EQ(Eigen::Map<Eigen::Vector4d>(x), p.start);
  EXPECT_EQ(Eigen::Map<Eigen::Vector4d>(zl), warm.multipliers_xl);
  EXPECT_EQ(Eigen::Map<Eigen::Vector4d>(zu), warm.multipliers_xu);
  EXPECT_EQ(Eigen::Map<Eigen::Vector2d>(lambda), warm.multipliers_g);
  // Without warm-start data a request for multipliers is a bug, reported, not invented.
  IpoptAdapter cold(p, false, nullptr);
  EXPECT_FALSE(cold.get_starting_point(4, true, x, true, zl, zu, 2, true, lambda));
  EXPECT_THROW(std::rethrow_exception(cold.error()), std::logic_error);
}

TEST(IpoptAdapter, TimeLimitStopsAtTheIterationBoundary) {
  test::Hs71 p;
  IpoptAdapter a(p, false, nullptr);
  a.set_time_limit(std::chrono::steady_clock::now(), 10.0);
  EXPECT_TRUE(
      a.intermediate_callback(Ipopt::RegularMode, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, nullptr, nullptr));
  EXPECT_FALSE(a.stopped_by_time());
  a.set_time_limit(std::chrono::steady_clock::now() - std::chrono::seconds(2), 1.0);
  EXPECT_FALSE(a.intermediate_callback(Ipopt::RestorationPhaseMode, 5, 0, 0, 0, 0, 0, 0, 0, 0, 0,
                                       nullptr, nullptr));
  EXPECT_TRUE(a.stopped_by_time());
  EXPECT_EQ(a.iterations(), 5);
}

TEST(MaxBoundViolation, MeasuresBoundsAndConstraintsIgnoringInfiniteOnes) {
  const Eigen::Vector2d x(0.0, 3.5);
  const Eigen::Vector2d xl(-1.0, -kNlpInfinity), xu(1.0, 3.0);
  const Eigen::Vector2d g(-2.5, 1e30);
  const Eigen::Vector2d gl(-2.0, 0.0), gu(kNlpInfinity, kNlpInfinity);
  EXPECT_DOUBLE_EQ(max_bound_violation(x, xl, xu, g, gl, gu), 0.5);
  EXPECT_DOUBLE_EQ(max_bound_violation(x, xl, xu, Eigen::Vector2d(-4.0, 0.0), gl, gu), 2.0);
  const Eigen::Vector2d nan_x(std::nan(""), 0.0);
  EXPECT_TRUE(std::isinf(max_bound_violation(nan_x, xl, xu, g, gl, gu)));
  EXPECT_TRUE(std::isinf(max_bound_violation(Eigen::Vector3d::Zero(), xl, xu, g, gl, gu)));
}

TEST(DerivativeCheckerParser, KeepsOnlyStarredLinesTrimmed) {
  const std::string output =
      "\nStarting derivative checker for first derivatives.\n\n"
      "* grad_f[          1] =  1.0000000000000000e+00    ~  2.0000000000000000e+00  "
      "[ 5.000e-01]\n"
      "  grad_f[          2] =  1.0e+00    ~  1.0e+00  [ 0.000e+00]\n"
      "* jac_g [    0,    3] =  2.5000000000000000e+01 v  ~  2.4500000000000000e+01  "
      "[ 2.041e-02]   \r\n"
      "*\n"
      "\nDerivative checker detected 2 error(s).\n";
  const std::vector<std::string> flagged = flagged_derivative_lines(output);
  ASSERT_EQ(flagged.size(), 2u);
  EXPECT_EQ(flagged[0],
            "grad_f[          1] =  1.0000000000000000e+00    ~  2.0000000000000000e+00  "
            "[ 5.000e-01]");
  EXPECT_EQ(flagged[1].rfind("jac_g [    0,    3]", 0), 0u);
  EXPECT_EQ(flagged[1].back(), ']');
  EXPECT_TRUE(flagged_derivative_lines("No errors detected by derivative checker.\n").empty());
  EXPECT_TRUE(flagged_derivative_lines("").empty());
}

TEST(StringJournal, CapturesOnlyTheOpenedCategory) {
  const Ipopt::SmartPtr<StringJournal> journal = new StringJournal("test");
  journal->SetPrintLevel(Ipopt::J_NLP, Ipopt::J_WARNING);
  Ipopt::Journalist journalist;
  journalist.AddJournal(Ipopt::GetRawPtr(journal));
  journalist.Printf(Ipopt::J_WARNING, Ipopt::J_NLP, "* grad_f[%5d] = %g\n", 3, 1.5);
  journalist.Printf(Ipopt::J_WARNING, Ipopt::J_MAIN, "not this\n");
  journalist.Printf(Ipopt::J_DETAILED, Ipopt::J_NLP, "nor this\n");
  EXPECT_EQ(journal->text(), "* grad_f[    3] = 1.5\n");
}

TEST(ReturnCodes, MapToOurStatusAsDocumented) {
  using S = SolveStatus;
  const std::vector<std::pair<Ipopt::ApplicationReturnStatus, S>> table{
      {Ipopt::Solve_Succeeded, S::kSolved},
      {Ipopt::Solved_To_Acceptable_Level, S::kSolvedAcceptable},
      {Ipopt::Infeasible_Problem_Detected, S::kInfeasible},
      {Ipopt::Maximum_Iterations_Exceeded, S::kMaxIterations},
      {Ipopt::Maximum_CpuTime_Exceeded, S::kMaxTime},
      {Ipopt::Restoration_Failed, S::kNumericalError},
      {Ipopt::Error_In_Step_Computation, S::kNumericalError},
      {Ipopt::Search_Direction_Becomes_Too_Small, S::kNumericalError},
      {Ipopt::Diverging_Iterates, S::kNumericalError},
      {Ipopt::Invalid_Number_Detected, S::kNumericalError},
      {Ipopt::Invalid_Problem_Definition, S::kProblemError},
      {Ipopt::Invalid_Option, S::kProblemError},
      {Ipopt::Not_Enough_Degrees_Of_Freedom, S::kProblemError},
      {Ipopt::User_Requested_Stop, S::kSolverError},
      {Ipopt::Feasible_Point_Found, S::kSolverError},
      {Ipopt::Unrecoverable_Exception, S::kSolverError},
      {Ipopt::NonIpopt_Exception_Thrown, S::kSolverError},
      {Ipopt::Insufficient_Memory, S::kSolverError},
      {Ipopt::Internal_Error, S::kSolverError},
  };
  for (const auto& [code, status] : table) {
    EXPECT_EQ(map_return_code(code, false), status) << return_code_name(code);
    EXPECT_NE(std::string(return_code_name(code)), "Unknown_Return_Code");
  }
  EXPECT_EQ(map_return_code(Ipopt::User_Requested_Stop, true), S::kMaxTime);
  EXPECT_EQ(std::string(return_code_name(Ipopt::Solved_To_Acceptable_Level)),
            "Solved_To_Acceptable_Level");
}

}  // namespace
}  // namespace hump::detail
