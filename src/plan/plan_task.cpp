// plan_task: the movements of a task in order, each planned by plan_movement (planner.cpp) and,
// when it fails, planned again by the outer layers of the repair policy (repair_policy.hpp):
// a wider transport margin, via-postures, and from rest.
#include "hump/plan/planner.hpp"

#include "plan_deadline.hpp"
#include "planner_internal.hpp"

namespace hump {

namespace {

using detail::Context;
using detail::PlanState;
namespace repair = detail::repair;
using detail::plan_movement;

// `m` planned after `earlier`, an attempt at the same movement: m's record includes what the
// earlier attempt cost (its wall clock, and its NLPs before m's own).
void include_earlier_attempt(MovementResult& m, const MovementResult& earlier) {
  m.solve_ms += earlier.solve_ms;
  m.nlps.insert(m.nlps.begin(), earlier.nlps.begin(), earlier.nlps.end());
  m.nlps_reused += earlier.nlps_reused;
}

// `m` stands, and `later`, an attempt at the same movement that did not replace it, was
// planned after it: m's record includes what the later attempt cost (its NLPs after m's own).
void include_later_attempt(MovementResult& m, const MovementResult& later) {
  m.solve_ms += later.solve_ms;
  m.nlps.insert(m.nlps.end(), later.nlps.begin(), later.nlps.end());
  m.nlps_reused += later.nlps_reused;
}

// The failure the margin and the via-postures repairs take: the transport's bounce failed.
bool bounce_failed(const MovementResult& m) { return m.failure == FailureKind::kBouncePosture; }

// Repair layer 3. A transport target posture keeps target_clearance_margin off its
// clearances, but the direct movement can still come closer on its way in, near its end
// where no bounce helps (s(τ) → 0): e.g. the obstacle study's picks, where the fingers open
// past the pre-shape before the approach closes them (the (22) hand-off into the approach's
// ω) and F3 dips 10.4 mm towards the torso. Such a failure is planned again with the
// transport's target posture kept further off, by what the direct movement lacked plus
// kMarginStep.
MovementResult plan_with_wider_margin(const Context& c, const MovementSpec& spec, PlanState& at,
                                      bool retreat_to_rest) {
  double shortfall = 0.0;
  MovementResult m = plan_movement(c, spec, at, retreat_to_rest, &shortfall);
  Context wider = c;
  for (int retry = 0; retry < repair::kMarginRetries; ++retry) {
    if (!bounce_failed(m) || !(shortfall > 0.0)) break;
    wider.transport_margin += shortfall + repair::kMarginStep;
    if (wider.transport_margin > repair::kMaxTransportMargin) break;
    MovementResult again = plan_movement(wider, spec, at, retreat_to_rest, &shortfall);
    if (again.failure == FailureKind::kTargetPosture) {
      // No target posture keeps the wider margin (scenario 158 of seed 4242: 39.7 mm): the
      // bounce's failure stands, and the via-postures (layer 4) plan at the paper's margin.
      include_later_attempt(m, again);
      break;
    }
    include_earlier_attempt(again, m);
    m = std::move(again);
  }
  return m;
}

// Repair layers 3 and 4: the movement, with a wider margin when its transport falls short
// late, and when the paper's method (and its margin retries) found no clear bounce, the same
// movement through via-postures, without solving the bounce NLPs again.
MovementResult plan_movement_repaired(const Context& c, const MovementSpec& spec, PlanState& at,
                                      bool retreat_to_rest) {
  MovementResult m = plan_with_wider_margin(c, spec, at, retreat_to_rest);
  if (!bounce_failed(m) || !c.settings.via_postures) return m;
  Context via = c;
  via.via = true;
  MovementResult again = plan_movement(via, spec, at, retreat_to_rest);
  if (again.ok()) {
    include_earlier_attempt(again, m);
    return again;
  }
  include_later_attempt(m, again);
  m.failure_reason += "; through via-postures: " + again.failure_reason;
  return m;
}

// Only a transport depends on the start's velocity: a failed target posture or linear phase
// would fail again from the same posture (to rounding), at the cost of its NLPs.
bool may_plan_from_rest(const MovementResult& m) {
  return m.failure_phase == "transport" && m.failure != FailureKind::kTargetPosture;
}

bool starts_moving(const PlanState& at) { return !(at.state.qd.isZero() && at.state.qdd.isZero()); }

// The task, movement by movement, with repair layer 5: a movement that starts moving (the
// previous retreat, (29)) and fails — a hand-off that overshoots, or anything the inherited
// velocity causes — is planned again from rest, with the previous movement's retreat ending
// at rest (a stop the paper does not make). The previous movement still ends at rest then,
// even when this one fails again: the plan handed out stops there.
class TaskPlanning {
 public:
  TaskPlanning(const Problem& problem, const Context& c) : problem_(problem), c_(c) {
    at_.state = JointState::at_rest(problem.start_posture);
    at_.scene = problem.scene;
  }

