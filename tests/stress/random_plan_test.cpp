// Random stress (issue 5): seeded random scenarios (hump/gen/random_scenario.hpp) on both
// arms, planned; every movement the planner calls ok must pass `hump verify` (FCL on the true
// shapes, limits, jumps, final poses: hump/verify/verify.hpp); every failure names its phase
// and reason; nothing throws; no output number is NaN or infinite; every plan ends within a
// wall-time bound. Prints the success rate, the failure reasons and the time distribution
// (docs/random-scenarios.md).
//   HUMP_PROPERTY_CASES (default 100) scenarios, HUMP_PROPERTY_SEED (default 7),
//   HUMP_STRESS_MOVEMENTS (default 3, the whole pick → place → home task; 1 plans the pick only),
//   HUMP_STRESS_DUMP=DIR writes the scenario file of every case that fails a check, or whose
//   plan fails, to DIR/case_<i>.yaml (robot path absolute): a reproducer for `hump plan`.
//   HUMP_STRESS_STOP=FILE: when FILE exists before a case, the run ends there and the summary
//   covers the cases done (the same as a run of that many cases): a long run cut to the time
//   there is, without losing it.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "../support/property_env.hpp"
#include "hump/gen/random_scenario.hpp"
#include "hump/io/atomic_file.hpp"
#include "hump/io/result_json.hpp"
#include "hump/plan/planner.hpp"
#include "hump/verify/verify.hpp"

namespace hump {
namespace {

// Per plan, in CPU time of this process: wall time on the shared 2-core machine ran 3× the
// CPU time when other builds ran beside it (an 89 s wall plan), which says nothing of a hang.
constexpr double kPlanBoundMs = 60000.0;

double cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

// The one place where an independent check judges a planned movement: the violations that
// `hump verify` finds in movement `index` (empty when clean).
std::vector<std::string> independent_violations(const VerifyReport& report, std::size_t index) {
  std::vector<std::string> out;
  const MovementReport& m = report.movements.at(index);
  if (m.clean()) return out;
  const std::string prefix = m.name + " /";
  for (const std::string& v : report.violations())
    if (v.starts_with(prefix)) out.push_back(v);
  if (out.empty()) out.push_back(m.name + ": not clean");
  return out;
}

// Paths of null values in the result document where a number belongs. Null is the writer's
// spelling of NaN and infinity; it is legitimate only where docs/result-format.md says a
// value may not apply: `failure` of a movement that succeeded, `bounce` of a direct phase,
// `via` of a phase that is not a via movement, `strategy` of a failed movement,
// `tilt` of a movement that keeps nothing upright, and the timing and measures of a movement without phases.
void find_nulls(const nlohmann::json& j, const std::string& path, bool movement_without_phases,
                std::vector<std::string>& out) {
  if (j.is_null()) {
    out.push_back(path);
    return;
  }
  if (j.is_number_float() && !std::isfinite(j.get<double>())) out.push_back(path);
  if (j.is_array())
    for (std::size_t i = 0; i < j.size(); ++i)
      find_nulls(j[i], path + "[" + std::to_string(i) + "]", movement_without_phases, out);
  if (!j.is_object()) return;
  for (const auto& [key, value] : j.items()) {
    if (value.is_null() && (key == "failure" || key == "bounce" || key == "tilt" || key == "via" ||
                              key == "strategy")) continue;
    if (value.is_null() && movement_without_phases &&
        (key == "start_time" || key == "duration" || key == "measures" ||
         key == "measures_all_phases"))
      continue;
    find_nulls(value, path + "." + key, movement_without_phases, out);
  }
}

std::vector<std::string> non_finite_outputs(const Problem& problem, const Plan& plan) {
  const nlohmann::json doc = nlohmann::json::parse(result_to_json(problem, plan));
  std::vector<std::string> out;
  const nlohmann::json& movements = doc.at("movements");
  for (std::size_t i = 0; i < movements.size(); ++i) {
    const bool no_phases = movements[i].at("phases").empty();
    find_nulls(movements[i], "movements[" + std::to_string(i) + "]", no_phases, out);
  }
  return out;
}

// "transport / target posture: target unreachable" — the failure's kind, without its numbers.
std::string failure_kind(const MovementResult& m) {
  std::string reason = m.failure_reason.substr(0, m.failure_reason.find(':'));
  if (reason.size() > 60) reason = reason.substr(0, 60) + "…";
  return m.name + " " + m.failure_phase + " / " + (m.failure_nlp().empty() ? "-" : m.failure_nlp()) +
         ": " + reason;
}

// Failed assertions of the running test so far.
int failure_count() {
  const ::testing::TestResult* r =
      ::testing::UnitTest::GetInstance()->current_test_info()->result();
  int n = 0;
  for (int k = 0; k < r->total_part_count(); ++k) n += r->GetTestPartResult(k).failed() ? 1 : 0;
  return n;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto k = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size())) - 1);
  return v[std::min(k, v.size() - 1)];
}

