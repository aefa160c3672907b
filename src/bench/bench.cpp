// run_bench: hump's trials (plan_task + verify_plan), then every baseline per movement and trial
// from hump's start states, the statistics per movement × planner and the ratios to hump.
#include "hump/bench/bench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include "hump/baselines/baselines.hpp"
#include "hump/metrics/hand_path.hpp"
#include "hump/metrics/measures.hpp"
#include "hump/detail/collision_set.hpp"
#include "hump/plan/planner.hpp"
#include "hump/plan/settings.hpp"
#include "hump/plan/target_posture.hpp"
#include "hump/robot/kinematics.hpp"
#include "hump/verify/verify.hpp"

namespace hump {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kSamplePeriod = 1e-3;  // s, of the joint path; the measures use the same rate

// hump's planner names and the solvers each plans with (settings.hpp, SolverChoice).
const std::vector<std::pair<std::string, SolverChoice>>& hump_variants() {
  static const std::vector<std::pair<std::string, SolverChoice>> variants = {
      {"hump", SolverChoice::kDefault},
      {"hump-ipopt", SolverChoice::kIpopt},
      {"hump-dense", SolverChoice::kDense}};
  return variants;
}

std::optional<SolverChoice> hump_variant(const std::string& planner) {
  for (const auto& [name, choice] : hump_variants())
    if (name == planner) return choice;
  return std::nullopt;
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// Σ‖Δq‖ of the arm joints between consecutive columns.
double arm_path_length(const Eigen::MatrixXd& q, int arm_dof) {
  double length = 0.0;
  for (Eigen::Index j = 1; j < q.cols(); ++j)
    length += (q.col(j).head(arm_dof) - q.col(j - 1).head(arm_dof)).norm();
  return length;
}

// hump's arm path over every phase, the closed forms resampled at 1 ms (not the coarse planner
// samples, which cut the corners of a bounce).
double hump_joint_path(const MovementResult& m, int arm_dof) {
  double length = 0.0;
  JointSample s;
  for (const PhaseResult& ph : m.phases) {
    const double T = ph.trajectory.duration();
    const int n = std::max(1, static_cast<int>(std::ceil(T / kSamplePeriod)));
    Eigen::VectorXd previous;
    for (int i = 0; i <= n; ++i) {
      ph.trajectory.evaluate(T * i / n, s);
      if (i > 0) length += (s.q.head(arm_dof) - previous).norm();
      previous = s.q.head(arm_dof);
    }
  }
  return length;
}

// This movement's part of a verify report: its lines, the task end's if it is the last one.
RunCheck hump_check(const VerifyReport& report, size_t movement) {
  VerifyReport one;
  one.movements.push_back(report.movements[movement]);
  if (movement + 1 == report.movements.size()) one.task_end = report.task_end;
  const std::vector<std::string> lines = one.violations();
  RunCheck c;
  c.clean = lines.empty();
  c.violations = static_cast<int>(lines.size());
  if (!lines.empty()) c.first_violation = lines.front();
  const auto add_part = [&](const std::string& part) {
    if (!part.empty() && std::find(c.colliding_parts.begin(), c.colliding_parts.end(), part) ==
                             c.colliding_parts.end())
      c.colliding_parts.push_back(part);
  };
  for (const PhaseReport& p : report.movements[movement].phases)
    for (const ObstacleDistance& d : p.distances) {
      c.min_distance = std::min(c.min_distance, d.distance);
      if (!d.violation) continue;
      add_part(d.part);
      if (d.obstacle == "self") add_part(d.other);
    }
  return c;
}

// The measures of a baseline's samples: the palm by forward kinematics, as HandPath expects
// (strictly increasing times: a repeated instant is dropped).
RunMeasures baseline_measures(const Kinematics& kin, const SampledTrajectory& s) {
  RunMeasures out;
  out.joint_path = arm_path_length(s.q, kin.arm_dof());
  std::vector<Eigen::Index> keep;
  for (Eigen::Index j = 0; j < s.t.size(); ++j)
    if (keep.empty() || s.t[j] > s.t[keep.back()]) keep.push_back(j);
  const auto n = static_cast<Eigen::Index>(keep.size());
  if (n < HandPath::kMinSamples) {
    out.njs = kNaN;
    return out;  // a trajectory that does not move: no hand path to measure
  }
  Eigen::VectorXd t(n);
  Eigen::Matrix3Xd p(3, n);
  KinematicsData d = kin.make_data();
  for (Eigen::Index i = 0; i < n; ++i) {
    t[i] = s.t[keep[static_cast<size_t>(i)]];
    kin.forward(s.q.col(keep[static_cast<size_t>(i)]), d);
    p.col(i) = kin.point(d, kPalm);
  }
  const Measures m = measure(HandPath(std::move(t), std::move(p)));
  out.njs = m.njs;
  out.nmu = m.nmu;
  out.hand_path = m.path_length;
  out.duration = m.duration;
  out.sparc = m.sparc;
  return out;
}

// hump's sphere model of the problem's scene, every clearance `margin`: a posture is valid
// when every pair keeps it.
PostureValidity planner_model_validity(const Problem& problem, double margin) {
  PlannerSettings s = problem.settings;
  s.obstacle_clearance = s.body_clearance = s.target_clearance = s.self_clearance = margin;
  auto set = std::make_shared<ClearanceSet>(
      make_target_clearances(problem.robot, problem.scene, TargetClearanceSpec{}, s));
  auto kin = std::make_shared<Kinematics>(problem.robot);
  auto data = std::make_shared<KinematicsData>(kin->make_data());
  auto g = std::make_shared<Eigen::VectorXd>(set->size());
  return [set, kin, data, g](const Eigen::VectorXd& q) {
    kin->forward(q, *data);
    set->evaluate(*data, *g);
    return g->size() == 0 || g->minCoeff() >= 0.0;
  };
}

BenchRun baseline_run(const Problem& problem, const Kinematics& kin, int movement,
                      BaselinePlanner planner, const BenchOptions& options, int trial,
                      const Eigen::VectorXd& start) {
  BenchRun run;
  run.movement = movement;
  run.movement_name = problem.task[static_cast<size_t>(movement)].name;
  run.planner = to_string(planner);
  run.trial = trial;
  run.seed = options.seed + static_cast<std::uint32_t>(trial);
  BaselineOptions o;
  o.seed = run.seed;
  o.time_limit = options.time_limit;
  o.start = start;
  o.model = options.validity;
  if (options.validity_margin) o.validity_margin = *options.validity_margin;
  const MovementSpec& spec = problem.task[static_cast<size_t>(movement)];
  if (options.baselines_on_planner_model && movement == 0 && spec.type == MovementType::kMove)
    o.validity = planner_model_validity(problem, o.validity_margin);
  BaselineResult r;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    r = plan_baseline(problem, movement, planner, o);
  } catch (const std::exception& e) {
    // Recorded, not thrown: one planner's error must not lose the other runs.
    run.failure = std::string("error: ") + e.what();
    run.solve_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return run;
  }
  run.solve_ms = r.total_ms();
  run.parts = {{"ik_ms", r.ik_ms},
               {"planning_ms", r.planning_ms},
               {"simplification_ms", r.simplification_ms},
               {"timing_ms", r.timing_ms}};
  run.ok = r.ok && r.path.has_value();
  if (!run.ok) {
    run.failure = r.ok ? "no timed path" : r.failure;
    return run;
  }
  run.measures = baseline_measures(kin, r.samples);
  // In the movement's scene state (what is held, what was placed), as hump verify does.
  BaselineCheckOptions check;
  check.sample_period = options.check_period;
  check.exact_below = options.verify_exact_below;
  const BaselineCheck c = check_baseline_result(problem, movement, r, check);
  RunCheck rc;
  rc.clean = c.clean();
  rc.violations = static_cast<int>(c.violations.size());
  if (!c.violations.empty()) rc.first_violation = c.violations.front();
  rc.min_distance = c.min_distance;
  run.check = rc;
  return run;
}

// Same movements, phases and samples, bit for bit: the same motion to verify.
bool same_motion(const Plan& a, const Plan& b) {
  if (a.movements.size() != b.movements.size()) return false;
  for (size_t i = 0; i < a.movements.size(); ++i) {
    const MovementResult &x = a.movements[i], &y = b.movements[i];
    if (x.ok() != y.ok() || x.phases.size() != y.phases.size()) return false;
    for (size_t j = 0; j < x.phases.size(); ++j) {
      const PhaseResult &p = x.phases[j], &q = y.phases[j];
      if (p.name != q.name || p.trajectory.duration() != q.trajectory.duration() ||
          p.samples.q.cols() != q.samples.q.cols() || p.samples.q != q.samples.q ||
          p.samples.qd != q.samples.qd || p.samples.qdd != q.samples.qdd)
        return false;
    }
  }
  return true;
}

// A verify report, or why there is none, for a plan; the last distinct plan's is reused, since
// plan_task is deterministic and verifying the same motion 100 times would only cost time.
struct VerifyCache {
  std::optional<Plan> plan;
  std::optional<VerifyReport> report;
  std::string error;

