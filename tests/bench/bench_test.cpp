// The bench: statistics on a vector worked out by hand, the option checks of the library and
// the CLI, the start states of the baselines, and issue 6's smoke run with its four files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "../support/ipopt_required.hpp"
#include "../support/cli_run.hpp"
#include "hump/bench/bench.hpp"
#include "hump/io/scenario_file.hpp"

namespace hump {
namespace {

using test::CliRun;
using test::run_cli;

std::string scenario(const std::string& name) {
  return std::string(HUMP_SOURCE_DIR) + "/examples/scenarios/" + name + ".yaml";
}

std::vector<std::string> lines_of(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(BenchStats, MeanSdMedianP90OfASmallVector) {
  // {1, 2, 3, 4, 10}: mean 20/5 = 4; squared deviations 9 + 4 + 1 + 0 + 36 = 50, SD √(50/4);
  // median the 3rd value; p90 at position 4·0.9 = 3.6: 4 + 0.6·(10 − 4) = 7.6.
  const Stats s = compute_stats({10, 2, 4, 1, 3});
  EXPECT_EQ(s.n, 5);
  EXPECT_DOUBLE_EQ(s.mean, 4.0);
  EXPECT_DOUBLE_EQ(s.sd, std::sqrt(12.5));
  EXPECT_DOUBLE_EQ(s.median, 3.0);
  EXPECT_DOUBLE_EQ(s.p90, 7.6);
  // An even count: the median halfway between the middle two; p90 at 2.7 → 3 + 0.7·1.
  const Stats e = compute_stats({4, 3, 2, 1});
  EXPECT_DOUBLE_EQ(e.median, 2.5);
  EXPECT_DOUBLE_EQ(e.p90, 3.7);
}

TEST(BenchStats, NaNsAreLeftOutAndSmallSetsAreUndefinedWhereTheyMustBe) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Stats s = compute_stats({nan, 7.0, nan});
  EXPECT_EQ(s.n, 1);
  EXPECT_DOUBLE_EQ(s.mean, 7.0);
  EXPECT_TRUE(std::isnan(s.sd));
  EXPECT_DOUBLE_EQ(s.median, 7.0);
  EXPECT_DOUBLE_EQ(s.p90, 7.0);
  const Stats none = compute_stats({});
  EXPECT_EQ(none.n, 0);
  EXPECT_TRUE(std::isnan(none.mean));
  EXPECT_TRUE(std::isnan(none.median));
}

TEST(BenchOptions, EachBadOptionIsNamedWithWhatWasFound) {
  const Problem problem = read_scenario_file(scenario("move_free"));
  EXPECT_FALSE(find_bench_option_error(problem, BenchOptions{}));
  auto error = [&](auto change) {
    BenchOptions o;
    change(o);
    return find_bench_option_error(problem, o);
  };
  const auto foo = error([](BenchOptions& o) { o.planners = {"hump", "foo"}; });
  ASSERT_TRUE(foo);
  EXPECT_EQ(foo->option, "planners");
  EXPECT_NE(foo->message.find("\"foo\""), std::string::npos) << foo->message;
  EXPECT_NE(foo->message.find("rrtconnect"), std::string::npos) << foo->message;
  EXPECT_EQ(error([](BenchOptions& o) { o.planners = {"prm", "prm"}; })->option, "planners");
  EXPECT_EQ(error([](BenchOptions& o) { o.planners.clear(); })->option, "planners");
  EXPECT_EQ(error([](BenchOptions& o) { o.trials = 0; })->option, "trials");
  EXPECT_EQ(error([](BenchOptions& o) { o.time_limit = 0.0; })->option, "time_limit");
  EXPECT_EQ(error([](BenchOptions& o) { o.time_limit = std::nan(""); })->option, "time_limit");
  EXPECT_EQ(error([](BenchOptions& o) { o.seed = 0; })->option, "seed");
  EXPECT_EQ(error([](BenchOptions& o) { o.seed = 0xffffffffu; })->option, "seed");  // + 99
  EXPECT_EQ(error([](BenchOptions& o) { o.movements = {1}; })->option, "movements");
  EXPECT_EQ(error([](BenchOptions& o) { o.movements = {0, 0}; })->option, "movements");
  EXPECT_THROW(run_bench(problem, [] {
                 BenchOptions o;
                 o.trials = -1;
                 return o;
               }()),
               std::invalid_argument);
}

TEST(BenchCli, BadOptionsAndFilesExitWith2AndSayWhy) {
  const std::string free = scenario("move_free");
  const CliRun foo = run_cli("bench " + free + " --planners hump,foo --trials 1");
  EXPECT_EQ(foo.exit_code, 2) << foo.out;
  EXPECT_NE(foo.out.find("--planners"), std::string::npos) << foo.out;
  EXPECT_NE(foo.out.find("\"foo\""), std::string::npos) << foo.out;
  EXPECT_NE(foo.out.find("hump, hump-ipopt, hump-dense, rrt, rrtconnect, rrtstar, prm, prmstar"),
            std::string::npos)
      << foo.out;
  for (const std::string& bad : {std::string("--trials 0"), std::string("--time-limit 0"),
                                 std::string("--time-limit -1"), std::string("--seed 0"),
                                 std::string("--movements 3"), std::string("--movements x"),
                                 std::string("--validity fcl")}) {
    const CliRun r = run_cli("bench " + free + " " + bad);
    EXPECT_EQ(r.exit_code, 2) << bad << "\n" << r.out;
    EXPECT_NE(r.out.find(bad.substr(0, bad.find(' '))), std::string::npos) << r.out;
  }
  const CliRun missing = run_cli("bench " + scenario("no_such_scenario") + " --trials 1");
  EXPECT_EQ(missing.exit_code, 2) << missing.out;
}

TEST(BenchLibrary, BaselinesOfALaterMovementStartFromHumpsPlanEvenWhenHumpIsNotBenched) {
  const Problem problem = read_scenario_file(scenario("pick_place_move"));
  ASSERT_GE(problem.task.size(), 2u);
  BenchOptions o;
  o.trials = 1;
  o.planners = {"rrtconnect"};
  o.time_limit = 1.0;
  o.movements = {1};
  std::vector<std::string> progress;
  const BenchResult r =
      run_bench(problem, o, [&](const BenchCell& c) { progress.push_back(c.planner); });
  EXPECT_TRUE(r.hump_for_starts_only);
  ASSERT_EQ(r.runs.size(), 1u);
  EXPECT_EQ(r.runs[0].movement, 1);
  EXPECT_EQ(r.runs[0].seed, 1u);
  EXPECT_EQ(r.runs[0].ok, r.runs[0].failure.empty()) << r.runs[0].failure;
  ASSERT_EQ(r.cells.size(), 1u);
  EXPECT_EQ(r.cells[0].trials, 1);
  EXPECT_TRUE(std::isnan(r.cells[0].ratio_median_ms));  // no hump to compare with
  EXPECT_EQ(progress, std::vector<std::string>{"rrtconnect"});

  // Only the first movement: it starts at the scenario's start, no hump plan needed.
  o.movements = {0};
  EXPECT_FALSE(run_bench(problem, o).hump_for_starts_only);
}

// hump-ipopt and hump-dense are benched beside hump (which backend answers is checked by
// CliPlan.SolverOptionSetsTheBackendOfEveryNlp), and their ratios are to "hump", the reference,
// even when it is listed after them.
TEST(BenchLibrary, HumpSolverVariantsPlanWithTheirBackendAndCompareToHump) {
  HUMP_SKIP_WITHOUT_IPOPT();
  const Problem problem = read_scenario_file(scenario("move_free"));
  BenchOptions o;
  o.trials = 1;
  o.planners = {"hump-ipopt", "hump-dense", "hump"};
  const BenchResult r = run_bench(problem, o);
  ASSERT_EQ(r.cells.size(), 3u);
  for (const BenchCell& c : r.cells) EXPECT_EQ(c.successes, 1) << c.planner << ": " << c.first_failure;
  EXPECT_FALSE(r.hump_for_starts_only);
  EXPECT_DOUBLE_EQ(r.cells[2].ratio_median_ms, 1.0);
  EXPECT_NEAR(r.cells[0].ratio_median_ms, r.cells[0].solve_ms.median / r.cells[2].solve_ms.median,
              1e-12);
  // The same target posture either way: the durations agree to the timing law's resolution.
  EXPECT_NEAR(r.cells[0].duration.mean, r.cells[2].duration.mean, 0.05);
  const std::vector<std::string> names = bench_planner_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "hump-ipopt"), names.end());
}

