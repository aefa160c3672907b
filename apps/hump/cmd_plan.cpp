// `hump plan SCENARIO -o RESULT.json [--csv DIR] [--report DIR] [--solver ipopt|dense]`: plan a
// scenario's task and write the result (and the report with figures, docs/experiments.md).
// Exit 0 when every movement planned, 3 when some movement has no solution (the result is
// still written, with the failure), 2 for invalid input.
#include <iostream>

#include "commands.hpp"
#include "hump/io/input_error.hpp"
#include "hump/io/result_json.hpp"
#include "hump/io/scenario_file.hpp"
#include "hump/plan/planner.hpp"
#include "hump/report/report.hpp"

namespace hump::cli {

namespace {

struct PlanArgs {
  std::string scenario;
  std::string output;
  std::string csv_dir;
  std::string report_dir;
  std::string solver = "default";
  bool quiet = false;
};

int run_plan(const PlanArgs& args) {
  Problem problem = read_scenario_file(args.scenario);
  apply_solver_choice(problem.settings, *solver_choice_from_string(args.solver));
  const Plan plan = plan_task(problem);
  if (!args.output.empty()) write_result_file(args.output, problem, plan);
  if (!args.csv_dir.empty()) write_result_csv(args.csv_dir, problem, plan);
  if (!args.report_dir.empty()) write_report(args.report_dir, build_report(problem, plan));
  if (!args.quiet) {
    for (const MovementResult& m : plan.movements) {
      std::cout << m.name << " (" << to_string(m.type) << "): ";
      if (m.ok) {
        std::cout << "ok, " << m.solve_ms << " ms, duration " << m.measures_all_phases.duration
                  << " s, NJS " << m.measures.njs << ", NMU " << m.measures.nmu << "\n";
      } else {
        std::cout << "FAILED in " << m.failure_phase << " (" << m.failure_nlp
                  << "): " << m.failure_reason << "\n";
      }
    }
    std::cout << "total " << plan.solve_ms << " ms\n";
  }
  return plan.ok() ? kExitOk : kExitNoSolution;
}

}  // namespace

Command add_plan_command(CLI::App& root) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* sub = root.add_subcommand("plan", "Plan a scenario's task (docs/scenario-file.md)");
  sub->add_option("scenario", args->scenario, "Scenario file (YAML)")->required();
  sub->add_option("-o,--output", args->output, "Result file (JSON, docs/result-format.md)");
  sub->add_option("--csv", args->csv_dir, "Also write per-movement CSV files into this folder");
  sub->add_option("--report", args->report_dir,
                  "Also write a report (index.html, SVG figures, result.json, and viewer/: the 3D "
                  "viewer, linked from each movement) into this folder");
  sub->add_option("--solver", args->solver,
                  "NLP solvers: default (the scenario's settings: unless it says otherwise, dense "
                  "with the IPOPT fallback), ipopt (all IPOPT: the paper's reference), dense (all "
                  "dense, IPOPT fallback)")
      ->check(CLI::IsMember({"default", "ipopt", "dense"}));
  sub->add_flag("-q,--quiet", args->quiet, "Print nothing but errors");
  return {sub, [args] { return run_plan(*args); }};
}

}  // namespace hump::cli
