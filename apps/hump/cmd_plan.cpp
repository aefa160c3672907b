// `hump plan SCENARIO -o RESULT.json [--csv DIR] [--rate HZ] [--trajectory FILE] [--report DIR]
// [--solver ipopt|dense] [--deadline-ms MS]`: plan a scenario's task and write the result (and the CSV files, the
// executable joint trajectory, the report with figures, docs/experiments.md).
// `hump plan S1 S2 … [-j N] [-o DIR]`: many scenarios on N threads (plan_tasks), DIR/<stem>.json
// each, the summaries in the order given.
// Exit 0 when every movement planned, 3 when some movement has no solution or the deadline
// passed (the result is still written, with the failure), 2 for invalid input. The summary goes
// to stdout, the reason of a failure to stderr.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <optional>
#include <set>

#include "commands.hpp"
#include "human_format.hpp"
#include "hump/io/input_error.hpp"
#include "hump/io/result_json.hpp"
#include "hump/io/trajectory_export.hpp"
#include "hump/io/scenario_file.hpp"
#include "hump/plan/batch.hpp"
#include "hump/plan/planner.hpp"
#include "hump/report/report.hpp"
#include "hump/solve/backends.hpp"

namespace hump::cli {

namespace {

struct PlanArgs {
  std::vector<std::string> scenarios;
  int threads = 1;
  std::string output;
  std::string csv_dir;
  std::string report_dir;
  std::string trajectory;
  double rate = 0.0;
  const CLI::Option* rate_option = nullptr;  // given when count() > 0
  std::optional<double> rate_hz() const {
    return rate_option && rate_option->count() > 0 ? std::optional<double>(rate) : std::nullopt;
  }
  std::string solver = "default";
  double deadline_ms = 0.0;
  const CLI::Option* deadline_option = nullptr;
  bool quiet = false;
};

PlanOptions plan_options(const PlanArgs& args) {
  PlanOptions o;
  if (!args.deadline_option || args.deadline_option->count() == 0) return o;
  if (!(std::isfinite(args.deadline_ms) && args.deadline_ms > 0.0)) {
    std::ostringstream found;
    found << args.deadline_ms;
    throw InputError("--deadline-ms", 0, 0, "",
                     "found " + found.str() + ", expected a time in ms > 0");
  }
  o.deadline_ms = args.deadline_ms;
  return o;
}

int run_plan(const PlanArgs& args) {
  // Options first: a bad one must not cost a plan, nor leave files behind.
  const std::optional<double> rate_hz = args.rate_hz();
  if (rate_hz) check_export_rate(*rate_hz);
  if (rate_hz && args.csv_dir.empty() && args.trajectory.empty())
    throw InputError("--rate", 0, 0, "",
                     "has nothing to sample, expected --csv DIR or --trajectory FILE with it");
  if (!args.trajectory.empty()) check_trajectory_path(args.trajectory);
  if (args.solver == "ipopt" && !ipopt_available())
    throw InputError("--solver", 0, 0, "",
                     "found ipopt, expected default or dense: this hump was built without IPOPT "
                     "(HUMP_WITH_IPOPT=OFF)");
  const PlanOptions options = plan_options(args);
  Problem problem = read_scenario_file(args.scenarios.front());
  apply_solver_choice(problem.settings, *solver_choice_from_string(args.solver));
  const Plan plan = plan_task(problem, options);
  if (!args.output.empty()) write_result_file(args.output, problem, plan);
  if (!args.csv_dir.empty())
    write_result_csv(args.csv_dir, problem, plan, CsvOptions{.rate_hz = rate_hz});
  if (!args.trajectory.empty())
    write_trajectory_file(args.trajectory, problem.robot, plan,
                          rate_hz.value_or(kDefaultTrajectoryRate));
  if (!args.report_dir.empty()) write_report(args.report_dir, build_report(problem, plan));
  for (const MovementResult& m : plan.movements) {
    const std::string where = failure_where(m);
    if (!args.quiet) {
      std::cout << m.name << " (" << to_string(m.type) << "): ";
      if (m.ok())
        std::cout << "ok, " << ms_text(m.solve_ms) << ", duration "
                  << seconds_text(m.measures_all_phases.duration) << ", NJS "
                  << measure_text(m.measures.njs) << ", NMU " << m.measures.nmu << "\n";
      else if (m.deadline_passed())
        std::cout << "DEADLINE\n";
      else
        std::cout << "FAILED in " << where << "\n";
    }
    // The reason is an error message: stderr, also with --quiet.
    if (m.deadline_passed()) {
      std::cout.flush();
      std::cerr << "error: " << m.name << ": " << m.failure_reason << "\n";
    } else if (!m.ok()) {
      std::cout.flush();
      std::cerr << "error: " << m.name << ": no solution in " << where << ": "
                << m.failure_reason << "\n";
    }
  }
  if (!args.quiet) std::cout << "total " << ms_text(plan.solve_ms) << "\n";
  return plan.ok() ? kExitOk : kExitNoSolution;
}

// Several scenarios: every file read (and every option checked) before the first plan, the
// plans on args.threads threads, then the results and summaries in the order given.
int run_plan_batch(const PlanArgs& args) {
  for (const auto& [given, flag] : {std::pair{&args.csv_dir, "--csv"},
                                    std::pair{&args.trajectory, "--trajectory"},
                                    std::pair{&args.report_dir, "--report"}})
    if (!given->empty())
      throw InputError(flag, 0, 0, "", "is for one scenario, expected one scenario with it");
  if (args.rate_hz()) throw InputError("--rate", 0, 0, "", "is for one scenario, expected one scenario with it");
  if (args.deadline_option && args.deadline_option->count() > 0)
    throw InputError("--deadline-ms", 0, 0, "", "is for one scenario, expected one scenario with it");
  if (args.solver == "ipopt" && !ipopt_available())
    throw InputError("--solver", 0, 0, "",
                     "found ipopt, expected default or dense: this hump was built without IPOPT "
                     "(HUMP_WITH_IPOPT=OFF)");
  std::vector<Problem> problems;
  std::vector<std::string> outputs;
  std::set<std::string> stems;
  for (const std::string& file : args.scenarios) {
    problems.push_back(read_scenario_file(file));
    apply_solver_choice(problems.back().settings, *solver_choice_from_string(args.solver));
    const std::string stem = std::filesystem::path(file).stem().string();
    if (!args.output.empty() && !stems.insert(stem).second)
      throw InputError(file, 0, 0, "",
                       "has the stem \"" + stem + "\" of an earlier scenario, expected distinct "
                       "file names for the results in " + args.output);
    outputs.push_back((std::filesystem::path(args.output) / (stem + ".json")).string());
  }
  const std::vector<Plan> plans = plan_tasks(problems, args.threads);
  if (!args.output.empty()) std::filesystem::create_directories(args.output);
  bool all_ok = true;
  for (size_t i = 0; i < plans.size(); ++i) {
    const Plan& plan = plans[i];
    if (!args.output.empty()) write_result_file(outputs[i], problems[i], plan);
    all_ok = all_ok && plan.ok();
    int planned = 0;
    for (const MovementResult& m : plan.movements) planned += m.ok() ? 1 : 0;
    if (!args.quiet)
      std::cout << args.scenarios[i] << ": " << planned << " of " << problems[i].task.size()
                << " movement(s) planned, " << ms_text(plan.solve_ms) << "\n";
    for (const MovementResult& m : plan.movements)
      if (!m.ok()) {
        std::cout.flush();
        std::cerr << "error: " << args.scenarios[i] << ": " << m.name << ": no solution in "
                  << failure_text(m) << "\n";
      }
  }
  return all_ok ? kExitOk : kExitNoSolution;
}

}  // namespace

Command add_plan_command(CLI::App& root) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* sub = root.add_subcommand("plan", "Plan a scenario's task (docs/scenario-file.md)");
  sub->add_option("scenario", args->scenarios,
                  "Scenario file(s) (YAML); several are planned as a batch (-j)")
      ->required();
  sub->add_option("-o,--output", args->output,
                  "Result file (JSON, docs/result-format.md); with several scenarios a folder "
                  "for <stem>.json each");
  sub->add_option("-j,--jobs", args->threads,
                  "Threads for several scenarios, each planned by one thread (≥ 1)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_option("--csv", args->csv_dir, "Also write per-movement CSV files into this folder");
  args->rate_option = sub->add_option("--rate", args->rate,
                  "Sample the CSV files and the trajectory file (with --csv or --trajectory) "
                  "from the closed forms at this rate (Hz, in (0, 10000]); without it the CSV "
                  "files hold the planner's samples and the trajectory file is at 100 Hz");
  sub->add_option("--trajectory", args->trajectory,
                  "Also write the movements that planned as one joint trajectory (ROS "
                  "JointTrajectory fields), YAML or JSON by the extension (.yaml, .yml, .json)");
  sub->add_option("--report", args->report_dir,
                  "Also write a report (index.html, SVG figures, result.json, and viewer/: the 3D "
                  "viewer, linked from each movement) into this folder");
  sub->add_option("--solver", args->solver,
                  "NLP solvers: default (the scenario's settings: unless it says otherwise, dense "
                  "with the IPOPT fallback), ipopt (all IPOPT: the paper's reference), dense (all "
                  "dense, IPOPT fallback)")
      ->check(CLI::IsMember({"default", "ipopt", "dense"}));
  args->deadline_option = sub->add_option("--deadline-ms", args->deadline_ms,
                  "Bound the wall time of the whole plan (ms, > 0). Without it nothing depends on "
                  "the clock (every solve stops on its iteration count). When it passes, the "
                  "movement under way fails with status \"deadline\" and no phases, the task "
                  "stops there, and hump exits 3 (docs/planner.md, \"Deadline\")");
  sub->add_flag("-q,--quiet", args->quiet,
                "Print nothing but errors (on stderr, with the reason of a failed movement)");
  return {sub, [args] { return args->scenarios.size() > 1 ? run_plan_batch(*args) : run_plan(*args); }};
}

}  // namespace hump::cli