  double exact_below = std::numeric_limits<double>::infinity();
  double sample_period = 1e-3;

  void update(const Problem& problem, const Plan& p) {
    if (plan && same_motion(*plan, p)) return;
    plan = p;
    report.reset();
    error.clear();
    try {
      VerifyOptions o;
      o.exact_below = exact_below;
      o.sample_period = sample_period;
      report = verify_plan(problem, p, o);
    } catch (const std::exception& e) {
      error = e.what();  // a plan that does not fit its problem: a bug, shown per run
    }
  }
};

// hump's runs of one trial: one plan of the whole task, its verify report.
std::vector<BenchRun> hump_runs(const Problem& problem, const Plan& plan,
                                const std::string& planner, const std::vector<int>& movements,
                                int trial, VerifyCache& verified) {
  verified.update(problem, plan);
  const std::optional<VerifyReport>& report = verified.report;
  const std::string& verify_error = verified.error;
  std::vector<BenchRun> runs;
  for (int k : movements) {
    BenchRun run;
    run.movement = k;
    run.movement_name = problem.task[static_cast<size_t>(k)].name;
    run.planner = planner;
    run.trial = trial;
    const auto i = static_cast<size_t>(k);
    if (i >= plan.movements.size()) {
      // plan_task stops at a failed movement: this one was never tried and has no time.
      run.solve_ms = kNaN;
      run.failure = plan.movements.empty()
                        ? "not planned"
                        : "not planned: movement " + plan.movements.back().name + " failed before";
      runs.push_back(std::move(run));
      continue;
    }
    const MovementResult& m = plan.movements[i];
    run.solve_ms = m.solve_ms;
    double nlp_ms = 0.0;
    for (const NlpRecord& r : m.nlps) nlp_ms += r.solve_ms;
    run.parts = {{"nlp_ms", nlp_ms}};
    run.ok = m.ok();
    if (!m.ok()) {
      run.failure = m.failure_phase + " (" + m.failure_nlp() + "): " + m.failure_reason;
    } else {
      // The whole movement, retreat included: the span a baseline's trajectory covers.
      const Measures& a = m.measures_all_phases;
      run.measures = RunMeasures{a.njs, a.nmu, hump_joint_path(m, problem.robot.arm_dof()),
                                 a.path_length, a.duration, a.sparc};
      if (report) {
        run.check = hump_check(*report, i);
      } else {
        RunCheck c;
        c.violations = 1;
        c.first_violation = "verify: " + verify_error;
        run.check = c;
      }
    }
    runs.push_back(std::move(run));
  }
  return runs;
}

BenchCell make_cell(const std::vector<BenchRun>& runs, int movement, const std::string& name,
                    const std::string& planner) {
  BenchCell c;
  c.movement = movement;
  c.movement_name = name;
  c.planner = planner;
  c.trials = static_cast<int>(runs.size());
  std::vector<double> all, ok, njs, nmu, joint, hand, duration;
  for (const BenchRun& r : runs) {
    all.push_back(r.solve_ms);
    if (!r.ok) {
      if (c.first_failure.empty()) c.first_failure = r.failure;
      continue;
    }
    ++c.successes;
    if (r.check && r.check->clean) ++c.clean;
    ok.push_back(r.solve_ms);
    if (!r.measures) continue;
    njs.push_back(r.measures->njs);
    nmu.push_back(r.measures->nmu);
    joint.push_back(r.measures->joint_path);
    hand.push_back(r.measures->hand_path);
    duration.push_back(r.measures->duration);
  }
  c.solve_ms = compute_stats(all);
  c.solve_ms_ok = compute_stats(ok);
  c.njs = compute_stats(njs);
  c.nmu = compute_stats(nmu);
  c.joint_path = compute_stats(joint);
  c.hand_path = compute_stats(hand);
  c.duration = compute_stats(duration);
  return c;
}

std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

double ratio(double a, double b) { return (std::isfinite(b) && b != 0.0) ? a / b : kNaN; }

}  // namespace

