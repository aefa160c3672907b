// How a movement's planning time grows with the number of obstacles and with N_steps, per
// solver choice (docs/performance.md, "Scaling with the number of obstacles", "… N_steps").
//
// Obstacles: the drink pick (examples/scenarios/drink_pick.yaml: juice bottle, approach and
// retreat) on its table with the other objects removed and k = 1, 2, 5, 10, 20 boxes and
// cylinders added at seeded random poses on the table. Every obstacle keeps ≥ 1 cm beyond the
// obstacle clearance from the robot at the start and along the obstacle-free plan's approach
// and retreat, so the targets stay as they were. Scale/obstacles: obstacles 0 and 10 ("near")
// stand under the middle of the obstacle-free transport and collide with it, so the planner
// needs a bounce; the others ("far") clear the whole transport too. Scale/obstacles_off_path:
// every obstacle far, so no bounce is needed and only the NLP sizes and checks grow. Per k:
// HUMP_SCALING_SEEDS scenes (default 4), each planned HUMP_BENCH_ITERATIONS times (default 3,
// IPOPT 1); HUMP_SCALING_DEBUG=1 reports obstacles that could not be placed.
//
// N_steps: n_min = n_max = N (5, 10, 20, 50, 100) forces the number of steps of (36) on every
// phase; the drink pick and drink_serving's place_1 (a transport with a bounce), the latter
// planned with its pick before it.
//
//   hump_bench_scaling --benchmark_out=scaling.json --benchmark_out_format=json
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "hump/plan/planner.hpp"
#include "hump/robot/kinematics.hpp"
#include "nlp_support.hpp"

