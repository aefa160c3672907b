// What the planner hands out: per movement its phases (closed-form parameters, timing,
// samples, palm path), the NLPs it solved, the measures, and — when it failed — which phase,
// which NLP and why. Only trajectories that passed the planner's dense check are returned.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hump/metrics/measures.hpp"
#include "hump/plan/problem.hpp"
#include "hump/solve/solver.hpp"
#include "hump/trajectory/phase.hpp"
#include "hump/trajectory/timing.hpp"

namespace hump {

/// One NLP solve, for the record.
struct NlpRecord {
  std::string name;    ///< "target posture", "bounce posture"
  std::string phase;   ///< "transport", "approach", "retreat"
  SolveStatus status = SolveStatus::kSolverError;
  int variables = 0;
  int constraints = 0;
  int iterations = 0;
  double objective = 0.0;
  double max_violation = 0.0;
  double solve_ms = 0.0;
  SolverBackend backend = SolverBackend::kIpopt;  ///< of the last solve
  int fallbacks = 0;  ///< solves that fell back to IPOPT after the dense backend failed
};

/// One phase of a planned movement.
struct PhaseResult {
  std::string name;         ///< "transport", "approach", "retreat"
  Phase trajectory;         ///< the closed form, timed (duration = N·Δt)
  TimingResult timing;      ///< (32)–(37)
  double start_time = 0.0;  ///< s, from the start of the task
  SampledTrajectory samples;  ///< the N_steps + 1 planner samples (t from the phase start)
  Eigen::Matrix3Xd palm;      ///< palm position at each sample (m)
  bool bounce_used = false;   ///< a back-and-forth term was needed (direct movement collided)
  double min_clearance = 0.0;  ///< smallest g over the dense check (m, ≥ 0 when it passed)
  std::string min_clearance_pair;  ///< which sphere/obstacle pair it was
  /// Largest tilt of a held object kept upright, over the dense check and bounded between its
  /// samples (rad); 0 when the phase carries none.
  double held_tilt = 0.0;
};

/// A held object kept upright during a movement (GraspSpec::keep_upright).
struct TiltRecord {
  std::string object;
  double allowed = 0.0;  ///< its max_tilt (rad)
  double largest = 0.0;  ///< the largest PhaseResult::held_tilt over the movement (rad)
};

/// What stopped a movement (MovementResult::failure), or kNone when it planned.
enum class FailureKind {
  kNone,            ///< the movement planned
  kNotPlanned,      ///< not planned at all (a default MovementResult)
  kTaskInput,       ///< the task names what the scene lacks: an object, a target, a held object
  kHandPosture,     ///< no power grasp of the object
  kTargetPosture,   ///< no target posture (5)–(11) for a phase's end
  kTiming,          ///< the timing law (32)–(37) found no duration
  kHandOff,         ///< the transport cannot take over the previous retreat's end velocity
  kCollision,       ///< a dense check failed where nothing repairs it: an approach or retreat,
                    ///< or a direct transport with obstacle avoidance off
  kBouncePosture,   ///< no bounce posture (23) makes the transport pass the dense check
  kViaPostures,     ///< no transport through via-postures either
  kDeadline,        ///< the caller's deadline (PlanOptions::deadline_ms) passed
};

/// snake_case name: "none", "not_planned", "task_input", "hand_posture", "target_posture",
/// "timing", "hand_off", "collision", "bounce_posture", "via_postures", "deadline".
std::string_view to_string(FailureKind kind);

/// The result format's failure "nlp" field for a kind (docs/result-format.md): "target
/// posture", "bounce posture", "via postures", "hand posture", "timing", "hand-off"; empty for
/// the kinds that involve no NLP or step of their own (task input, collision, deadline).
std::string_view failure_nlp_field(FailureKind kind);

struct MovementResult {
  std::string name;
  MovementType type = MovementType::kMove;
  /// kNone when the movement planned; else what stopped it, with the phase and the reason.
  FailureKind failure = FailureKind::kNotPlanned;
  /// When !ok(): the failing phase ("transport", "approach", "retreat"; empty for a deadline)
  /// and the reason ("target unreachable", "no collision-free bounce posture", "dense
  /// check: …").
  std::string failure_phase;
  std::string failure_reason;
  bool ok() const { return failure == FailureKind::kNone; }
  /// The caller's deadline (PlanOptions::deadline_ms) passed while this movement was planned:
  /// status "deadline", no phases; the task stops here.
  bool deadline_passed() const { return failure == FailureKind::kDeadline; }
  /// The result format's "nlp" of the failure (failure_nlp_field).
  std::string failure_nlp() const { return std::string(failure_nlp_field(failure)); }
  /// How the transport was made: "direct", "bounce" (a bounce posture, (23)) or "via(k)"
  /// (k via-postures, docs/via-postures.md); empty for a failed movement.
  std::string strategy;
  std::vector<PhaseResult> phases;
  std::vector<NlpRecord> nlps;  ///< every NLP solved for this movement, in order
  /// NLPs posed again with inputs identical to one solved before in the task (a retry that
  /// changes nothing): their answer was reused, not solved again, and they are not in nlps.
  int nlps_reused = 0;
  double solve_ms = 0.0;   ///< wall clock of planning the movement (ms; the measures below excluded)
  /// Of the palm path (1 kHz resampling of the closed forms) over the movement's phases but
  /// its retreat: the paper's convention, where a retreat is the start of the next movement's
  /// transport ("Retreat phase"; its drink move has "NMU 0, 1 with the previous retreat").
  Measures measures;
  /// The same over every phase, retreat included.
  Measures measures_all_phases;
  JointState end_state;    ///< where the next movement starts
  /// The retreat is the rest-to-rest direct movement (22), not (29): the task ends with it
  /// (PlannerSettings::hand_over_at_end), or the next movement could not take over (29)'s end
  /// velocity (planner.cpp, handoff_overshoot).
  bool retreat_ends_at_rest = false;
  /// The upright object this movement carries, if any, and how far it tilted.
  std::optional<TiltRecord> tilt;
};

/// Where a failed movement stopped: its phase, and the NLP or step in parentheses when there
/// is one ("transport (bounce posture)", "approach").
std::string failure_where(const std::string& phase, FailureKind kind);
std::string failure_where(const MovementResult& m);
/// failure_where(m) + ": " + the reason.
std::string failure_text(const MovementResult& m);

struct Plan {
  std::vector<MovementResult> movements;
  double solve_ms = 0.0;  ///< sum of the movements' solve_ms (ms)
  bool ok() const {
    for (const auto& m : movements)
      if (!m.ok()) return false;
    return !movements.empty();
  }
};

}  // namespace hump
