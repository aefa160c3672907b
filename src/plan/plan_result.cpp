// Names of a movement's failure: the enum's own (snake_case) and the result format's "nlp".
#include "hump/plan/plan_result.hpp"

namespace hump {

std::string_view to_string(FailureKind kind) {
  switch (kind) {
    case FailureKind::kNone: return "none";
    case FailureKind::kNotPlanned: return "not_planned";
    case FailureKind::kTaskInput: return "task_input";
    case FailureKind::kHandPosture: return "hand_posture";
    case FailureKind::kTargetPosture: return "target_posture";
    case FailureKind::kTiming: return "timing";
    case FailureKind::kHandOff: return "hand_off";
    case FailureKind::kCollision: return "collision";
    case FailureKind::kBouncePosture: return "bounce_posture";
    case FailureKind::kViaPostures: return "via_postures";
    case FailureKind::kDeadline: return "deadline";
  }
  return "?";
}

std::string_view failure_nlp_field(FailureKind kind) {
  switch (kind) {
    case FailureKind::kHandPosture: return "hand posture";
    case FailureKind::kTargetPosture: return "target posture";
    case FailureKind::kTiming: return "timing";
    case FailureKind::kHandOff: return "hand-off";
    case FailureKind::kBouncePosture: return "bounce posture";
    case FailureKind::kViaPostures: return "via postures";
    case FailureKind::kNone:
    case FailureKind::kNotPlanned:
    case FailureKind::kTaskInput:
    case FailureKind::kCollision:
    case FailureKind::kDeadline: return "";
  }
  return "";
}

std::string failure_where(const std::string& phase, FailureKind kind) {
  const std::string nlp(failure_nlp_field(kind));
  return phase + (nlp.empty() ? "" : " (" + nlp + ")");
}

std::string failure_where(const MovementResult& m) { return failure_where(m.failure_phase, m.failure); }

std::string failure_text(const MovementResult& m) { return failure_where(m) + ": " + m.failure_reason; }

}  // namespace hump