namespace {

using hump::bench::median;
using hump::bench::quantile;

int env_int(const char* name, int fallback) {
  if (const char* v = std::getenv(name)) {
    const int n = std::atoi(v);
    if (n > 0) return n;
  }
  return fallback;
}

// Uniform in [lo, hi) from the engine's bits by a fixed formula (same scenes on every platform).
double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// ---- Obstacle scenes ------------------------------------------------------------------------

// The drink pick on an empty table, planned once, and what an added obstacle must keep clear of.
struct PickBase {
  hump::Problem problem;
  hump::Kinematics kin;
  std::vector<Eigen::VectorXd> keep_clear;  // postures: start, approach, retreat (dense)
  std::vector<Eigen::VectorXd> transport;   // obstacle-free transport, 201 samples
  std::vector<Eigen::Vector3d> palm;        // palm positions along it (m)
};

std::vector<Eigen::VectorXd> sample_phase(const hump::Phase& p, int n) {
  std::vector<Eigen::VectorXd> out;
  hump::JointSample s;
  for (int i = 0; i <= n; ++i) {
    p.evaluate(p.duration() * i / n, s);
    out.push_back(s.q);
  }
  return out;
}

const PickBase& pick_base() {
  static const std::unique_ptr<PickBase> base = [] {
    hump::Problem problem = hump::bench::load_scenario("examples/scenarios/drink_pick.yaml");
    std::erase_if(problem.scene.objects, [](const hump::Object& o) {
      return o.name != "table" && o.name != "juice_bottle";
    });
    hump::Kinematics kin(problem.robot);
    auto b = std::make_unique<PickBase>(PickBase{problem, kin, {}, {}, {}});
    const hump::Plan plan = hump::plan_task(b->problem);
    if (!plan.ok()) throw std::runtime_error("the obstacle-free drink pick does not plan");
    b->keep_clear.push_back(b->problem.start_posture);
    for (const hump::PhaseResult& ph : plan.movements.front().phases) {
      std::vector<Eigen::VectorXd> q = sample_phase(ph.trajectory, 200);
      if (ph.name == "transport") {
        b->transport = q;
        hump::KinematicsData d = kin.make_data();
        for (const Eigen::VectorXd& qi : q) {
          kin.forward(qi, d);
          b->palm.push_back(kin.point(d, hump::kPalm));
        }
      } else {
        b->keep_clear.insert(b->keep_clear.end(), q.begin(), q.end());
      }
    }
    return b;
  }();
  return *base;
}

// Smallest g (m, beyond the obstacle clearance) of the robot's spheres against `object` over
// the postures [first, last) of `qs`.
double min_clearance(const PickBase& base, const hump::Object& object,
                     const std::vector<Eigen::VectorXd>& qs, size_t first, size_t last) {
  hump::Scene only;
  only.objects.push_back(object);
  const hump::ClearanceSet cs =
      hump::make_target_clearances(base.problem.robot, only, {}, base.problem.settings);
  std::vector<int> rows;
  for (int k = 0; k < cs.size(); ++k) {
    const hump::ClearancePair& p = cs.pairs()[static_cast<size_t>(k)];
    if (!p.self() && cs.obstacles()[static_cast<size_t>(p.obstacle)].kind == hump::ObstacleKind::kObject)
      rows.push_back(k);
  }
  hump::KinematicsData d = base.kin.make_data();
  Eigen::VectorXd g(cs.size());
  double worst = 1e300;
  for (size_t i = first; i < last && i < qs.size(); ++i) {
    base.kin.forward(qs[i], d);
    cs.evaluate(d, g);
    for (int r : rows) worst = std::min(worst, g[r]);
  }
  return worst;
}

double footprint_radius(const hump::Object& o) {
  if (const auto* c = std::get_if<hump::Cylinder>(&o.shape)) return c->radius;
  if (const auto* b = std::get_if<hump::Box>(&o.shape)) return 0.5 * b->size.head<2>().norm();
  return std::get<hump::Sphere>(o.shape).radius;
}

// The drink pick with k obstacles of scene `seed` (with_near: obstacles 0 and 10 stand under the
// transport; else every one is off the path). Returns false when some obstacle could not be
// placed in 2000 draws (then fewer than k stand).
bool obstacle_problem(int k, std::uint64_t seed, bool with_near, hump::Problem& out) {
  const PickBase& base = pick_base();
  out = base.problem;
  // Seeded by the scene only: obstacle i is the same for every k, so the scene with k obstacles
  // holds the one with fewer, and k alone changes between them.
  std::mt19937_64 rng(seed * 1000003u);
  constexpr double kTableTop = 0.9;
  const size_t n = base.transport.size();
  bool all = true;
  for (int i = 0; i < k; ++i) {
    const bool near = with_near && i % 10 == 0;
    bool placed = false;
    for (int attempt = 0; attempt < 2000 && !placed; ++attempt) {
      hump::Object o;
      o.name = "obstacle_" + std::to_string(i);
      double x, y, height;
      if (near) {  // under the middle of the transport, top just below the palm path
        const auto j = static_cast<size_t>(uniform(rng, 0.25, 0.8) * static_cast<double>(n - 1));
        const Eigen::Vector3d p = base.palm[j];
        x = p.x() + uniform(rng, -0.04, 0.04);
        y = p.y() + uniform(rng, -0.04, 0.04);
        height = p.z() - kTableTop - uniform(rng, 0.0, 0.08);
        if (height < 0.04) continue;
      } else {
        x = uniform(rng, -1.15, -0.35);
        y = uniform(rng, -0.5, 1.0);
        height = uniform(rng, 0.05, 0.2);
      }
      const double size = near ? uniform(rng, 0.015, 0.035) : uniform(rng, 0.025, 0.05);
      if (uniform(rng, 0.0, 1.0) < 0.5)
        o.shape = hump::Cylinder{size, height};
      else
        o.shape = hump::Box{Eigen::Vector3d(2 * size, 2 * size * uniform(rng, 0.6, 1.4), height)};
      o.X_WO = Eigen::Translation3d(x, y, kTableTop + 0.5 * height) *
               Eigen::AngleAxisd(uniform(rng, 0.0, 3.14159), Eigen::Vector3d::UnitZ());
      bool overlaps = false;
      for (const hump::Object& other : out.scene.objects) {
        if (other.support) continue;
        const double gap = (other.X_WO.translation() - o.X_WO.translation()).head<2>().norm();
        overlaps = overlaps || gap < footprint_radius(other) + footprint_radius(o) + 0.03;
      }
      if (overlaps) continue;
      if (min_clearance(base, o, base.keep_clear, 0, base.keep_clear.size()) < 0.01) continue;
      if (near) {  // collides in the middle, clear near the ends where no bounce helps
        if (min_clearance(base, o, base.transport, n / 5, n - n / 5) >= 0.0) continue;
        if (min_clearance(base, o, base.transport, 0, n / 7) < 0.01 ||
            min_clearance(base, o, base.transport, n - n / 7, n) < 0.01)
          continue;
      } else if (min_clearance(base, o, base.transport, 0, n) < 0.01) {
        continue;
      }
      out.scene.objects.push_back(o);
      placed = true;
    }
    if (!placed && std::getenv("HUMP_SCALING_DEBUG"))
      std::fprintf(stderr, "k=%d scene %d: obstacle %d (%s) not placed\n", k,
                   static_cast<int>(seed), i, near ? "near" : "far");
    all = all && placed;
  }
  return all;
}

// ---- Measurements ---------------------------------------------------------------------------

// Per planned movement: time, success and NLP sizes, gathered into the counters.
struct Tally {
  std::vector<double> ms, target_constraints, bounce_constraints, nlp_ms, cpu_ms, bounce_solves;
  double ok = 0, bounce = 0, runs = 0, fallbacks = 0, steps = 0;