std::vector<std::string> bench_planner_names() {
  std::vector<std::string> names;
  for (const auto& v : hump_variants()) names.push_back(v.first);
  for (BaselinePlanner p : all_baseline_planners()) names.emplace_back(to_string(p));
  return names;
}

std::optional<BenchOptionError> find_bench_option_error(const Problem& problem,
                                                        const BenchOptions& o) {
  const std::vector<std::string> known = bench_planner_names();
  if (o.planners.empty())
    return BenchOptionError{"planners", "found none, expected one or more of " + join(known)};
  for (size_t i = 0; i < o.planners.size(); ++i) {
    const std::string& p = o.planners[i];
    if (std::find(known.begin(), known.end(), p) == known.end())
      return BenchOptionError{"planners", "found \"" + p + "\", expected one of " + join(known)};
    if (std::find(o.planners.begin(), o.planners.begin() + static_cast<long>(i), p) !=
        o.planners.begin() + static_cast<long>(i))
      return BenchOptionError{"planners", "found \"" + p + "\" twice, expected each once"};
  }
  if (o.trials < 1)
    return BenchOptionError{"trials", "found " + std::to_string(o.trials) + ", expected ≥ 1"};
  if (!(std::isfinite(o.time_limit) && o.time_limit > 0.0))
    return BenchOptionError{"time_limit", "found " + short_number(o.time_limit) + " s, expected > 0 s"};
  if (o.seed == 0) return BenchOptionError{"seed", "found 0, expected ≥ 1 (OMPL takes no seed 0)"};
  if (static_cast<std::uint64_t>(o.seed) + static_cast<std::uint64_t>(o.trials) - 1 > 0xffffffffULL)
    return BenchOptionError{"seed", "found " + std::to_string(o.seed) + " with " +
                                        std::to_string(o.trials) +
                                        " trials, expected seed + trials − 1 ≤ 4294967295"};
  const int n = static_cast<int>(problem.task.size());
  for (size_t i = 0; i < o.movements.size(); ++i) {
    const int k = o.movements[i];
    if (k < 0 || k >= n)
      return BenchOptionError{"movements", "found " + std::to_string(k) + ", expected 0 to " +
                                               std::to_string(n - 1) + " (the task has " +
                                               std::to_string(n) + " movements)"};
    if (std::count(o.movements.begin(), o.movements.end(), k) > 1)
      return BenchOptionError{"movements", "found " + std::to_string(k) + " twice, expected each once"};
  }
  return std::nullopt;
}

Stats compute_stats(std::vector<double> values) {
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return std::isnan(v); }),
               values.end());
  Stats s;
  s.n = static_cast<int>(values.size());
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / s.n;
  if (s.n > 1) {
    double squares = 0.0;
    for (double v : values) squares += (v - s.mean) * (v - s.mean);
    s.sd = std::sqrt(squares / (s.n - 1));
  }
  // Linear interpolation between order statistics at position (n − 1)·p.
  auto quantile = [&](double p) {
    const double h = (s.n - 1) * p;
    const auto lo = static_cast<size_t>(std::floor(h));
    const size_t hi = std::min(lo + 1, values.size() - 1);
    return values[lo] + (h - static_cast<double>(lo)) * (values[hi] - values[lo]);
  };
  s.median = quantile(0.5);
  s.p90 = quantile(0.9);
  return s;
}

BenchResult run_bench(const Problem& problem, const BenchOptions& options,
                      const BenchProgress& progress) {
  if (const auto e = find_bench_option_error(problem, options))
    throw std::invalid_argument("bench option " + e->option + ": " + e->message);
  const auto t_start = std::chrono::steady_clock::now();
  BenchResult result;
  result.options = options;
  result.machine = machine_info();
  result.machine.scenario = problem.source;
  result.movements = options.movements;
  if (result.movements.empty())
    for (int k = 0; k < static_cast<int>(problem.task.size()); ++k) result.movements.push_back(k);
  const std::vector<int>& movements = result.movements;
  const std::vector<std::string>& planners = options.planners;
  // The reference of the ratios and of the baselines' start states: "hump" (the default
  // solvers) if benched, else the first hump variant benched.
  std::string reference;
  for (const std::string& p : planners)
    if (hump_variant(p) && (reference.empty() || p == "hump")) reference = p;
  const bool bench_hump = !reference.empty();
  // runs[movement slot][planner slot]: filled hump first, flattened in table order at the end.
  std::vector<std::vector<std::vector<BenchRun>>> runs(
      movements.size(), std::vector<std::vector<BenchRun>>(planners.size()));
  std::vector<std::vector<BenchCell>> cells(movements.size(), std::vector<BenchCell>(planners.size()));
  auto slot_of = [&](const std::string& planner) {
    return static_cast<size_t>(std::find(planners.begin(), planners.end(), planner) - planners.begin());
  };

  // --- hump (each variant benched): the reference's first plan also gives every baseline its
  // start state.
  std::optional<Plan> first_plan;
  int hump_count = 0;
  for (size_t p = 0; p < planners.size(); ++p) {
    const std::optional<SolverChoice> choice = hump_variant(planners[p]);
    if (!choice) continue;
    ++hump_count;
    Problem variant = problem;
    apply_solver_choice(variant.settings, *choice);
    VerifyCache verified;
    verified.exact_below = options.verify_exact_below;
    verified.sample_period = options.check_period;
    for (int t = 0; t < options.trials; ++t) {
      Plan plan = plan_task(variant);
      std::vector<BenchRun> trial_runs =
          hump_runs(variant, plan, planners[p], movements, t, verified);
      for (size_t i = 0; i < movements.size(); ++i) runs[i][p].push_back(std::move(trial_runs[i]));
      if (!first_plan && planners[p] == reference) first_plan = std::move(plan);
    }
    for (size_t i = 0; i < movements.size(); ++i) {
      const int k = movements[i];
      cells[i][p] = make_cell(runs[i][p], k, problem.task[static_cast<size_t>(k)].name, planners[p]);
      if (progress) progress(cells[i][p]);
    }
  }
  const bool any_baseline = static_cast<int>(planners.size()) > hump_count;
  const bool needs_starts =
      std::any_of(movements.begin(), movements.end(), [](int k) { return k > 0; });
  if (!first_plan && any_baseline && needs_starts) {
    first_plan = plan_task(problem);
    result.hump_for_starts_only = true;
  }

  // --- baselines, movement by movement, from hump's end state of the movement before.
  const Kinematics kin(problem.robot);
  result.start_missing.assign(movements.size(), "");
  for (size_t i = 0; i < movements.size(); ++i) {
    const int k = movements[i];
    const std::string& name = problem.task[static_cast<size_t>(k)].name;
    Eigen::VectorXd start = problem.start_posture;
    if (k > 0) {
      const auto& ms = first_plan->movements;
      const auto before = static_cast<size_t>(k - 1);
      if (before < ms.size() && ms[before].ok())
        start = ms[before].end_state.q;
      else
        result.start_missing[i] = "no start: hump did not plan movement " +
                                  problem.task[before].name;
    }
    for (size_t p = 0; p < planners.size(); ++p) {
      if (hump_variant(planners[p])) continue;
      const BaselinePlanner planner = *baseline_planner_from_string(planners[p]);
      for (int t = 0; t < options.trials; ++t) {
        if (!result.start_missing[i].empty()) {
          BenchRun run;
          run.movement = k;
          run.movement_name = name;
          run.planner = planners[p];
          run.trial = t;
          run.seed = options.seed + static_cast<std::uint32_t>(t);
          run.solve_ms = kNaN;  // never tried
          run.failure = result.start_missing[i];
          runs[i][p].push_back(std::move(run));
          continue;
        }
        runs[i][p].push_back(baseline_run(problem, kin, k, planner, options, t, start));
      }
      cells[i][p] = make_cell(runs[i][p], k, name, planners[p]);
      if (progress) progress(cells[i][p]);
    }
  }

  // --- ratios to hump on the same movement, and the flat lists.
  for (size_t i = 0; i < movements.size(); ++i) {
    const BenchCell* h = bench_hump ? &cells[i][slot_of(reference)] : nullptr;
    for (size_t p = 0; p < planners.size(); ++p) {
      BenchCell& c = cells[i][p];
      if (h && h->successes > 0) {
        c.ratio_median_ms = ratio(c.solve_ms.median, h->solve_ms.median);
        c.ratio_njs = ratio(c.njs.mean, h->njs.mean);
        c.ratio_nmu = ratio(c.nmu.mean, h->nmu.mean);
        c.ratio_joint_path = ratio(c.joint_path.mean, h->joint_path.mean);
        c.ratio_hand_path = ratio(c.hand_path.mean, h->hand_path.mean);
        c.ratio_duration = ratio(c.duration.mean, h->duration.mean);
      }
      result.cells.push_back(c);
      for (BenchRun& r : runs[i][p]) result.runs.push_back(std::move(r));
    }
  }
  result.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return result;
}

}  // namespace hump