TEST(BenchLibrary, FailuresAreDataAndMovementsAfterAFailedOneAreNotRun) {
  // The place is out of reach; a move after it has no start for anyone.
  Problem problem = read_scenario_file(std::string(HUMP_SOURCE_DIR) +
                                       "/tests/data/infeasible/target_out_of_reach.yaml");
  MovementSpec home;
  home.name = "home_again";
  home.posture = problem.start_posture;
  problem.task.push_back(home);
  BenchOptions o;
  o.trials = 1;
  o.planners = {"hump", "prm"};
  o.time_limit = 1.0;
  o.movements = {1, 2};
  const BenchResult r = run_bench(problem, o);
  ASSERT_EQ(r.runs.size(), 4u);  // movement 1: hump, prm; movement 2: hump, prm
  const BenchRun &hump_place = r.runs[0], &hump_home = r.runs[2], &prm_home = r.runs[3];
  EXPECT_FALSE(hump_place.ok);
  EXPECT_NE(hump_place.failure.find("unreachable"), std::string::npos) << hump_place.failure;
  EXPECT_GE(hump_place.solve_ms, 0.0);  // a failed movement counts with its time
  EXPECT_FALSE(r.runs[1].ok);
  EXPECT_FALSE(r.runs[1].failure.empty());
  EXPECT_EQ(hump_home.failure.rfind("not planned", 0), 0u) << hump_home.failure;
  EXPECT_EQ(prm_home.failure.rfind("no start", 0), 0u) << prm_home.failure;
  EXPECT_TRUE(std::isnan(prm_home.solve_ms));
  ASSERT_EQ(r.cells.size(), 4u);
  EXPECT_EQ(r.cells[0].solve_ms.n, 1);
  EXPECT_EQ(r.cells[3].solve_ms.n, 0);
  EXPECT_EQ(r.cells[3].successes, 0);
  EXPECT_TRUE(std::isnan(r.cells[1].ratio_median_ms));  // hump never succeeded there
  EXPECT_TRUE(r.start_missing[0].empty());
  EXPECT_FALSE(r.start_missing[1].empty());
  // The writers take undefined values: "—" in Markdown, null in JSON.
  EXPECT_NE(bench_markdown(r).find("Baselines not run: no start"), std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(bench_json(r));
  EXPECT_TRUE(j["cells"][3]["solve_ms"]["median"].is_null());
  EXPECT_FALSE(j["movements"][1]["start_missing"].is_null());
}

// Issue 6's smoke test: `hump bench move_free --trials 2 --planners hump,rrtconnect`.
TEST(BenchCli, SmokeRunWritesFourConsistentFiles) {
  const auto dir = std::filesystem::temp_directory_path() / "hump_bench_test_smoke";
  std::filesystem::remove_all(dir);
  const int trials = 2;
  const CliRun r = run_cli("bench " + scenario("move_free") + " --trials 2 --planners " +
                           "hump,rrtconnect --time-limit 2 --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  // One progress line per movement × planner.
  EXPECT_NE(r.out.find("reach / hump: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("reach / rrtconnect: "), std::string::npos) << r.out;
  for (const char* f : {"bench.md", "bench.json", "bench.csv", "runs.jsonl"})
    ASSERT_TRUE(std::filesystem::exists(dir / f)) << f;

  std::ifstream in(dir / "bench.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["schema"], "hump.bench/2");
  EXPECT_FALSE(j["machine"]["cpu_model"].get<std::string>().empty());
  EXPECT_GE(j["machine"]["logical_cores"].get<int>(), 1);
  EXPECT_FALSE(j["machine"]["ompl_version"].get<std::string>().empty());
  EXPECT_NE(j["command_line"].get<std::string>().find("--trials 2"), std::string::npos);
  EXPECT_EQ(j["options"]["validity"], "planner");  // the default, for timing
  const int movements = static_cast<int>(j["movements"].size());
  ASSERT_EQ(movements, 1);  // move_free: one move
  ASSERT_EQ(static_cast<int>(j["cells"].size()), 2 * movements);
  for (const auto& c : j["cells"]) {
    EXPECT_EQ(c["trials"], trials);
    EXPECT_LE(c["successes"].get<int>(), trials);
    EXPECT_LE(c["clean"].get<int>(), c["successes"].get<int>());
    const auto& t = c["solve_ms"];
    if (!t["median"].is_null()) {
      EXPECT_LE(t["median"].get<double>(), t["p90"].get<double>());
    }
    if (c["successes"].get<int>() > 0) {
      EXPECT_GT(c["hand_path"]["mean"].get<double>(), 0.0);
    }
  }
  // hump plans and verifies the free move every time; its ratio to itself is 1.
  EXPECT_EQ(j["cells"][0]["planner"], "hump");
  EXPECT_EQ(j["cells"][0]["successes"], trials);
  EXPECT_EQ(j["cells"][0]["clean"], trials);
  EXPECT_DOUBLE_EQ(j["cells"][0]["ratio_to_hump"]["median_ms"].get<double>(), 1.0);

  const std::vector<std::string> runs = lines_of(dir / "runs.jsonl");
  ASSERT_EQ(static_cast<int>(runs.size()), trials * 2 * movements);
  int baseline_seed_sum = 0;
  for (const std::string& line : runs) {
    const nlohmann::json run = nlohmann::json::parse(line);
    EXPECT_TRUE(run.contains("solve_ms")) << line;
    EXPECT_EQ(run["status"] == "ok", run["failure"].is_null()) << line;
    EXPECT_TRUE(run["status"] == "ok" || run["status"] == "failed") << line;
    if (run["planner"] == "rrtconnect") baseline_seed_sum += run["seed"].get<int>();
  }
  EXPECT_EQ(baseline_seed_sum, 1 + 2);  // seeds seed + t for t = 0, 1

  const std::vector<std::string> csv = lines_of(dir / "bench.csv");
  ASSERT_EQ(static_cast<int>(csv.size()), 1 + 2 * movements);
  EXPECT_EQ(csv[0].rfind("movement,movement_name,planner,trials,successes,clean,", 0), 0u);
  EXPECT_EQ(csv[1].rfind("0,reach,hump,2,", 0), 0u) << csv[1];

  std::stringstream md;
  md << std::ifstream(dir / "bench.md").rdbuf();
  EXPECT_NE(md.str().find("| planner | success |"), std::string::npos);
  EXPECT_NE(md.str().find("| hump | 2/2 |"), std::string::npos) << md.str();
  EXPECT_NE(md.str().find("| rrtconnect | "), std::string::npos) << md.str();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hump
