// Not a test: median solve times of the baselines over seeded trials on one movement, for
// docs/baselines.md, whole and per phase. A movement k > 0 starts where hump's plan of the task
// ends movement k − 1 (as `hump bench` starts it).
// Usage: baselines_trials SCENARIO [MOVEMENT] [TRIALS] [TIME_LIMIT_S] [PLANNERS…]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "hump/baselines/baselines.hpp"
#include "hump/io/scenario_file.hpp"
#include "hump/plan/planner.hpp"

namespace {
double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

struct PhaseTimes {
  std::vector<double> ik, plan, simp, checks, duration;
  int straight = 0, count = 0;
};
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
  if (movement < 0 || movement >= static_cast<int>(problem.task.size())) {
    std::fprintf(stderr, "no movement %d\n", movement);
    return 2;
  }
  std::optional<Eigen::VectorXd> start;
  if (movement > 0) {
    const hump::Plan plan = hump::plan_task(problem);
    if (static_cast<int>(plan.movements.size()) < movement || !plan.movements[static_cast<size_t>(movement - 1)].ok()) {
      std::fprintf(stderr, "hump does not plan movement %d: no start\n", movement - 1);
      return 3;
    }
    start = plan.movements[static_cast<size_t>(movement - 1)].end_state.q;
  }
  std::printf("%s movement %d (%s), %d trials, time limit %.1f s%s\n", argv[1], movement,
              problem.task[static_cast<size_t>(movement)].name.c_str(), trials, limit,
              start ? ", start: hump's end of the previous movement" : "");
  const double L = hump::baseline_displacement_bound(problem.robot);
  const hump::BaselineOptions defaults;
  std::printf("L = %.4f m/rad, motion resolution %.4f mrad (margin %.1f mm), %.4f mrad with contacts\n", L,
              2e3 * defaults.validity_margin / L, 1e3 * defaults.validity_margin,
              2e3 * defaults.contact_slack / L);
  std::printf("%-11s %5s %9s %9s %9s %9s %9s %9s %8s %9s %6s\n", "planner", "ok", "total", "ik",
              "plan", "simplify", "timing", "checks", "wpts", "T[s]", "clean");
  std::map<std::string, std::map<std::string, PhaseTimes>> phases;  // planner → phase → times
  std::vector<std::string> phase_order;
  for (hump::BaselinePlanner planner : planners) {
    std::vector<double> total, ik, plan, simp, timing, checks, wpts, dur;
    int ok = 0, clean = 0;
    std::string failure;
    for (int t = 0; t < trials; ++t) {
      hump::BaselineOptions o;
      o.seed = static_cast<std::uint32_t>(t + 1);
      o.time_limit = limit;
      o.start = start;
      const hump::BaselineResult r = hump::plan_baseline(problem, movement, planner, o);
      if (!r.ok) {
        failure = r.failure;
        continue;
      }
      ++ok;
      if (hump::check_baseline_result(problem, movement, r).clean()) ++clean;
      total.push_back(r.total_ms());
      ik.push_back(r.ik_ms);
      plan.push_back(r.planning_ms);
      simp.push_back(r.simplification_ms);
      timing.push_back(r.timing_ms);
      checks.push_back(r.validity_checks);
      wpts.push_back(static_cast<double>(r.path->waypoints().cols()));
      dur.push_back(r.path->duration());
      for (const hump::BaselinePhase& ph : r.phases) {
        if (std::find(phase_order.begin(), phase_order.end(), ph.name) == phase_order.end())
          phase_order.push_back(ph.name);
        PhaseTimes& pt = phases[std::string(hump::to_string(planner))][ph.name];
        pt.ik.push_back(ph.ik_ms);
        pt.plan.push_back(ph.planning_ms);
        pt.simp.push_back(ph.simplification_ms);
        pt.checks.push_back(ph.validity_checks);
        pt.duration.push_back(ph.end_time - ph.start_time);
        pt.straight += ph.straight ? 1 : 0;
        ++pt.count;
      }
    }
    std::printf("%-11s %2d/%-2d %9.1f %9.1f %9.1f %9.1f %9.1f %9.0f %8.0f %9.2f %3d/%-2d%s%s\n",
                std::string(hump::to_string(planner)).c_str(), ok, trials, median(total), median(ik), median(plan),
                median(simp), median(timing), median(checks), median(wpts), median(dur), clean, ok,
                failure.empty() ? "" : "  last failure: ", failure.c_str());
  }
  std::printf("\nper phase (medians over the successful trials)\n%-11s %-10s %9s %9s %9s %9s %9s %9s\n",
              "planner", "phase", "ik", "plan", "simplify", "checks", "T[s]", "straight");
  for (hump::BaselinePlanner planner : planners)
    for (const std::string& name : phase_order) {
      const auto it = phases[std::string(hump::to_string(planner))].find(name);
      if (it == phases[std::string(hump::to_string(planner))].end()) continue;
      const PhaseTimes& pt = it->second;
      std::printf("%-11s %-10s %9.2f %9.1f %9.1f %9.0f %9.2f %5d/%-3d\n", std::string(hump::to_string(planner)).c_str(),
                  name.c_str(), median(pt.ik), median(pt.plan), median(pt.simp), median(pt.checks),
                  median(pt.duration), pt.straight, pt.count);
    }
  return 0;
}
