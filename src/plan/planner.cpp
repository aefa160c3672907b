// Algorithm 1 of the paper for one movement (plan_movement). Every phase: target posture NLP →
// closed form → timing → (transport: bounce NLP when the direct movement collides) → dense
// check. The task, and the repairs that plan a movement again, are plan_task.cpp's.
#include "hump/plan/planner.hpp"

#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>

#include "hump/metrics/measures.hpp"
#include "hump/detail/bounce_posture.hpp"
#include "hump/plan/hand_posture.hpp"
#include "hump/detail/phase_check.hpp"
#include "hump/plan/target_posture.hpp"
#include "hump/detail/via_movement.hpp"
#include "hump/plan/movement_strategy.hpp"
#include "hump/trajectory/closed_forms.hpp"
#include "plan_deadline.hpp"
#include "planner_internal.hpp"

namespace hump {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// The movement's keep_upright for the object it carries, in the palm frame: the cone its axis
// keeps about world up.
std::optional<UprightConstraint> upright_of(const MovementSpec& spec, const HeldObject& held,
                                            int palm_frame) {
  if (!spec.keep_upright) return std::nullopt;
  return UprightConstraint{held.object, (held.X_PO.linear() * spec.keep_upright->axis_O).normalized(),
                           spec.keep_upright->max_tilt, palm_frame};
}

using detail::Context;
using detail::Failure;
using detail::PlanState;
namespace repair = detail::repair;
using detail::TargetChoices;
using detail::target_posture;

// One planned phase before it is stored: the closed form and its timing.
struct TimedPhase {
  std::optional<Phase> phase;
  TimingResult timing;
  bool bounce_used = false;
  PhaseCheck check;
};

// Palm pose after forward kinematics of q.
Eigen::Isometry3d palm_pose(const Context& c, const Eigen::VectorXd& q) {
  KinematicsData d = c.kin.make_data();
  c.kin.forward(q, d);
  return d.X_WF[c.kin.palm_frame()];
}

// A transport from (or to) a posture that the previous phase left nearer than a clearance of
// the transport (fingers at the object they released, the hand at a home posture the user
// gave) may be as near as it is there, and no nearer.
void leave_posture(const Context& c, ClearanceSet& cs, const Eigen::VectorXd& q) {
  KinematicsData d = c.kin.make_data();
  c.kin.forward(q, d);
  cs.limit_to(d, detail::kLeavePostureSlack);
}

// Times a phase whose shape is given as a function of its duration.
std::optional<TimingResult> time_phase(const Context& c, const std::string& name,
                                       const PhaseFactory& factory, Failure& fail) {
  TimingResult t = compute_timing(factory, c.timing, 1.0);
  if (t.status == TimingStatus::kZeroMovement) return t;
  if (!t) {
    fail = {name, FailureKind::kTiming, std::string("timing law: ") + std::string(to_string(t.status))};
    return std::nullopt;
  }
  return t;
}

// Palm speed |J(q) q̇| (m/s, exact) at `samples` + 1 instants of a phase, appended.
void append_palm_speed(const Context& c, const Phase& p, int samples, std::vector<double>& out) {
  KinematicsData d = c.kin.make_data();
  Eigen::Matrix3Xd J(3, c.robot.dof());
  JointSample s;
  const std::vector<bool> palm_chain = c.kin.frames_up_to({c.kin.key_frame(kPalm)});
  for (int i = out.empty() ? 0 : 1; i <= samples; ++i) {
    p.evaluate(p.duration() * i / samples, s);
    c.kin.forward(s.q, d, palm_chain);  // the palm's frames: all its Jacobian reads
    c.kin.key_point_jacobian(d, kPalm, J);
    out.push_back((J * s.qd).norm());
  }
}

// Hand-off timing. A transport that ends in a moving approach (ω_tar ≠ 0, α_tar = 0) has,
// by (22), q̇ ≈ ω + ½(60Δ/T − 36ω)(1 − τ)² near its end: unless T ≥ (5/3)Δ/ω the joint
// speed dips before the hand-off and the movement gets a second unit (NMU 2, seen on the
// drink pick). The palm speed also depends on the Jacobian along the way, so the rule is
// applied to what is measured: the duration is raised by 10 % steps (up to ×1.77) until
// transport and approach together have one movement unit, and only while the rate limits
// still hold. A movement that keeps two units (e.g. a large bounce) keeps its own timing.
void stretch_for_handoff(const Context& c, TimingResult& t, const PhaseFactory& of,
                         const Phase* next) {
  if (t.steps <= 0) return;
  auto units = [&](double T) {
    std::vector<double> v;
    append_palm_speed(c, of(T), 200, v);
    if (next) append_palm_speed(c, *next, 100, v);
    return count_movement_units(Eigen::Map<Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
  };
  if (units(t.final_duration) <= 1) return;
  double T = t.final_duration;
  for (int round = 0; round < 6; ++round) {
    T *= 1.1;
    const RatePeaks peaks = find_rate_peaks(of(T), t.steps * c.timing.checks_per_step);
    if ((peaks.velocity.array() > c.timing.omega_max.array()).any() ||
        (peaks.acceleration.array() > c.timing.alpha_max.array()).any())
      return;
    if (units(T) <= 1) {
      t.final_duration = T;
      t.time_step = T / t.steps;
      t.peak_velocity = peaks.velocity;
      t.peak_acceleration = peaks.acceleration;
      return;
    }
  }
}

// Dense check of of(t.final_duration); when it passes, the hand-off stretch is tried and kept
// if the stretched phase passes too (stretching a phase that collides would be wasted work).
bool check_with_handoff(const Context& c, const PhaseFactory& of, const ClearanceSet& cs,
                        const Phase* next, TimedPhase& out) {
  const int factor = std::max(10, c.settings.dense_check_factor);
  Phase p = of(out.timing.final_duration);
  out.check = check_phase(p, out.timing.steps, factor, c.kin, cs, c.robot.q_min, c.robot.q_max);
  if (!out.check.ok) return false;
  TimingResult stretched = out.timing;
  stretch_for_handoff(c, stretched, of, next);
  if (stretched.final_duration != out.timing.final_duration) {
    Phase q = of(stretched.final_duration);
    PhaseCheck check = check_phase(q, stretched.steps, factor, c.kin, cs, c.robot.q_min, c.robot.q_max);
    if (check.ok) {
      out.timing = stretched;
      out.check = check;
      p = q;
    }
  }
  out.phase = p;
  return true;
}

// How far (rad) each joint of `p` leaves the range between its start and end positions,
// sampled at `samples` + 1 instants.
Eigen::VectorXd range_overshoot(const Phase& p, int samples) {
  const JointState a = p.start_state(), b = p.end_state();
  const Eigen::VectorXd lo = a.q.cwiseMin(b.q), hi = a.q.cwiseMax(b.q);
  Eigen::VectorXd out = Eigen::VectorXd::Zero(a.q.size());
  JointSample s;
  for (int i = 1; i < samples; ++i) {
    p.evaluate(p.duration() * i / samples, s);
    out = out.cwiseMax((s.q - hi).cwiseMax(lo - s.q));
  }
  return out;
}

// A transport that starts moving (after a retreat, (29)–(31)) inherits the retreat's end
// velocity and acceleration. (22) is monotone from θ₀ to θ_tran only when they point its
// way and are small against Δθ/T: a joint that turns back, or a long transport, carries the
// ω₀T and ½α₀T² terms past its range (e.g. the fingers opened by a release, then closed
// for the move home, went below their limit). Returns the reason when the hand-off makes
// some joint overshoot by more than `tolerance` beyond what the same movement from rest does.
std::optional<std::string> handoff_overshoot(const Phase& direct, const JointState& end,
                                             double tolerance) {
  const JointState start = direct.start_state();
  if (start.qd.isZero() && start.qdd.isZero()) return std::nullopt;
  const int samples = 400;
  const Eigen::VectorXd moving = range_overshoot(direct, samples);
  const Eigen::VectorXd rest =
      range_overshoot(Phase::direct(JointState::at_rest(start.q), end, direct.duration()), samples);
  Eigen::Index k = 0;
  const double worst = (moving - rest).maxCoeff(&k);
  if (!(worst > tolerance)) return std::nullopt;
  return "hand-off: joint " + std::to_string(k) + " starts at " + std::to_string(start.qd[k]) +
         " rad/s from the previous retreat and overshoots its range by " +
         std::to_string(moving[k]) + " rad (from rest " + std::to_string(rest[k]) + " rad)";
}

// For a failed bounce: where the direct movement is last short, and how much of the
// back-and-forth term (14) is left there (s ≤ 1, 1 at τ = t_b). Near the end s → 0 with its
// first two derivatives, so a direct movement that arrives through a clearance cannot be
// cleared by any bounce (T1O2TY's place lowered 100 mm: short at τ ≈ 0.95–0.99, s < 0.5 %).
std::string late_shortfall_note(const Context& c, const Phase& direct, int steps,
                                const ClearanceSet& cs) {
  const std::optional<Shortfall> late =
      last_shortfall(direct, steps, std::max(10, c.settings.dense_check_factor), c.kin, cs);
  if (!late) return "";
  const double s = back_and_forth_shape(late->tau, c.settings.bounce_time).s;
  std::ostringstream note;
  note.precision(3);
  note << "; the direct movement is last short at tau = " << late->tau << " (" << late->pair << " "
       << -late->clearance * 1000.0 << " mm short), where the back-and-forth term is " << 100.0 * s
       << " % of its size at the bounce posture";
  if (s < 0.05)
    note << ": no bounce can clear it there, the transport arrives at its target posture "
            "through the clearance";
  return note.str();
}

// A transport through via-postures along a guide path (via_movement.hpp), densely checked.
std::optional<TimedPhase> via_transport(const Context& c, const JointState& start,
                                        const JointState& end, const ClearanceSet& cs,
                                        Failure& fail) {
  ViaRequest req;
  req.kin = &c.kin;
  req.clearances = &cs;
  req.q_min = c.robot.q_min;
  req.q_max = c.robot.q_max;
  req.limit_margin = c.settings.limit_margin;
  req.start = start;
  req.target = end;
  req.timing = c.timing;
  req.dense_check_factor = c.settings.dense_check_factor;
  ViaResult v = plan_via_movement(req);
  if (!v) {
    fail = {"transport", FailureKind::kViaPostures, v.message};
    return std::nullopt;
  }
  TimedPhase out;
  out.phase = std::move(v.phase);
  out.timing = v.timing;
  out.check = v.check;
  return out;
}

// Repair (repair_policy.hpp, 1) of a bounce whose composite failed `check`: denser
// constraints between the samples and a small margin, from the previous answer theta_b.
void tighten_for_repair(BounceSpec& spec, const PhaseCheck& check, const Eigen::VectorXd& theta_b) {
  spec.substeps = std::min(repair::kBounceMaxSubsteps, spec.substeps * repair::kBounceSubstepGrowth);
  spec.constraint_floor +=
      repair::kBounceFloorStep + std::max(0.0, -check.min_clearance) / repair::kBounceShortfallDivisor;
  if (check.limit_time) spec.keep_from_limits = true;
  spec.start_posture = theta_b;
}

// The transport: direct movement, and when it collides a bounce posture (Algorithm 1, 17–19),
// then the dense check; a dense-check failure is repaired by denser constraints and a margin.
std::optional<TimedPhase> plan_transport(const Context& c, const JointState& start,
                                         const JointState& end, MovementType type,
                                         const ClearanceSet& cs, bool avoid, const Phase* next,
                                         MovementResult& m, Failure& fail) {
  const PhaseFactory direct_of = [&](double T) { return Phase::direct(start, end, T); };
  auto timing = time_phase(c, "transport", direct_of, fail);
  if (!timing) return std::nullopt;
  TimedPhase out;
  if (timing->status == TimingStatus::kZeroMovement) {
    out.timing = *timing;
    return out;  // nothing to move
  }
  out.timing = *timing;
  const int steps = timing->steps;
  Phase direct = direct_of(timing->final_duration);
  if (auto why = handoff_overshoot(direct, end, c.settings.handoff_overshoot)) {
    fail = {"transport", FailureKind::kHandOff, *why};
    return std::nullopt;
  }
  if (check_with_handoff(c, direct_of, cs, next, out)) return out;
  const double shortfall = std::max(0.0, -out.check.min_clearance);
  if (!avoid) {
    fail = {"transport", FailureKind::kCollision,
            "direct movement fails the check and obstacle avoidance is off: " + out.check.reason};
    return std::nullopt;
  }
  if (c.via) return via_transport(c, start, end, cs, fail);
  BounceSpec spec = make_bounce_spec(c.robot, c.settings, type, start.q, steps);
  for (int attempt = 0; attempt < repair::kBounceAttempts; ++attempt) {
    bool reused = false;
    const BounceResult b = detail::solve_bounce_posture_once(c.memo, c.kin, cs, direct, spec,
                                                             c.settings.bounce_solver, reused);
    if (reused) ++m.nlps_reused;
    else m.nlps.push_back(b.record);
    if (!b) {
      fail = {"transport", FailureKind::kBouncePosture,
              std::string("no collision-free bounce posture (") + std::string(to_string(b.status)) + ")" +
                  (b.message.empty() ? "" : ": " + b.message) +
                  late_shortfall_note(c, direct, spec.steps, cs),
              shortfall};
      return std::nullopt;
    }
    // The composite changes the joint speeds: time it again with the bounce fixed.
    const Bounce bounce = b.bounce(c.settings.bounce_time);
    const PhaseFactory composite_of = [&](double T) {
      return Phase::composite(start, end, bounce, T);
    };
    auto t2 = time_phase(c, "transport", composite_of, fail);
    if (!t2) return std::nullopt;
    out.timing = *t2;
    out.bounce_used = true;
    if (check_with_handoff(c, composite_of, cs, next, out)) return out;
    // Repair (repair_policy.hpp, 1): denser constraints between the samples and a small
    // margin, from the previous answer, on the direct movement of the new duration.
    direct = direct_of(t2->final_duration);
    spec.steps = t2->steps;
    tighten_for_repair(spec, out.check, b.theta_b);
  }
  fail = {"transport", FailureKind::kBouncePosture,
          "dense check still fails after repair: " + out.check.reason, shortfall};
  return std::nullopt;
}

// A direct approach (26) or retreat (29): timed, then densely checked. `to_rest` makes either
// the rest-to-rest direct movement (22) along the same line instead: a retreat whose end
// velocity the next movement cannot take over (handoff_overshoot), an approach after a
// transport through via-postures.
std::optional<TimedPhase> plan_linear_phase(const Context& c, const std::string& name,
                                            const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                                            const ClearanceSet& cs, MovementType type,
                                            MovementResult& m, Failure& fail,
                                            bool to_rest = false) {
  const bool approach = name == "approach";
  const PhaseFactory of = [&](double T) {
    if (approach && !to_rest) return Phase::approach(q0, q1, T);
    if (to_rest) return Phase::direct(JointState::at_rest(q0), JointState::at_rest(q1), T);
    return Phase::retreat(q0, q1, T);
  };
  const auto timing = time_phase(c, name, of, fail);
  if (!timing) return std::nullopt;
  TimedPhase out;
  out.timing = *timing;
  if (timing->status == TimingStatus::kZeroMovement) return out;
  Phase p = of(timing->final_duration);
  const int factor = std::max(10, c.settings.dense_check_factor);
  out.check = check_phase(p, timing->steps, factor, c.kin, cs, c.robot.q_min, c.robot.q_max);
  if (!out.check.ok) {
    fail = {name, FailureKind::kCollision, "dense check: " + out.check.reason};
    // The straight line in joint space bends the palm path: a pair can come a little nearer
    // than at either end (seed 4242: 5 of 200 tasks by 0.05–0.9 mm). The transport's bounce
    // (14) on the same boundary states, (23), timed and checked again; its term vanishes with
    // two derivatives at both ends, so the hand-overs stay as they are. Only for a near miss,
    // on the dense solver alone with a small budget: of the 5–15 mm misses of that run none
    // cleared, and their infeasible NLPs ran 67–167 s each in IPOPT.
    const auto solved_here = std::count_if(m.nlps.begin(), m.nlps.end(), [&](const NlpRecord& r) {
      return r.name == "bounce posture" && r.phase == name;
    });
    if (!(out.check.min_clearance >= -repair::kLinearBounceShortfall) || out.check.limit_time ||
        solved_here >= repair::kLinearBounceNlps)
      return std::nullopt;
    SolverOptions solver = c.settings.bounce_solver;
    solver.backend = SolverBackend::kDense;
    solver.ipopt_fallback = false;
    solver.max_iterations = std::min(solver.max_iterations, repair::kLinearBounceIterations);
    const JointState a = p.start_state(), b = p.end_state();
    const Phase direct = Phase::direct(a, b, p.duration());
    BounceSpec spec = make_bounce_spec(c.robot, c.settings, type, a.q, timing->steps);
    std::optional<Phase> q;
    std::optional<TimingResult> t2;
    PhaseCheck check;
    // Repaired as the transport's bounce (tighten_for_repair).
    for (int attempt = 0; attempt < repair::kLinearBounceAttempts && !q; ++attempt) {
      bool reused = false;
      const BounceResult r =
          detail::solve_bounce_posture_once(c.memo, c.kin, cs, direct, spec, solver, reused);
      if (reused) {
        ++m.nlps_reused;
      } else {
        m.nlps.push_back(r.record);
        m.nlps.back().phase = name;
      }
      if (!r) {
        fail.reason += "; no bounce posture clears it (" + std::string(to_string(r.status)) + ")";
        return std::nullopt;
      }
      const Bounce bounce = r.bounce(c.settings.bounce_time);
      const PhaseFactory composite_of = [&](double T) { return Phase::composite(a, b, bounce, T); };
      Failure timing_failure;
      t2 = time_phase(c, name, composite_of, timing_failure);
      if (!t2) {
        fail.reason += "; with a bounce posture: " + timing_failure.reason;
        return std::nullopt;
      }
      const Phase candidate = composite_of(t2->final_duration);
      check = check_phase(candidate, t2->steps, factor, c.kin, cs, c.robot.q_min, c.robot.q_max);
      if (check.ok) q = candidate;
      else tighten_for_repair(spec, check, r.theta_b);
    }
    if (!q) {
      fail.reason += "; with a bounce posture: " + check.reason;
      return std::nullopt;
    }
    out.timing = *t2;
    out.check = check;
    out.bounce_used = true;
    p = *q;
  }
  out.phase = p;
  return out;
}

// Stores a timed phase in the movement with its samples and palm path.
void store_phase(const Context& c, const std::string& name, TimedPhase&& tp, double& clock,
                 MovementResult& m) {
  if (!tp.phase) return;  // zero movement: nothing to execute
  const Phase& p = *tp.phase;
  PhaseResult r{name, p, tp.timing, clock, p.sample(tp.timing.steps), {}, tp.bounce_used,
                tp.check.min_clearance, tp.check.min_pair, tp.check.max_tilt};
  KinematicsData d = c.kin.make_data();
  r.palm.resize(3, r.samples.samples());
  for (int i = 0; i < r.samples.samples(); ++i) {
    c.kin.forward(r.samples.q.col(i), d);
    r.palm.col(i) = c.kin.point(d, kPalm);
  }
  clock += p.duration();
  m.phases.push_back(std::move(r));
}

// Measures of the palm path over the phases (all, or all but the retreat), resampled at
// 1 kHz from the closed forms.
Measures movement_measures(const Context& c, const MovementResult& m, bool with_retreat) {
  std::vector<double> t;
  std::vector<Eigen::Vector3d> p;
  KinematicsData d = c.kin.make_data();
  JointSample s;
  double offset = 0.0;
  for (const PhaseResult& ph : m.phases) {
    if (!with_retreat && ph.name == "retreat") continue;
    const double T = ph.trajectory.duration();
    const int n = std::max(4, static_cast<int>(std::ceil(T * 1000.0)));
    for (int i = (t.empty() ? 0 : 1); i <= n; ++i) {
      ph.trajectory.evaluate(T * i / n, s);
      c.kin.forward(s.q, d);
      t.push_back(offset + T * i / n);
      p.push_back(c.kin.point(d, kPalm));
    }
    offset += T;
  }
  if (t.size() < 4) return {};
  Eigen::VectorXd tv = Eigen::Map<Eigen::VectorXd>(t.data(), static_cast<Eigen::Index>(t.size()));
  Eigen::Matrix3Xd pm(3, static_cast<Eigen::Index>(p.size()));
  for (size_t i = 0; i < p.size(); ++i) pm.col(static_cast<Eigen::Index>(i)) = p[i];
  return measure(HandPath(tv, pm));
}

// The robot's posture with its hand part replaced.
Eigen::VectorXd with_hand(const RobotModel& robot, Eigen::VectorXd q, const Eigen::VectorXd& hand) {
  q.tail(robot.hand_dof()) = hand;
  (void)robot;
  return q;
}

// Where a movement's phases end, from the task and the scene before it: the target frame and
// palm distance of the grasp or place, and the hand posture of each phase.
struct MovementTargets {
  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();  // target frame (pick, place)
  double palm_distance = 0.0;
  Eigen::VectorXd hand_tran, hand_app, hand_ret;
  std::optional<PowerGrasp> grasp;  // pick: the grasp that will hold the object
  const Object* object = nullptr;   // pick: the object, in the scene before the movement
};

// The grasp (pick) or the release (place) at the approach's end: what the hand holds after
// it, its upright constraint in this movement, and the scene.
struct HandChange {
  std::optional<HeldObject> held;
  std::optional<UprightConstraint> upright;
  Scene scene;
};

// One movement, planned in named steps: its targets by type, then a move's transport or a
// pick's or place's phases, the grasp or release between them, and the record at the end.
// The steps share what this holds; the task's state changes only when the movement plans.
class MovementPlanning {
 public:
  MovementPlanning(const Context& c, const MovementSpec& spec, PlanState& at, bool retreat_to_rest)
      : c_(c), spec_(spec), at_(at), retreat_to_rest_(retreat_to_rest), t0_(Clock::now()) {
    m_.name = spec.name;
    m_.type = spec.type;
    if (at.held) upright_ = upright_of(spec, *at.held, c.kin.palm_frame());
  }

  MovementResult run(double* direct_shortfall) {
    bool ok = find_targets();
    if (ok) ok = spec_.type == MovementType::kMove ? plan_move() : plan_pick_or_place();
    if (!ok && direct_shortfall) *direct_shortfall = fail_.direct_shortfall;
    return finish(ok);
  }

 private:
  // One transport target posture of a pick or place and what follows from it. kNext: another
  // transport target posture may do (a later target posture or a linear phase failed);
  // kStop: the movement fails as it is (the transport of the first choice: the repairs of
  // plan_task.cpp take it).
  enum class Outcome { kPlanned, kNext, kStop };

  bool find_targets();
  bool plan_move();
  bool plan_pick_or_place();
  Outcome plan_from(const Eigen::VectorXd& q_tran, bool first, const ClearanceSet& cs_tran,
                    const ClearanceSet& cs_app);
  HandChange hand_change(const Eigen::VectorXd& q_app) const;
  ClearanceSet clearances(TargetClearanceSpec cs) const;
  MovementResult finish(bool ok);

  const Context& c_;
  const MovementSpec& spec_;
  PlanState& at_;
  const bool retreat_to_rest_;
  const Clock::time_point t0_;
  MovementResult m_;
  Failure fail_;
  std::optional<UprightConstraint> upright_;  // of the object held at the start, if kept upright
  MovementTargets t_;
};

// The clearances of a phase while the hand holds what it held at the movement's start.
ClearanceSet MovementPlanning::clearances(TargetClearanceSpec cs) const {
  cs.obstacle_clearance = spec_.obstacle_clearance;
  if (at_.held) {
    cs.held_object = at_.held->object;
    cs.held_spheres = at_.held->spheres;
    cs.held_upright = upright_;
  }
  return make_target_clearances(c_.robot, at_.scene, cs, c_.settings);
}

// Step 1, by type: the palm poses and hands of the transport, approach and retreat ends.
bool MovementPlanning::find_targets() {
  const RobotModel& robot = c_.robot;
  if (spec_.type == MovementType::kPick) {
    t_.object = at_.scene.find_object(spec_.object);
    const GraspSpec* gs = c_.problem.find_grasp(spec_.object);
    const GraspSpec default_grasp;
    if (!t_.object) {
      fail_ = {"transport", FailureKind::kTaskInput, "no object named " + spec_.object};
      return false;
    }
    try {
      t_.grasp = plan_power_grasp(robot, grasp_width(*t_.object, gs ? *gs : default_grasp), c_.settings);
    } catch (const std::exception& e) {
      fail_ = {"approach", FailureKind::kHandPosture, e.what()};
      return false;
    }
    t_.X_WT = t_.object->X_WO * (gs ? gs->X_OG : default_grasp.X_OG);
    t_.palm_distance = t_.grasp->palm_distance;
    t_.hand_tran = spec_.approach ? t_.grasp->preshape : t_.grasp->grasp;
    t_.hand_app = t_.grasp->grasp;
    t_.hand_ret = t_.grasp->held();
  } else if (spec_.type == MovementType::kPlace) {
    if (!at_.held) {
      fail_ = {"transport", FailureKind::kTaskInput, "nothing is held to place"};
      return false;
    }
    const Target* target = at_.scene.find_target(spec_.target);
    if (!target) {
      fail_ = {"transport", FailureKind::kTaskInput, "no target named " + spec_.target};
      return false;
    }
    t_.X_WT = target->X_WT;
    t_.palm_distance = at_.held->grasp.palm_distance;
    t_.hand_tran = at_.held->grasp.held();
    t_.hand_app = at_.held->grasp.held();
    t_.hand_ret = at_.held->grasp.release;
  } else {
    t_.hand_tran = spec_.hand ? *spec_.hand : Eigen::VectorXd(at_.state.q.tail(robot.hand_dof()));
  }
  return true;
}

// Step 2, a move: one transport to a pose or a posture. The paper's target posture for a
// pose; only when the NLP finds none, those from the seeds, cheapest first, until one's
// transport plans.
bool MovementPlanning::plan_move() {
  TargetClearanceSpec move_spec;
  if (at_.held) move_spec.held_support_poses = {palm_pose(c_, at_.state.q)};
  ClearanceSet cs = clearances(move_spec);
  leave_posture(c_, cs, at_.state.q);
  if (spec_.posture) leave_posture(c_, cs, with_hand(c_.robot, *spec_.posture, t_.hand_tran));
  const auto transport_to = [&](const Eigen::VectorXd& q_tar) {
    return plan_transport(c_, at_.state, JointState::at_rest(q_tar), spec_.type, cs,
                          spec_.avoid_obstacles, nullptr, m_, fail_);
  };
  std::optional<TimedPhase> tran;
  if (spec_.posture) {
    tran = transport_to(with_hand(c_.robot, *spec_.posture, t_.hand_tran));
  } else {
    const Target* target = at_.scene.find_target(spec_.target);
    if (!target) {
      fail_ = {"transport", FailureKind::kTaskInput, "no target named " + spec_.target};
      return false;
    }
    TargetChoices choices(c_, "transport", at_.state.q, t_.hand_tran, target->X_WT, cs);
    if (const std::optional<Eigen::VectorXd> q = choices.get(0, m_, fail_)) {
      tran = transport_to(*q);
    } else {
      const Failure first = fail_;
      for (int k = 1; !tran; ++k) {
        const std::optional<Eigen::VectorXd> seeded = choices.get(k, m_, fail_);
        if (!seeded) break;
        tran = transport_to(*seeded);
      }
      if (!tran) {
        fail_ = first;
        fail_.reason += "; " + std::to_string(choices.alternatives()) +
                        " other target posture(s) from starts over the arm's redundancy, none planned";
        return false;
      }
    }
  }
  if (!tran) return false;
  store_phase(c_, "transport", std::move(*tran), at_.clock, m_);
  if (at_.held && upright_)
    m_.tilt = TiltRecord{at_.held->object, upright_->max_tilt,
                         m_.phases.empty() ? 0.0 : m_.phases.front().held_tilt};
  return true;
}

// Step 3: the grasp or the release at the approach's end, posture q_app.
HandChange MovementPlanning::hand_change(const Eigen::VectorXd& q_app) const {
  HandChange after{at_.held, upright_, at_.scene};
  if (spec_.type == MovementType::kPick) {
    HeldObject h;
    h.object = spec_.object;
    h.grasp = *t_.grasp;
    h.X_PO = palm_pose(c_, q_app).inverse() * t_.object->X_WO;
    h.spheres = cover_held_object(*t_.object, h.X_PO, c_.kin.palm_frame(), c_.robot.sphere_inflation,
                                  c_.robot.palm_sphere_radius);
    after.upright = upright_of(spec_, h, c_.kin.palm_frame());
    after.held = std::move(h);
  } else {
    const Eigen::Isometry3d X_WO = palm_pose(c_, q_app) * at_.held->X_PO;
    for (Object& o : after.scene.objects)
      if (o.name == at_.held->object) o.X_WO = X_WO;
    after.held.reset();
    after.upright.reset();
  }
  return after;
}

// Step 2, a pick or place: the target postures of each phase, in order, each from the
// previous one; the paper's transport target posture first, and when it or a phase after it
// fails, others (repair_policy.hpp, 2).
bool MovementPlanning::plan_pick_or_place() {
  const bool pick = spec_.type == MovementType::kPick;
  const Eigen::Isometry3d X_WT_tran =
      spec_.approach ? approach_start_pose(t_.X_WT, *spec_.approach) : t_.X_WT;
  TargetClearanceSpec near_target;  // clearances where the hand is at the target
  if (pick) {
    near_target.target_object = spec_.object;
    near_target.grasping_target = true;
  } else {
    near_target.held_on_support = true;
  }
  TargetClearanceSpec tran_spec;
  if (pick) tran_spec.target_object = spec_.object;
  if (!spec_.approach) tran_spec = near_target;
  // Carried from where a sideways retreat left it, to where a sideways approach starts: the
  // object may be nearer its support there than ζ.
  if (!pick)
    tran_spec.held_support_poses = {palm_pose(c_, at_.state.q),
                                    palm_pose_for_target(X_WT_tran, t_.palm_distance)};
  ClearanceSet cs_tran = clearances(tran_spec);
  leave_posture(c_, cs_tran, at_.state.q);
  const ClearanceSet cs_app = clearances(near_target);
  TargetChoices tran_choices(c_, "transport", at_.state.q, t_.hand_tran,
                             palm_pose_for_target(X_WT_tran, t_.palm_distance), cs_tran);

  Failure first_failure;
  int tried = 0;
  for (int k = 0;; ++k) {
    const std::optional<Eigen::VectorXd> q_tran = tran_choices.get(k, m_, fail_);
    if (k == 0) {
      if (q_tran) {
        const Outcome o = plan_from(*q_tran, true, cs_tran, cs_app);
        if (o == Outcome::kPlanned) return true;
        if (o == Outcome::kStop) return false;
      }
      first_failure = fail_;
      continue;
    }
    if (!q_tran) break;
    ++tried;
    if (plan_from(*q_tran, false, cs_tran, cs_app) == Outcome::kPlanned) return true;
  }
  const std::string last = fail_.reason;
  const std::string last_where = failure_where(fail_.phase, fail_.kind);
  fail_ = first_failure;
  fail_.reason += tried == 0 ? "; no other transport target posture from starts over the arm's redundancy"
                             : "; " + std::to_string(tried) +
                                   " other transport target posture(s) from starts over the arm's "
                                   "redundancy failed too, the last in " + last_where + ": " + last;
  return false;
}

// The phases of a pick or place from transport target posture q_tran; `first`: the paper's
// choice (its phases in the paper's order, the NLPs solved as the paper poses them).
MovementPlanning::Outcome MovementPlanning::plan_from(const Eigen::VectorXd& q_tran, bool first,
                                                      const ClearanceSet& cs_tran,
                                                      const ClearanceSet& cs_app) {
  const bool pick = spec_.type == MovementType::kPick;
  Eigen::VectorXd q_app = q_tran;
  if (spec_.approach) {
    auto q = target_posture(c_, "approach", q_tran, t_.hand_app,
                            palm_pose_for_target(t_.X_WT, t_.palm_distance), cs_app, m_, fail_, !first);
    if (!q) return Outcome::kNext;
    q_app = *q;
  }
  const HandChange after = hand_change(q_app);

  Eigen::VectorXd q_ret = q_app;
  std::optional<ClearanceSet> cs_ret;
  if (spec_.retreat) {
    TargetClearanceSpec ret_spec;
    if (pick) {
      ret_spec.held_object = after.held->object;
      ret_spec.held_spheres = after.held->spheres;
      ret_spec.held_upright = after.upright;
      ret_spec.held_on_support = true;  // the object leaves the table during the retreat
    } else {
      ret_spec.target_object = at_.held->object;  // just released: the fingers open around it
      ret_spec.grasping_target = true;
    }
    ret_spec.obstacle_clearance = spec_.obstacle_clearance;
    cs_ret = make_target_clearances(c_.robot, after.scene, ret_spec, c_.settings);
    auto q = target_posture(c_, "retreat", q_app, t_.hand_ret,
                            palm_pose_for_target(retreat_end_pose(t_.X_WT, *spec_.retreat), t_.palm_distance),
                            *cs_ret, m_, fail_, !first);
    if (!q) return Outcome::kNext;
    q_ret = *q;
  }

  // Time the approach first: its start velocity is the transport's end state. A transport
  // through via-postures stops before a rest-to-rest approach along the same line: its
  // last piece cannot take over the approach's speed (29) without accelerating hard, which
  // the timing law answered with transports of 14–55 s and overshoot past joint limits.
  std::optional<TimedPhase> app;
  JointState tran_end = JointState::at_rest(q_app);
  if (spec_.approach) {
    app = plan_linear_phase(c_, "approach", q_tran, q_app, cs_app, spec_.type, m_, fail_,
                            /*to_rest=*/c_.via);
    if (!app) return Outcome::kNext;
    tran_end = app->phase ? app->phase->start_state() : JointState::at_rest(q_tran);
  }
  // The retreat does not depend on the transport: for a later choice it is checked first,
  // so that a retreat that fails costs no bounce NLP (the first keeps the paper's order).
  std::optional<TimedPhase> ret;
  const auto plan_retreat = [&] {
    if (spec_.retreat)
      ret = plan_linear_phase(c_, "retreat", q_app, q_ret, *cs_ret, spec_.type, m_, fail_,
                              retreat_to_rest_);
    return !spec_.retreat || ret.has_value();
  };
  if (!first && !plan_retreat()) return Outcome::kNext;
  const Phase* next = app && app->phase ? &*app->phase : nullptr;
  auto tran = plan_transport(c_, at_.state, tran_end, spec_.type, cs_tran, spec_.avoid_obstacles,
                             next, m_, fail_);
  if (!tran) return first ? Outcome::kStop : Outcome::kNext;
  if (first && !plan_retreat()) return Outcome::kNext;
  store_phase(c_, "transport", std::move(*tran), at_.clock, m_);
  if (app) store_phase(c_, "approach", std::move(*app), at_.clock, m_);
  if (ret) store_phase(c_, "retreat", std::move(*ret), at_.clock, m_);
  // An upright object carried in the transport and approach (place) or the retreat (pick).
  const std::optional<UprightConstraint>& upright = pick ? after.upright : upright_;
  if (upright) {
    m_.tilt = TiltRecord{upright->object, upright->max_tilt, 0.0};
    for (const PhaseResult& ph : m_.phases) m_.tilt->largest = std::max(m_.tilt->largest, ph.held_tilt);
  }
  at_.held = after.held;
  at_.scene = after.scene;
  return Outcome::kPlanned;
}

// Step 4, the record: the failure, or the measures and the end state; the wall clock of the
// planning, which the measures are not part of.
MovementResult MovementPlanning::finish(bool ok) {
  if (ok) {
    m_.failure = FailureKind::kNone;
  } else {
    m_.failure = fail_.kind;
    m_.failure_phase = fail_.phase;
    m_.failure_reason = fail_.reason;
    m_.phases.clear();  // never hand out what was not fully planned and checked
  }
  m_.strategy = movement_strategy(m_);
  m_.solve_ms = ms_since(t0_);
  if (ok) {
    m_.measures = movement_measures(c_, m_, false);
    m_.measures_all_phases = movement_measures(c_, m_, true);
    m_.end_state = m_.phases.empty() ? at_.state : m_.phases.back().trajectory.end_state();
    // An approach stops (grasp or release): q̇ = q̈ = 0 exactly, not to rounding.
    if (!m_.phases.empty() && m_.phases.back().name == "approach")
      m_.end_state = JointState::at_rest(m_.end_state.q);
    at_.state = m_.end_state;
  }
  return std::move(m_);
}

}  // namespace

std::string_view to_string(MovementType type) {
  switch (type) {
    case MovementType::kMove: return "move";
    case MovementType::kPick: return "pick";
    case MovementType::kPlace: return "place";
  }
  return "?";
}

namespace detail {

MovementResult plan_movement(const Context& c, const MovementSpec& spec, PlanState& at,
                             bool retreat_to_rest, double* direct_shortfall) {
  return MovementPlanning(c, spec, at, retreat_to_rest).run(direct_shortfall);
}

}  // namespace detail

}  // namespace hump

