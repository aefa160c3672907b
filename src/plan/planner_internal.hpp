// What planner.cpp and its helper files share: the task's fixed context, a movement's failure,
// where the task stands between movements, and the target postures of one required palm pose
// in the order the planner tries them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hump/plan/hand_posture.hpp"
#include "hump/plan/planner.hpp"
#include "hump/plan/target_posture.hpp"
#include "nlp_memo.hpp"
#include "repair_policy.hpp"

namespace hump::detail {

// What stays fixed while a task is planned.
struct Context {
  const Problem& problem;
  const RobotModel& robot;
  const PlannerSettings& settings;
  Kinematics kin;
  TimingOptions timing;
  /// target_clearance_margin of transport target postures (a repair raises it).
  double transport_margin = 0.0;
  /// The task's NLP answers by their inputs (never null in plan_task).
  NlpMemo* memo = nullptr;
  /// The bounce has failed for this movement: a colliding direct transport goes through
  /// via-postures instead (repair_policy.hpp).
  bool via = false;
};

// A failure of the current movement, recorded where it happened.
struct Failure {
  std::string phase;
  FailureKind kind = FailureKind::kNotPlanned;
  std::string reason;
  double direct_shortfall = 0.0;  // m: how far the direct transport fell short of a clearance
  bool beyond_reach = false;      // a target posture farther from the shoulder than the arm reaches
};

// Where the task stands between two movements: the arm's state, the scene as the movements
// so far left it, the object in the hand, and the task's clock (s).
struct PlanState {
  JointState state;
  Scene scene;
  std::optional<HeldObject> held;
  double clock = 0.0;
};

/// Plans one movement from `at`, once (the repairs that plan it again are plan_task.cpp's); on
/// success `at` is where the movement leaves the task. A retreat `retreat_to_rest` ends at rest
/// (22) instead of (29). When the movement fails, `direct_shortfall` (if given) receives how
/// far its direct transport fell short of a clearance (m).
MovementResult plan_movement(const Context& c, const MovementSpec& spec, PlanState& at,
                             bool retreat_to_rest, double* direct_shortfall = nullptr);

/// m a transport keeps inside what it has at a start or end posture nearer than a clearance
/// (ClearanceSet::limit_to): room for the interpolation and the NLPs' tolerances.
inline constexpr double kLeavePostureSlack = 5e-4;
/// Work budget of one seeded target-posture solve (dense backend, no IPOPT fallback): the
/// dense solves that found a target posture took at most ~100 iterations (`hump random`
/// seeds 4242 and 7).
inline constexpr int kSeededSolveIterations = 200;
/// IPOPT iterations when the dense backend fails a target posture: of the fallbacks of those
/// runs none found one, and each took 0.1–9 s.
inline constexpr int kTargetFallbackIterations = 100;

// The target postures of one required palm pose, in the order they are tried: first the
// paper's (the NLP from the movement's start, then from home and mid-range when that ends
// infeasible); when it fails or what follows it fails, the clean answers from
// target_posture_seeds, cheapest first (the NLP's own cost, (7) from the start).
class TargetChoices {
 public:
  TargetChoices(const Context& c, std::string phase, Eigen::VectorXd start, Eigen::VectorXd hand,
                const Eigen::Isometry3d& X_WP, const ClearanceSet& cs);
  /// The k-th choice (k = 0, 1, …), nullopt when there is none. For k = 0 a failure is in `fail`.
  std::optional<Eigen::VectorXd> get(int k, MovementResult& m, Failure& fail);
  /// Seeded answers found (after get(k ≥ 1)).
  int alternatives() const { return static_cast<int>(alternatives_.size()); }

 private:
  TargetPostureRequest request(std::optional<Eigen::VectorXd> initial) const;
  void solve_seeds(MovementResult& m);

  const Context& c_;
  std::string phase_;
  Eigen::VectorXd start_, hand_;
  Eigen::Isometry3d X_WP_;
  const ClearanceSet& cs_;
  PlannerSettings settings_;  // with this phase's margin
  bool first_done_ = false, seeded_ = false;
  std::optional<Eigen::VectorXd> first_;
  Failure first_failure_;
  std::vector<Eigen::VectorXd> alternatives_;
};

/// The paper's target posture for a required palm pose (choice 0 above), or the failure. An
/// `alternative` (a phase after a seeded choice) is solved as the seeds are: dense only, on
/// kSeededSolveIterations.
std::optional<Eigen::VectorXd> target_posture(const Context& c, const std::string& phase,
                                              const Eigen::VectorXd& start,
                                              const Eigen::VectorXd& hand,
                                              const Eigen::Isometry3d& X_WP, const ClearanceSet& cs,
                                              MovementResult& m, Failure& fail,
                                              bool alternative = false);

}  // namespace hump::detail
