// solve_ipopt on small NLPs: what one target/bounce-posture-sized solve costs, and how much
// of it is IPOPT's per-iteration overhead rather than our evaluations (docs/solver.md).
#include <benchmark/benchmark.h>

#include <stdexcept>

#include "hump/solve/solver.hpp"
#include "test_problems.hpp"

namespace {

// Solves `problem` once per benchmark iteration and reports, per solve, the wall time that
// solve_ipopt measured around IPOPT's optimisation, IPOPT's iteration count, and their ratio.
void run_solves(benchmark::State& state, hump::NlpProblem& problem,
                const hump::SolverOptions& options) {
  double total_ms = 0.0;
  double total_iterations = 0.0;
  for (auto _ : state) {
    const hump::SolveResult r = hump::solve_ipopt(problem, options);
    if (!r) {
      state.SkipWithError(r.message.c_str());
      return;
    }
    total_ms += r.solve_ms;
    total_iterations += r.iterations;
    benchmark::DoNotOptimize(r.objective);
  }
  using benchmark::Counter;
  state.counters["solve_ms"] = Counter(total_ms, Counter::kAvgIterations);
  state.counters["iterations"] = Counter(total_iterations, Counter::kAvgIterations);
  state.counters["ms_per_iter"] = total_iterations > 0 ? total_ms / total_iterations : 0.0;
}

void BM_Hs71LimitedMemory(benchmark::State& state) {
  hump::test::Hs71 problem;
  run_solves(state, problem, hump::SolverOptions{});
}
BENCHMARK(BM_Hs71LimitedMemory)->Unit(benchmark::kMillisecond);

void BM_Hs71ExactHessian(benchmark::State& state) {
  hump::test::Hs71 problem;
  hump::SolverOptions options;
  options.hessian = hump::HessianMode::kExact;
  run_solves(state, problem, options);
}
BENCHMARK(BM_Hs71ExactHessian)->Unit(benchmark::kMillisecond);

// 7 variables (one arm) and m linear inequalities, L-BFGS as the planner uses it.
void BM_HalfSpaces7(benchmark::State& state) {
  hump::test::HalfSpaces problem(static_cast<int>(state.range(0)));
  run_solves(state, problem, hump::SolverOptions{});
}
BENCHMARK(BM_HalfSpaces7)->Arg(24)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace
