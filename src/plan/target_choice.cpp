// Target postures of one required palm pose: the paper's from the movement's start, then, when
// it or what follows it fails, the NLP from starts spread over the arm's redundancy.
#include <algorithm>

#include "hump/detail/target_seeds.hpp"
#include "planner_internal.hpp"

namespace hump::detail {

namespace {

// Two answers closer than this (rad, max norm) are the same posture.
constexpr double kSamePosture = 1e-3;

PlannerSettings phase_settings(const Context& c, const std::string& phase) {
  PlannerSettings s = c.settings;
  if (phase == "transport") s.target_clearance_margin = c.transport_margin;
  s.target_solver.fallback_max_iterations = kTargetFallbackIterations;
  return s;
}

// (7) from θ₀ over the arm joints, with the NLP's λ.
double target_cost(const RobotModel& robot, const PlannerSettings& s, const Eigen::VectorXd& q0,
                   const Eigen::VectorXd& q) {
  const int n = robot.arm_dof();
  const Eigen::VectorXd lambda =
      s.lambda.size() >= n ? Eigen::VectorXd(s.lambda.head(n)) : Eigen::VectorXd::Ones(n);
  return (lambda.array() * (q.head(n) - q0.head(n)).array().square()).sum();
}

// The solver of a tried alternative: dense only, on a work budget (one of several tries).
PlannerSettings alternative_settings(PlannerSettings s) {
  s.target_solver.backend = SolverBackend::kDense;
  s.target_solver.ipopt_fallback = false;
  s.target_solver.max_iterations = std::min(s.target_solver.max_iterations, kSeededSolveIterations);
  return s;
}

TargetPostureResult solve_recorded(const Context& c, const TargetPostureRequest& req,
                                   const PlannerSettings& settings, MovementResult& m) {
  bool reused = false;
  TargetPostureResult r = solve_target_posture_once(c.memo, req, settings, reused);
  if (reused) ++m.nlps_reused;
  else m.nlps.push_back(r.record);
  return r;
}

}  // namespace

namespace {

// The target-posture NLP of one phase, from `initial` (the movement's start when unset).
TargetPostureRequest target_request(const Context& c, const std::string& phase,
                                    const Eigen::VectorXd& start, const Eigen::VectorXd& hand,
                                    const Eigen::Isometry3d& X_WP, const ClearanceSet& cs,
                                    std::optional<Eigen::VectorXd> initial) {
  TargetPostureRequest req;
  req.robot = &c.robot;
  req.start = start;
  req.hand = hand;
  req.X_WP = X_WP;
  req.clearances = cs;
  req.phase = phase;
  req.initial_arm = std::move(initial);
  return req;
}

}  // namespace

std::optional<Eigen::VectorXd> target_posture(const Context& c, const std::string& phase,
                                              const Eigen::VectorXd& start,
                                              const Eigen::VectorXd& hand,
                                              const Eigen::Isometry3d& X_WP, const ClearanceSet& cs,
                                              MovementResult& m, Failure& fail,
                                              bool alternative) {
  const PlannerSettings settings =
      alternative ? alternative_settings(phase_settings(c, phase)) : phase_settings(c, phase);
  TargetPostureRequest req = target_request(c, phase, start, hand, X_WP, cs, std::nullopt);
  TargetPostureResult r = solve_recorded(c, req, settings, m);
  // IPOPT is local: a solve from the start posture may end infeasible although the pose is
  // reachable. Retry from fixed, deterministic other starts before giving up.
  const int n = c.robot.arm_dof();
  const Eigen::VectorXd mid = 0.5 * (c.robot.q_min + c.robot.q_max);
  for (const Eigen::VectorXd& alt : {Eigen::VectorXd(c.robot.home.head(n)), Eigen::VectorXd(mid.head(n))}) {
    if (r.ok() || r.status == TargetPostureStatus::kCollision) break;
    if (r.solve.iterations == 0 && r.status == TargetPostureStatus::kUnreachable) break;  // by reach
    req.initial_arm = alt;
    r = solve_recorded(c, req, settings, m);
  }
  if (!r.ok()) {
    fail = {phase, FailureKind::kTargetPosture,
            std::string("target ") + std::string(to_string(r.status)) + (r.message.empty() ? "" : ": " + r.message)};
    fail.beyond_reach = r.beyond_reach;
    return std::nullopt;
  }
  return r.posture;
}

TargetChoices::TargetChoices(const Context& c, std::string phase, Eigen::VectorXd start,
                             Eigen::VectorXd hand, const Eigen::Isometry3d& X_WP,
                             const ClearanceSet& cs)
    : c_(c), phase_(std::move(phase)), start_(std::move(start)), hand_(std::move(hand)),
      X_WP_(X_WP), cs_(cs), settings_(phase_settings(c, phase_)) {}

TargetPostureRequest TargetChoices::request(std::optional<Eigen::VectorXd> initial) const {
  return target_request(c_, phase_, start_, hand_, X_WP_, cs_, std::move(initial));
}

void TargetChoices::solve_seeds(MovementResult& m) {
  seeded_ = true;
  // Beyond the arm's reach no start helps.
  if (first_failure_.beyond_reach) return;
  const PlannerSettings s = alternative_settings(settings_);
  Eigen::VectorXd reference = start_;
  reference.tail(hand_.size()) = hand_;
  struct Answer {
    double cost;
    Eigen::VectorXd q;
  };
  std::vector<Answer> found;
  for (const Eigen::VectorXd& seed : target_posture_seeds(c_.robot, reference, X_WP_, s)) {
    // The seed is the NLP's reference θ₀ as well as its start: from the movement's start every
    // seed would fall back to the one answer nearest it. The answers are ranked by (7) from
    // the movement's start below.
    TargetPostureRequest req = request(seed);
    req.start.head(seed.size()) = seed;
    const TargetPostureResult r = solve_recorded(c_, req, s, m);
    if (!r.ok()) continue;
    const auto same = [&](const Eigen::VectorXd& q) {
      return (q - *r.posture).cwiseAbs().maxCoeff() < kSamePosture;
    };
    if (first_ && same(*first_)) continue;
    if (std::any_of(found.begin(), found.end(), [&](const Answer& a) { return same(a.q); })) continue;
    found.push_back({target_cost(c_.robot, s, start_, *r.posture), *r.posture});
  }
  std::stable_sort(found.begin(), found.end(),
                   [](const Answer& a, const Answer& b) { return a.cost < b.cost; });
  for (std::size_t k = 0; k < found.size() && static_cast<int>(k) < repair::kMaxSeededTargets; ++k)
    alternatives_.push_back(std::move(found[k].q));
}

std::optional<Eigen::VectorXd> TargetChoices::get(int k, MovementResult& m, Failure& fail) {
  if (!first_done_) {
    first_done_ = true;
    first_ = target_posture(c_, phase_, start_, hand_, X_WP_, cs_, m, first_failure_);
  }
  if (k == 0) {
    if (!first_) fail = first_failure_;
    return first_;
  }
  if (!seeded_) solve_seeds(m);
  if (k - 1 < static_cast<int>(alternatives_.size())) return alternatives_[static_cast<std::size_t>(k - 1)];
  return std::nullopt;
}

}  // namespace hump::detail
