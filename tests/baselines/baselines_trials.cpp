// Not a test: median solve times of the baselines over seeded trials on one movement, for
// docs/baselines.md. Usage: baselines_trials SCENARIO [MOVEMENT] [TRIALS] [TIME_LIMIT_S] [PLANNERS…]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "hump/baselines/baselines.hpp"
#include "hump/io/scenario_file.hpp"

namespace {
double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SCENARIO [MOVEMENT] [TRIALS] [TIME_LIMIT_S] [PLANNERS...]\n", argv[0]);
    return 2;
  }
  const hump::Problem problem = hump::read_scenario_file(argv[1]);
  const int movement = argc > 2 ? std::atoi(argv[2]) : 0;
  const int trials = argc > 3 ? std::atoi(argv[3]) : 20;
  const double limit = argc > 4 ? std::atof(argv[4]) : 5.0;
  std::vector<hump::BaselinePlanner> planners;
  for (int i = 5; i < argc; ++i)
    if (auto p = hump::baseline_planner_from_string(argv[i])) planners.push_back(*p);
  if (planners.empty()) planners = hump::all_baseline_planners();
  std::printf("%s movement %d, %d trials, time limit %.1f s\n", argv[1], movement, trials, limit);
  const double L = hump::baseline_displacement_bound(problem.robot);
  std::printf("L = %.4f m/rad, motion resolution %.4f mrad (margin %.1f mm)\n", L,
              2e3 * hump::BaselineOptions{}.validity_margin / L,
              1e3 * hump::BaselineOptions{}.validity_margin);
  std::printf("%-11s %5s %9s %9s %9s %9s %9s %9s %8s %9s\n", "planner", "ok", "total", "ik",
              "plan", "simplify", "timing", "checks", "wpts", "T[s]");
  for (hump::BaselinePlanner planner : planners) {
    std::vector<double> total, ik, plan, simp, timing, checks, wpts, dur;
    int ok = 0;
    std::string failure;
    for (int t = 0; t < trials; ++t) {
      hump::BaselineOptions o;
      o.seed = static_cast<std::uint32_t>(t + 1);
      o.time_limit = limit;
      const hump::BaselineResult r = hump::plan_baseline(problem, movement, planner, o);
      if (!r.ok) {
        failure = r.failure;
        continue;
      }
      ++ok;
      total.push_back(r.total_ms());
      ik.push_back(r.ik_ms);
      plan.push_back(r.planning_ms);
      simp.push_back(r.simplification_ms);
      timing.push_back(r.timing_ms);
      checks.push_back(r.validity_checks);
      wpts.push_back(static_cast<double>(r.path->waypoints().cols()));
      dur.push_back(r.path->duration());
    }
    std::printf("%-11s %2d/%-2d %9.1f %9.1f %9.1f %9.1f %9.1f %9.0f %8.0f %9.2f%s%s\n",
                hump::to_string(planner), ok, trials, median(total), median(ik), median(plan),
                median(simp), median(timing), median(checks), median(wpts), median(dur),
                failure.empty() ? "" : "  last failure: ", failure.c_str());
  }
  return 0;
}
