// `hump experiments --out DIR [--only NAME]...`: reruns the paper's experiments (the scenario
// files of examples/, report/paper_results.hpp), writes one report folder per experiment and
// DIR/index.html linking them, with our numbers beside the paper's (docs/experiments.md).
// Exit 0 when every experiment that should plan did (the avoidance-off configurations of the
// obstacle study may fail: that is their outcome), 3 otherwise, 2 for invalid input.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "hump/io/atomic_file.hpp"
#include "hump/io/data_paths.hpp"
#include "hump/io/input_error.hpp"
#include "hump/io/scenario_file.hpp"
#include "hump/plan/planner.hpp"
#include "hump/report/report.hpp"

namespace hump::cli {

namespace {

struct ExperimentsArgs {
  std::string out;
  std::vector<std::string> only;
  std::string examples;  ///< empty: examples/ of the data folder (io/data_paths.hpp)
  bool no_wall_clock = false;
  bool quiet = false;
};

bool selected(const PaperExperiment& e, const std::vector<std::string>& only) {
  if (only.empty()) return true;
  for (const std::string& n : only)
    if (n == e.name || n == e.group) return true;
  return false;
}

int run_experiments(const ExperimentsArgs& args) {
  namespace fs = std::filesystem;
  // Never overwrite an index page that is not ours.
  const fs::path index = fs::path(args.out) / "index.html";
  if (fs::exists(index)) {
    std::ifstream in(index);
    std::string head(4096, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    if (head.find("content=\"hump experiments\"") == std::string::npos) {
      std::cerr << "error: not replacing " << index.string()
                << ": it was not written by hump experiments; name a new or empty folder\n";
      return kExitFailure;
    }
  }
  const fs::path examples = args.examples.empty() ? data_path("examples") : args.examples;
  std::vector<ExperimentSummary> rows;
  bool all_expected = true;
  for (const PaperExperiment& e : paper_experiments()) {
    if (!selected(e, args.only)) continue;
    const std::string scenario = (examples / e.scenario).string();
    const Problem problem = read_scenario_file(scenario);
    const Plan plan = plan_task(problem);
    ReportOptions options;
    options.paper = &e;
    options.wall_clock = !args.no_wall_clock;
    const Report report = build_report(problem, plan, options);
    write_report((fs::path(args.out) / e.name).string(), report);
    rows.push_back(summarize(e, e.name, plan, report));
    if (e.expect_plan && !plan.ok()) all_expected = false;
    if (!args.quiet) {
      std::cout << e.name << ": " << (plan.ok() ? "planned" : "not planned");
      for (const MovementResult& m : plan.movements)
        if (!m.ok()) std::cout << " (" << m.name << " failed in " << m.failure_phase << ")";
      std::cout << ", " << static_cast<long>(plan.solve_ms) << " ms\n" << std::flush;
    }
    // Why a movement has no solution is a failure reason: stderr, as hump plan.
    for (const MovementResult& m : plan.movements)
      if (!m.ok())
        std::cerr << "error: " << e.name << ": " << m.name << ": no solution in " << failure_text(m)
                  << "\n";
  }
  // The comparison with the sampling-based planners, when the repository's page is there (a
  // source checkout): its figure is copied next to the index, which names the page without
  // linking it, so that the folder links only inside itself and can be copied.
  std::optional<BenchmarksSection> benchmarks;
  const fs::path docs = examples / ".." / "docs";
  const fs::path figure = docs / "figures" / "bench_solve_times.svg";
  if (fs::exists(docs / "benchmarks.md") && fs::exists(figure)) {
    std::error_code ec;
    fs::copy_file(figure, fs::path(args.out) / figure.filename(),
                  fs::copy_options::overwrite_existing, ec);
    if (!ec) benchmarks = BenchmarksSection{figure.filename().string()};
  }
  write_file_atomically(index.string(),
                        experiments_index_html(rows, !args.no_wall_clock, benchmarks));
  if (!args.quiet) std::cout << "wrote " << index.string() << "\n";
  return all_expected ? kExitOk : kExitNoSolution;
}

}  // namespace

Command add_experiments_command(CLI::App& root) {
  auto args = std::make_shared<ExperimentsArgs>();
  CLI::App* sub = root.add_subcommand(
      "experiments", "Rerun the paper's experiments and write their reports (docs/experiments.md)");
  sub->add_option("--out", args->out,
                  "Folder for the index page and one report folder per experiment")
      ->required();
  std::vector<std::string> names{"results", "obstacle_study"};
  for (const PaperExperiment& e : paper_experiments()) names.push_back(e.name);
  sub->add_option("--only", args->only,
                  "Run only this experiment (e.g. toy_vehicle, T2O4TY) or group (results, "
                  "obstacle_study); repeatable")
      ->check(CLI::IsMember(names));
  sub->add_option("--examples", args->examples,
                  "The examples folder with scenarios/ and scenes/ (default: examples/ of the "
                  "data folder, HUMP_DATA_DIR or found from the executable)")
      ->check(CLI::ExistingDirectory);
  sub->add_flag("--no-wall-clock", args->no_wall_clock,
                "Leave solve times and the machine out (reproducible pages)");
  sub->add_flag("-q,--quiet", args->quiet, "Print nothing but errors");
  return {sub, [args] { return run_experiments(*args); }};
}

}  // namespace hump::cli
