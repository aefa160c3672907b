// Algorithm 1 of the paper, movement by movement. Every phase: target posture NLP → closed
// form → timing → (transport: bounce NLP when the direct movement collides) → dense check.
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

// An object in the hand: its pose in the palm frame, its grasp, its covering spheres, and
// the cone its axis keeps about world up if it is carried upright.
struct Held {
  std::string object;
  Eigen::Isometry3d X_PO = Eigen::Isometry3d::Identity();
  PowerGrasp grasp;
  std::vector<CollisionSphere> spheres;
  std::optional<UprightConstraint> upright;  // while the current movement keeps it upright
};

// The movement's keep_upright for the object it carries, in the palm frame.
std::optional<UprightConstraint> upright_of(const MovementSpec& spec, const Held& held,
                                            int palm_frame) {
  if (!spec.keep_upright) return std::nullopt;
  return UprightConstraint{held.object, (held.X_PO.linear() * spec.keep_upright->axis_O).normalized(),
                           spec.keep_upright->max_tilt, palm_frame};
}

using detail::Context;
using detail::Failure;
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
    fail = {name, "timing", std::string("timing law: ") + std::string(to_string(t.status))};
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
    fail = {"transport", "via postures", v.message};
    return std::nullopt;
  }
  TimedPhase out;
  out.phase = std::move(v.phase);
  out.timing = v.timing;
  out.check = v.check;
  return out;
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
    fail = {"transport", "hand-off", *why};
    return std::nullopt;
  }
  if (check_with_handoff(c, direct_of, cs, next, out)) return out;
  const double shortfall = std::max(0.0, -out.check.min_clearance);
  if (!avoid) {
    fail = {"transport", "", "direct movement fails the check and obstacle avoidance is off: " +
                                 out.check.reason};
    return std::nullopt;
  }
  if (c.via) return via_transport(c, start, end, cs, fail);
  BounceSpec spec = make_bounce_spec(c.robot, c.settings, type, start.q, steps);
  for (int attempt = 0; attempt < 4; ++attempt) {
    bool reused = false;
    const BounceResult b = detail::solve_bounce_posture_once(c.memo, c.kin, cs, direct, spec,
                                                             c.settings.bounce_solver, reused);
    if (reused) ++m.nlps_reused;
    else m.nlps.push_back(b.record);
    if (!b) {
      fail = {"transport", "bounce posture",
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
    // Repair: constraints between the samples (the dip between samples shrinks with the
    // square of their spacing, so ×4) and a small margin, from the previous answer, on the
    // direct movement of the new duration. Larger margins sent IPOPT to far, worse postures.
    direct = direct_of(t2->final_duration);
    spec.steps = t2->steps;
    spec.substeps = std::min(16, spec.substeps * 4);
    spec.constraint_floor += 0.002 + std::max(0.0, -out.check.min_clearance) / 16.0;
    if (out.check.limit_time) spec.keep_from_limits = true;
    spec.start_posture = b.theta_b;
  }
  fail = {"transport", "bounce posture", "dense check still fails after repair: " + out.check.reason,
          shortfall};
  return std::nullopt;
}

// A direct approach (26) or retreat (29): timed, then densely checked. A retreat `to_rest`
// is the rest-to-rest direct movement (22) instead, for when the next movement cannot take
// over (29)'s end velocity (handoff_overshoot).
std::optional<TimedPhase> plan_linear_phase(const Context& c, const std::string& name,
                                            const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                                            const ClearanceSet& cs, Failure& fail,
                                            bool to_rest = false) {
  const bool approach = name == "approach";
  const PhaseFactory of = [&](double T) {
    if (approach) return Phase::approach(q0, q1, T);
    if (to_rest) return Phase::direct(JointState::at_rest(q0), JointState::at_rest(q1), T);
    return Phase::retreat(q0, q1, T);
  };
  const auto timing = time_phase(c, name, of, fail);
  if (!timing) return std::nullopt;
  TimedPhase out;
  out.timing = *timing;
  if (timing->status == TimingStatus::kZeroMovement) return out;
  Phase p = of(timing->final_duration);
  out.check = check_phase(p, timing->steps, std::max(10, c.settings.dense_check_factor), c.kin, cs,
                          c.robot.q_min, c.robot.q_max);
  if (!out.check.ok) {
    fail = {name, "", "dense check: " + out.check.reason};
    return std::nullopt;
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

}  // namespace

std::string_view to_string(MovementType type) {
  switch (type) {
    case MovementType::kMove: return "move";
    case MovementType::kPick: return "pick";
    case MovementType::kPlace: return "place";
  }
  return "?";
}

namespace {

// Plans one movement from `state`; updates the scene and the held object on success.
MovementResult plan_movement(const Context& c, const MovementSpec& spec, JointState& state,
                             Scene& scene, std::optional<Held>& held, double& clock,
                             bool retreat_to_rest, double* direct_shortfall = nullptr) {
  const auto t0 = Clock::now();
  MovementResult m;
  m.name = spec.name;
  m.type = spec.type;
  Failure fail;
  const RobotModel& robot = c.robot;
  const PlannerSettings& s = c.settings;
  if (held) held->upright = upright_of(spec, *held, c.kin.palm_frame());
  auto finish = [&](bool ok) {
    m.ok = ok;
    if (!ok) {
      if (direct_shortfall) *direct_shortfall = fail.direct_shortfall;
      m.failure_phase = fail.phase;
      m.failure_nlp = fail.nlp;
      m.failure_reason = fail.reason;
      m.phases.clear();  // never hand out what was not fully planned and checked
    }
    m.strategy = movement_strategy(m);
    // Planning ends here; the measures describe the result and are not part of its cost.
    m.solve_ms = ms_since(t0);
    if (ok) {
      m.measures = movement_measures(c, m, false);
      m.measures_all_phases = movement_measures(c, m, true);
      m.end_state = m.phases.empty() ? state : m.phases.back().trajectory.end_state();
      // An approach stops (grasp or release): q̇ = q̈ = 0 exactly, not to rounding.
      if (!m.phases.empty() && m.phases.back().name == "approach")
        m.end_state = JointState::at_rest(m.end_state.q);
      state = m.end_state;
    }
    return m;
  };
  auto clearances = [&](TargetClearanceSpec cs) {
    cs.obstacle_clearance = spec.obstacle_clearance;
    if (held) {
      cs.held_object = held->object;
      cs.held_spheres = held->spheres;
      cs.held_upright = held->upright;
    }
    return make_target_clearances(robot, scene, cs, s);
  };

  // --- targets: the palm poses of the transport, approach and retreat ends, and the hands.
  Eigen::Isometry3d X_WT;  // target frame of the grasp or place (or move)
  double palm_distance = 0.0;
  Eigen::VectorXd hand_tran, hand_app, hand_ret;
  const Eigen::VectorXd hand_now = state.q.tail(robot.hand_dof());
  std::optional<PowerGrasp> grasp;
  const Object* object = nullptr;
  if (spec.type == MovementType::kPick) {
    object = scene.find_object(spec.object);
    const GraspSpec* gs = c.problem.find_grasp(spec.object);
    const GraspSpec default_grasp;
    if (!object) {
      fail = {"transport", "", "no object named " + spec.object};
      return finish(false);
    }
    try {
      grasp = plan_power_grasp(robot, grasp_width(*object, gs ? *gs : default_grasp), s);
    } catch (const std::exception& e) {
      fail = {"approach", "hand posture", e.what()};
      return finish(false);
    }
    X_WT = object->X_WO * (gs ? gs->X_OG : default_grasp.X_OG);
    palm_distance = grasp->palm_distance;
    hand_tran = spec.approach ? grasp->preshape : grasp->grasp;
    hand_app = grasp->grasp;
    hand_ret = grasp->held();
  } else if (spec.type == MovementType::kPlace) {
    if (!held) {
      fail = {"transport", "", "nothing is held to place"};
      return finish(false);
    }
    const Target* target = scene.find_target(spec.target);
    if (!target) {
      fail = {"transport", "", "no target named " + spec.target};
      return finish(false);
    }
    X_WT = target->X_WT;
    palm_distance = held->grasp.palm_distance;
    hand_tran = held->grasp.held();
    hand_app = held->grasp.held();
    hand_ret = held->grasp.release;
  } else {
    hand_tran = spec.hand ? *spec.hand : hand_now;
  }

  // --- move: one transport to a pose or a posture.
  if (spec.type == MovementType::kMove) {
    Eigen::VectorXd q_tar;
    TargetClearanceSpec move_spec;
    if (held) move_spec.held_support_poses = {palm_pose(c, state.q)};
    ClearanceSet cs = clearances(move_spec);
    leave_posture(c, cs, state.q);
    if (spec.posture) leave_posture(c, cs, with_hand(robot, *spec.posture, hand_tran));
    const auto moved = [&](TimedPhase&& tran) {
      store_phase(c, "transport", std::move(tran), clock, m);
      if (held && held->upright)
        m.tilt = TiltRecord{held->object, held->upright->max_tilt,
                            m.phases.empty() ? 0.0 : m.phases.front().held_tilt};
      return finish(true);
    };
    if (spec.posture) {
      q_tar = with_hand(robot, *spec.posture, hand_tran);
    } else {
      const Target* target = scene.find_target(spec.target);
      if (!target) {
        fail = {"transport", "", "no target named " + spec.target};
        return finish(false);
      }
      // The paper's target posture; only when the NLP finds none, those from the seeds,
      // cheapest first, until one's transport plans.
      TargetChoices choices(c, "transport", state.q, hand_tran, target->X_WT, cs);
      std::optional<Eigen::VectorXd> q = choices.get(0, m, fail);
      if (!q) {
        const Failure first = fail;
        for (int k = 1; (q = choices.get(k, m, fail)); ++k) {
          auto tran = plan_transport(c, state, JointState::at_rest(*q), spec.type, cs,
                                     spec.avoid_obstacles, nullptr, m, fail);
          if (!tran) continue;
          return moved(std::move(*tran));
        }
        fail = first;
        fail.reason += "; " + std::to_string(choices.alternatives()) +
                       " other target posture(s) from starts over the arm's redundancy, none planned";
        return finish(false);
      }
      q_tar = *q;
    }
    auto tran = plan_transport(c, state, JointState::at_rest(q_tar), spec.type, cs,
                               spec.avoid_obstacles, nullptr, m, fail);
    if (!tran) return finish(false);
    return moved(std::move(*tran));
  }

  // --- pick / place: target postures of each phase, in order, each from the previous one.
  const bool pick = spec.type == MovementType::kPick;
  const Eigen::Isometry3d X_WT_tran = spec.approach ? approach_start_pose(X_WT, *spec.approach) : X_WT;
  TargetClearanceSpec near_target;  // clearances where the hand is at the target
  if (pick) {
    near_target.target_object = spec.object;
    near_target.grasping_target = true;
  } else {
    near_target.held_on_support = true;
  }
  TargetClearanceSpec tran_spec;
  if (pick) tran_spec.target_object = spec.object;
  if (!spec.approach) tran_spec = near_target;
  // Carried from where a sideways retreat left it, to where a sideways approach starts: the
  // object may be nearer its support there than ζ.
  if (!pick)
    tran_spec.held_support_poses = {palm_pose(c, state.q),
                                    palm_pose_for_target(X_WT_tran, palm_distance)};
  ClearanceSet cs_tran = clearances(tran_spec);
  leave_posture(c, cs_tran, state.q);
  const ClearanceSet cs_app = clearances(near_target);
  TargetChoices tran_choices(c, "transport", state.q, hand_tran,
                             palm_pose_for_target(X_WT_tran, palm_distance), cs_tran);
  // One transport target posture and what follows from it. kNext: another transport target
  // posture may do (a later target posture or a linear phase failed); kStop: the movement
  // fails as it is (the transport of the first choice: the retries of the callers take it).
  enum class Outcome { kPlanned, kNext, kStop };
  const auto plan_from = [&](const Eigen::VectorXd& q_tran, bool first) {
    Eigen::VectorXd q_app = q_tran;
    if (spec.approach) {
      auto q = target_posture(c, "approach", q_tran, hand_app, palm_pose_for_target(X_WT, palm_distance),
                              cs_app, m, fail, !first);
      if (!q) return Outcome::kNext;
      q_app = *q;
    }

    // Grasp or release at the approach's end: the held object and the scene change.
    std::optional<Held> held_after = held;
    Scene scene_after = scene;
    if (pick) {
      Held h;
      h.object = spec.object;
      h.grasp = *grasp;
      h.X_PO = palm_pose(c, q_app).inverse() * object->X_WO;
      h.spheres = cover_held_object(*object, h.X_PO, c.kin.palm_frame(), robot.sphere_inflation,
                                    robot.palm_sphere_radius);
      h.upright = upright_of(spec, h, c.kin.palm_frame());
      held_after = h;
    } else {
      const Eigen::Isometry3d X_WO = palm_pose(c, q_app) * held->X_PO;
      for (Object& o : scene_after.objects)
        if (o.name == held->object) o.X_WO = X_WO;
      held_after.reset();
    }

    Eigen::VectorXd q_ret = q_app;
    std::optional<ClearanceSet> cs_ret;
    if (spec.retreat) {
      TargetClearanceSpec ret_spec;
      if (pick) {
        ret_spec.held_object = held_after->object;
        ret_spec.held_spheres = held_after->spheres;
        ret_spec.held_upright = held_after->upright;
        ret_spec.held_on_support = true;  // the object leaves the table during the retreat
      } else {
        ret_spec.target_object = held->object;  // just released: the fingers open around it
        ret_spec.grasping_target = true;
      }
      ret_spec.obstacle_clearance = spec.obstacle_clearance;
      cs_ret = make_target_clearances(robot, scene_after, ret_spec, s);
      auto q = target_posture(c, "retreat", q_app, hand_ret,
                              palm_pose_for_target(retreat_end_pose(X_WT, *spec.retreat), palm_distance),
                              *cs_ret, m, fail, !first);
      if (!q) return Outcome::kNext;
      q_ret = *q;
    }

    // Time the approach first: its start velocity is the transport's end state.
    std::optional<TimedPhase> app;
    JointState tran_end = JointState::at_rest(q_app);
    if (spec.approach) {
      app = plan_linear_phase(c, "approach", q_tran, q_app, cs_app, fail);
      if (!app) return Outcome::kNext;
      tran_end = app->phase ? app->phase->start_state() : JointState::at_rest(q_tran);
    }
    // The retreat does not depend on the transport: for a later choice it is checked first,
    // so that a retreat that fails costs no bounce NLP (the first keeps the paper's order).
    std::optional<TimedPhase> ret;
    const auto plan_retreat = [&] {
      if (spec.retreat) ret = plan_linear_phase(c, "retreat", q_app, q_ret, *cs_ret, fail, retreat_to_rest);
      return !spec.retreat || ret.has_value();
    };
    if (!first && !plan_retreat()) return Outcome::kNext;
    const Phase* next = app && app->phase ? &*app->phase : nullptr;
    auto tran = plan_transport(c, state, tran_end, spec.type, cs_tran, spec.avoid_obstacles, next, m,
                               fail);
    if (!tran) return first ? Outcome::kStop : Outcome::kNext;
    if (first && !plan_retreat()) return Outcome::kNext;
    store_phase(c, "transport", std::move(*tran), clock, m);
    if (app) store_phase(c, "approach", std::move(*app), clock, m);
    if (ret) store_phase(c, "retreat", std::move(*ret), clock, m);
    // An upright object carried in the transport and approach (place) or the retreat (pick).
    const std::optional<UprightConstraint>& upright = pick ? held_after->upright : held->upright;
    if (upright) {
      m.tilt = TiltRecord{upright->object, upright->max_tilt, 0.0};
      for (const PhaseResult& ph : m.phases) m.tilt->largest = std::max(m.tilt->largest, ph.held_tilt);
    }
    held = held_after;
    scene = scene_after;
    return Outcome::kPlanned;
  };

  // The paper's transport target posture first; when it or a phase after it fails, others.
  Failure first_failure;
  int tried = 0;
  for (int k = 0;; ++k) {
    const std::optional<Eigen::VectorXd> q_tran = tran_choices.get(k, m, fail);
    if (k == 0) {
      if (q_tran) {
        const Outcome o = plan_from(*q_tran, true);
        if (o == Outcome::kPlanned) return finish(true);
        if (o == Outcome::kStop) return finish(false);
      }
      first_failure = fail;
      continue;
    }
    if (!q_tran) break;
    ++tried;
    if (plan_from(*q_tran, false) == Outcome::kPlanned) return finish(true);
  }
  const std::string last = fail.reason;
  const std::string last_where = fail.phase + (fail.nlp.empty() ? "" : " (" + fail.nlp + ")");
  fail = first_failure;
  fail.reason += tried == 0 ? "; no other transport target posture from starts over the arm's redundancy"
                            : "; " + std::to_string(tried) +
                                  " other transport target posture(s) from starts over the arm's "
                                  "redundancy failed too, the last in " + last_where + ": " + last;
  return finish(false);
}

// A transport target posture keeps target_clearance_margin off its clearances, but the
// direct movement can still come closer on its way in, near its end where no bounce helps
// (s(τ) → 0): e.g. the obstacle study's picks, where the fingers open past the pre-shape
// before the approach closes them (the (22) hand-off into the approach's ω) and F3 dips
// 10.4 mm towards the torso. Such a failure is planned again with the transport's target
// posture kept further off, by what the direct movement lacked plus 2 mm, twice at most.
MovementResult plan_movement_with_margins(const Context& c, const MovementSpec& spec,
                                          JointState& state, Scene& scene,
                                          std::optional<Held>& held, double& clock,
                                          bool retreat_to_rest) {
  double shortfall = 0.0;
  MovementResult m = plan_movement(c, spec, state, scene, held, clock, retreat_to_rest, &shortfall);
  double spent_ms = m.solve_ms;
  Context wider = c;
  for (int retry = 0; retry < 2; ++retry) {
    const bool late = !m.ok && m.failure_phase == "transport" && m.failure_nlp == "bounce posture";
    if (!late || !(shortfall > 0.0)) break;
    wider.transport_margin += shortfall + 0.002;
    if (wider.transport_margin > 0.05) break;
    MovementResult again =
        plan_movement(wider, spec, state, scene, held, clock, retreat_to_rest, &shortfall);
    spent_ms += again.solve_ms;
    again.nlps.insert(again.nlps.begin(), m.nlps.begin(), m.nlps.end());
    again.nlps_reused += m.nlps_reused;
    m = std::move(again);
  }
  // The paper's method (and its margin retries) found no clear bounce: the same movement
  // through via-postures, without solving the bounce NLPs again.
  if (!m.ok && m.failure_phase == "transport" && m.failure_nlp == "bounce posture" &&
      c.settings.via_postures) {
    Context via = c;
    via.via = true;
    MovementResult again = plan_movement(via, spec, state, scene, held, clock, retreat_to_rest);
    spent_ms += again.solve_ms;
    if (again.ok) {
      again.nlps.insert(again.nlps.begin(), m.nlps.begin(), m.nlps.end());
      again.nlps_reused += m.nlps_reused;
      m = std::move(again);
    } else {
      m.nlps.insert(m.nlps.end(), again.nlps.begin(), again.nlps.end());
      m.nlps_reused += again.nlps_reused;
      m.failure_reason += "; through via-postures: " + again.failure_reason;
    }
  }
  m.solve_ms = spent_ms;
  return m;
}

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
  detail::NlpMemo memo;  // for the whole task: a retry may pose an earlier movement's NLPs
  Context c{problem, problem.robot, problem.settings, Kinematics(problem.robot),
            planner_timing_options(problem.robot, problem.settings),
            problem.settings.target_clearance_margin, &memo};
  Plan plan;
  JointState state = JointState::at_rest(problem.start_posture);
  Scene scene = problem.scene;
  std::optional<Held> held;
  double clock = 0.0;
  // What a movement started from, to plan it again with its retreat ending at rest.
  struct Before {
    JointState state;
    Scene scene;
    std::optional<Held> held;
    double clock = 0.0;
  };
  std::optional<Before> before_previous;
  for (const MovementSpec& spec : problem.task) {
    Before before{state, scene, held, clock};
    // The task ends at rest: nothing takes over the last retreat's (29) end velocity.
    const bool last = &spec == &problem.task.back();
    const bool end_at_rest = last && !c.settings.hand_over_at_end && spec.retreat.has_value();
    MovementResult m;
    try {  // a caller's deadline (plan_deadline.cpp): this movement fails, nothing half-made
      check_deadline();
      m = plan_movement_with_margins(c, spec, state, scene, held, clock, end_at_rest);
      m.retreat_ends_at_rest = end_at_rest && m.ok;
      // A movement that starts moving (the previous retreat, (29)) and fails — a hand-off that
      // overshoots, or anything the inherited velocity causes — is planned again from rest,
      // with the previous movement's retreat ending at rest (a stop the paper does not make).
      // Only a transport depends on the start's velocity: a failed target posture or linear
      // phase would fail again from the same posture (to rounding), at the cost of its NLPs.
      // The previous movement still ends at rest then: the plan handed out stops there.
      const bool from_rest_may_help =
          m.failure_phase == "transport" && m.failure_nlp != "target posture";
      if (!m.ok && before_previous && !(before.state.qd.isZero() && before.state.qdd.isZero())) {
        Before b = *before_previous;
        MovementResult previous = plan_movement_with_margins(
            c, problem.task[plan.movements.size() - 1], b.state, b.scene, b.held, b.clock, true);
        const bool replanned = previous.ok;
        if (replanned) {
          // Its NLPs were solved in the first plan of it; this one reuses them.
          MovementResult& first = plan.movements.back();
          previous.solve_ms += first.solve_ms;
          previous.nlps.insert(previous.nlps.begin(), first.nlps.begin(), first.nlps.end());
          previous.nlps_reused += first.nlps_reused;
          previous.retreat_ends_at_rest = true;
          plan.movements.back() = std::move(previous);
          state = b.state;
          scene = b.scene;
          held = b.held;
          clock = b.clock;
          before = b;  // what this movement now starts from
        }
        if (replanned && from_rest_may_help) {
          MovementResult failed = std::move(m);
          m = plan_movement_with_margins(c, spec, state, scene, held, clock, end_at_rest);
          m.retreat_ends_at_rest = end_at_rest && m.ok;
          m.solve_ms += failed.solve_ms;
          m.nlps.insert(m.nlps.begin(), failed.nlps.begin(), failed.nlps.end());
          m.nlps_reused += failed.nlps_reused;
        }
      }
    } catch (const DeadlinePassed& e) {
      m = detail::deadline_failure(spec, e);
    }
    plan.movements.push_back(std::move(m));
    before_previous = before;
    if (!plan.movements.back().ok) break;
  }
  for (const MovementResult& m : plan.movements) plan.solve_ms += m.solve_ms;
  return plan;
}

}  // namespace hump