  Plan run() {
    for (const MovementSpec& spec : problem_.task) {
      MovementResult m = plan_next(spec);
      plan_.movements.push_back(std::move(m));
      if (!plan_.movements.back().ok()) break;
    }
    for (const MovementResult& m : plan_.movements) plan_.solve_ms += m.solve_ms;
    return std::move(plan_);
  }

 private:
  // The next movement of the task, and where it started from (for the one after it).
  MovementResult plan_next(const MovementSpec& spec) {
    PlanState before = at_;
    // The task ends at rest: nothing takes over the last retreat's (29) end velocity.
    const bool last = &spec == &problem_.task.back();
    const bool end_at_rest = last && !c_.settings.hand_over_at_end && spec.retreat.has_value();
    MovementResult m;
    try {  // a caller's deadline (plan_deadline.cpp): this movement fails, nothing half-made
      check_deadline();
      m = plan_one(spec, end_at_rest);
      if (!m.ok() && before_previous_ && starts_moving(before) && replan_previous_from_rest()) {
        before = at_;  // what this movement now starts from
        if (may_plan_from_rest(m)) {
          MovementResult again = plan_one(spec, end_at_rest);
          include_earlier_attempt(again, m);
          m = std::move(again);
        }
      }
    } catch (const DeadlinePassed& e) {
      m = detail::deadline_failure(spec, e);
    }
    before_previous_ = std::move(before);
    return m;
  }

  MovementResult plan_one(const MovementSpec& spec, bool end_at_rest) {
    MovementResult m = plan_movement_repaired(c_, spec, at_, end_at_rest);
    m.retreat_ends_at_rest = end_at_rest && m.ok();
    return m;
  }

  // The last movement planned again from where it started, its retreat ending at rest. When
  // it plans, it replaces the first plan of it and the task stands where it now ends.
  bool replan_previous_from_rest() {
    PlanState b = *before_previous_;
    MovementResult previous = plan_movement_repaired(
        c_, problem_.task[plan_.movements.size() - 1], b, /*retreat_to_rest=*/true);
    if (!previous.ok()) return false;
    // Its NLPs were solved in the first plan of it; this one reuses them.
    include_earlier_attempt(previous, plan_.movements.back());
    previous.retreat_ends_at_rest = true;
    plan_.movements.back() = std::move(previous);
    at_ = std::move(b);
    return true;
  }

  const Problem& problem_;
  const Context& c_;
  Plan plan_;
  PlanState at_;                            // where the task stands
  std::optional<PlanState> before_previous_;  // where the last movement planned started
};

}  // namespace

TimingOptions planner_timing_options(const RobotModel& robot, const PlannerSettings& s) {
  TimingOptions o;
  o.n_min = s.n_min;
  o.n_max = s.n_max;
  o.q_min = robot.q_min;
  o.q_max = robot.q_max;
  o.lambda = s.lambda.size() == robot.dof() ? s.lambda : Eigen::VectorXd::Ones(robot.dof());
  o.omega_max = robot.omega_max;
  o.alpha_max = robot.alpha_max;
  o.units = s.timing_units;
  o.epsilon_t = s.epsilon_t;
  return o;
}

Plan plan_task(const Problem& problem) {
  detail::NlpMemo memo;  // for the whole task: a repair may pose an earlier movement's NLPs
  const Context c{problem, problem.robot, problem.settings, Kinematics(problem.robot),
                  planner_timing_options(problem.robot, problem.settings),
                  problem.settings.target_clearance_margin, &memo};
  return TaskPlanning(problem, c).run();
}

}  // namespace hump