TEST(RandomStress, EveryPlannedMovementVerifiesAndEveryFailureIsExplained) {
  const int cases = test::property_cases(100);
  const unsigned seed = test::property_seed(7);
  const int movements = static_cast<int>(test::property_env("HUMP_STRESS_MOVEMENTS", 3));
  RandomScenarioOptions options;
  options.robot_file = std::string(HUMP_SOURCE_DIR) + "/robots/aros.yaml";

  std::map<std::string, int> ok_by_movement, failures;
  std::vector<double> plan_ms, verify_ms, generate_ms;
  int scenarios_ok = 0, draws = 0;
  const char* stop_file = std::getenv("HUMP_STRESS_STOP");
  int done = 0;
  for (int i = 0; i < cases; ++i, ++done) {
    if (stop_file && *stop_file && std::filesystem::exists(stop_file)) {
      std::cout << "[ stress ] stopped by " << stop_file << " after " << i << " of " << cases
                << " scenarios\n";
      break;
    }
    options.arm = i % 2 == 0 ? ArmSide::kRight : ArmSide::kLeft;
    const std::uint64_t s = scenario_seed(seed, static_cast<std::uint64_t>(i));
    const std::string label = "case " + std::to_string(i) + " (seed " + std::to_string(s) +
                              (i % 2 == 0 ? ", right arm)" : ", left arm)");
    const int failures_before = failure_count();
    try {
      RandomScenario scenario = make_random_scenario(s, options);
      generate_ms.push_back(scenario.generate_ms);
      draws += scenario.attempts;
      Problem& problem = scenario.problem;
      problem.task.resize(std::min<std::size_t>(problem.task.size(), movements));

      const auto t0 = std::chrono::steady_clock::now();
      const double cpu0 = cpu_ms();
      const Plan plan = plan_task(problem);
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      const double cpu = cpu_ms() - cpu0;
      plan_ms.push_back(ms);
      EXPECT_LT(cpu, kPlanBoundMs) << label << ": the plan took " << cpu << " ms of CPU (" << ms
                                   << " ms wall)";

      for (const std::string& path : non_finite_outputs(problem, plan))
        ADD_FAILURE() << label << ": NaN or infinity at " << path;

      const VerifyReport report = verify_plan(problem, plan);
      verify_ms.push_back(report.verify_ms);
      for (std::size_t k = 0; k < plan.movements.size(); ++k) {
        const MovementResult& m = plan.movements[k];
        if (m.ok()) {
          ++ok_by_movement[m.name];
          for (const std::string& v : independent_violations(report, k))
            ADD_FAILURE() << label << ": planned ok but " << v;
          continue;
        }
        ++failures[failure_kind(m)];
        EXPECT_FALSE(m.failure_phase.empty()) << label << ": " << m.name;
        EXPECT_FALSE(m.failure_reason.empty()) << label << ": " << m.name;
        std::cout << label << ": " << m.name << " failed in " << m.failure_phase << " ("
                  << m.failure_nlp() << "): " << m.failure_reason.substr(0, 300) << "\n";
      }
      if (plan.ok() && static_cast<int>(plan.movements.size()) == movements) ++scenarios_ok;
      if (const char* dump = std::getenv("HUMP_STRESS_DUMP");
          dump && (!plan.ok() || failure_count() > failures_before))
        write_file_atomically(std::string(dump) + "/case_" + std::to_string(i) + ".yaml",
                              scenario.yaml);
      std::cout << label << ": " << problem.scene.objects.size() - 1 << " objects, "
                << (plan.ok() ? "ok" : "failed") << ", plan " << ms << " ms, verify "
                << report.verify_ms << " ms\n";
    } catch (const std::exception& e) {
      ADD_FAILURE() << label << ": threw " << e.what();
    }
  }

  // The distribution, for docs/random-scenarios.md.
  std::cout << "[ stress ] " << done << " scenarios (seed " << seed << ", " << movements
            << " movement(s) each), " << scenarios_ok << " planned completely; " << draws
            << " draws\n";
  for (const auto& [name, n] : ok_by_movement)
    std::cout << "[ stress ] ok " << name << ": " << n << "\n";
  for (const auto& [kind, n] : failures)
    std::cout << "[ stress ] failed " << kind << ": " << n << "\n";
  const auto times = [](const char* what, const std::vector<double>& v) {
    std::cout << "[ stress ] " << what << " ms: median " << percentile(v, 0.5) << ", p90 "
              << percentile(v, 0.9) << ", max " << percentile(v, 1.0) << "\n";
  };
  times("plan", plan_ms);
  times("verify", verify_ms);
  times("generate", generate_ms);
  RecordProperty("scenarios_ok", scenarios_ok);

  // Guards the generator's promise: most picks are feasible. A generator that made only
  // infeasible scenes would let every other check pass vacuously.
  EXPECT_GE(ok_by_movement["pick"], done / 2) << "picks planned";
}

}  // namespace
}  // namespace hump