  void add(const hump::MovementResult& m) {
    runs += 1;
    ms.push_back(m.solve_ms);
    ok += m.ok() ? 1 : 0;
    double target = 0, bounce_rows = 0, nlp = 0, solves = 0;
    for (const hump::NlpRecord& r : m.nlps) {
      nlp += r.solve_ms;
      fallbacks += r.fallbacks;
      if (r.name == "bounce posture") {
        bounce_rows = std::max(bounce_rows, static_cast<double>(r.constraints));
        solves += 1;  // one per repair attempt (and per margin retry of the movement)
      } else {
        target = std::max(target, static_cast<double>(r.constraints));
      }
    }
    bounce_solves.push_back(solves);
    nlp_ms.push_back(nlp);
    target_constraints.push_back(target);
    if (bounce_rows > 0) bounce_constraints.push_back(bounce_rows);
    for (const hump::PhaseResult& ph : m.phases) {
      if (ph.name != "transport") continue;
      bounce += ph.bounce_used ? 1 : 0;
      steps = ph.timing.steps;
    }
  }

  void report(benchmark::State& state) const {
    state.counters["movement_ms_median"] = median(ms);
    state.counters["movement_ms_p90"] = quantile(ms, 0.9);
    state.counters["nlp_ms_median"] = median(nlp_ms);
    state.counters["plan_cpu_ms_median"] = median(cpu_ms);
    state.counters["ok"] = ok / runs;
    state.counters["bounce"] = bounce / runs;
    state.counters["fallbacks"] = fallbacks / runs;
    state.counters["target_constraints"] = median(target_constraints);
    state.counters["bounce_constraints"] = bounce_constraints.empty() ? 0 : median(bounce_constraints);
    state.counters["steps"] = steps;
    state.counters["bounce_solves"] = median(bounce_solves);
  }
};

void run_obstacles(benchmark::State& state, int k, bool with_near, hump::SolverChoice choice) {
  const int seeds = env_int("HUMP_SCALING_SEEDS", 4);
  std::vector<hump::Problem> problems(static_cast<size_t>(seeds));
  double complete = 0;
  for (int s = 0; s < seeds; ++s) {
    complete += obstacle_problem(k, static_cast<std::uint64_t>(s + 1), with_near,
                                 problems[static_cast<size_t>(s)]) ? 1 : 0;
    hump::apply_solver_choice(problems[static_cast<size_t>(s)].settings, choice);
  }
  Tally tally;
  std::vector<Tally> per_scene(problems.size());
  size_t next = 0;
  for (auto _ : state) {
    const size_t scene = next++ % problems.size();
    const double cpu0 = hump::bench::process_cpu_ms();
    const hump::Plan plan = hump::plan_task(problems[scene]);
    tally.cpu_ms.push_back(hump::bench::process_cpu_ms() - cpu0);
    tally.add(plan.movements.front());
    per_scene[scene].add(plan.movements.front());
  }
  tally.report(state);
  // Per scene: the spread between scenes is most of the p90 (scripts/perf-figures shows them).
  for (size_t j = 0; j < per_scene.size(); ++j) {
    if (per_scene[j].ms.empty()) continue;
    std::string key = "s";
    key.append(std::to_string(j + 1));
    state.counters[key + "_ms"] = median(per_scene[j].ms);
    state.counters[key + "_bounce_solves"] = median(per_scene[j].bounce_solves);
    state.counters[key + "_ok"] = per_scene[j].ok / per_scene[j].runs;
  }
  state.counters["obstacles"] = k;
  state.counters["scenes_complete"] = complete / seeds;  // all k obstacles could be placed
}

void run_steps(benchmark::State& state, const std::string& scenario, const std::string& movement,
               int steps, hump::SolverChoice choice) {
  hump::Problem problem = hump::bench::load_scenario(scenario);
  const int index = hump::bench::movement_index(problem, movement);
  problem.task.resize(static_cast<size_t>(index + 1));
  problem.settings.n_min = steps;
  problem.settings.n_max = steps;
  hump::apply_solver_choice(problem.settings, choice);
  Tally tally;
  for (auto _ : state) {
    const double cpu0 = hump::bench::process_cpu_ms();
    const hump::Plan plan = hump::plan_task(problem);
    tally.cpu_ms.push_back(hump::bench::process_cpu_ms() - cpu0);  // with the movements before
    if (static_cast<int>(plan.movements.size()) <= index) {
      tally.runs += 1;  // an earlier movement failed: this one counts as not planned
      continue;
    }
    tally.add(plan.movements[static_cast<size_t>(index)]);
  }
  tally.report(state);
  state.counters["n_steps"] = steps;
}

void register_all() {
  const std::pair<const char*, hump::SolverChoice> choices[] = {
      {"default", hump::SolverChoice::kDefault},
      {"dense", hump::SolverChoice::kDense},
      {"ipopt", hump::SolverChoice::kIpopt}};
  const int seeds = env_int("HUMP_SCALING_SEEDS", 4);
  for (const bool with_near : {true, false})
    for (int k : {1, 2, 5, 10, 20})
      for (const auto& [name, choice] : choices)
        benchmark::RegisterBenchmark(
            (std::string(with_near ? "Scale/obstacles/" : "Scale/obstacles_off_path/") +
             std::to_string(k) + "/" + name)
                .c_str(),
            [k, with_near, choice = choice](benchmark::State& s) {
              run_obstacles(s, k, with_near, choice);
            })
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime()
            ->Iterations(seeds * env_int("HUMP_BENCH_ITERATIONS",
                                         choice == hump::SolverChoice::kIpopt ? 1 : 3));
  struct StepsCase {
    const char* label;
    const char* scenario;
    const char* movement;
  };
  const StepsCase cases[] = {
      {"drink_pick", "examples/scenarios/drink_pick.yaml", "pick_juice"},
      {"drink_serving.place_1", "examples/scenarios/drink_serving.yaml", "place_1"},
  };
  for (const StepsCase& c : cases)
    for (int n : {5, 10, 20, 50, 100})
      for (const auto& [name, choice] : choices)
        benchmark::RegisterBenchmark(
            (std::string("Scale/steps/") + c.label + "/" + std::to_string(n) + "/" + name).c_str(),
            [c, n, choice = choice](benchmark::State& s) {
              run_steps(s, c.scenario, c.movement, n, choice);
            })
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime()
            ->Iterations(env_int("HUMP_BENCH_ITERATIONS", choice == hump::SolverChoice::kIpopt ? 2 : 3));
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
