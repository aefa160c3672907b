// Backend-independent parts of solver.hpp.
#include "hump/solve/solver.hpp"

namespace hump {

std::string_view to_string(SolveStatus status) {
  switch (status) {
    case SolveStatus::kSolved:
      return "solved";
    case SolveStatus::kSolvedAcceptable:
      return "solved_acceptable";
    case SolveStatus::kInfeasible:
      return "infeasible";
    case SolveStatus::kMaxIterations:
      return "max_iterations";
    case SolveStatus::kMaxTime:
      return "max_time";
    case SolveStatus::kNumericalError:
      return "numerical_error";
    case SolveStatus::kProblemError:
      return "problem_error";
    case SolveStatus::kSolverError:
      return "solver_error";
  }
  return "unknown";
}

std::string_view to_string(SolverBackend backend) {
  switch (backend) {
    case SolverBackend::kIpopt:
      return "ipopt";
    case SolverBackend::kDense:
      return "dense";
  }
  return "unknown";
}

SolveResult solve(NlpProblem& problem, const SolverOptions& options,
                  const std::optional<WarmStart>& warm) {
  if (options.backend != SolverBackend::kDense) return solve_ipopt(problem, options, warm);
  SolveResult dense = solve_dense(problem, options, warm);
  if (succeeded(dense.status) || dense.status == SolveStatus::kProblemError ||
      !options.ipopt_fallback)
    return dense;
  SolveResult reference = solve_ipopt(problem, options, warm);
  reference.fallback = true;
  reference.dense_status = dense.status;
  reference.solve_ms += dense.solve_ms;
  reference.iterations += dense.iterations;
  return reference;
}

}  // namespace hump
