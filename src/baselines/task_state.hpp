// Internal to the baselines module: the task's scene state before a movement, the phases a
// movement is planned as (palm poses, hands, intended contacts) and the state test that allows
// exactly those contacts. plan_baseline and check_baseline_result both build on it, so the
// check judges the task the planner was given. No OMPL here.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "hump/plan/hand_posture.hpp"
#include "hump/plan/problem.hpp"
#include "hump/verify/true_geometry.hpp"

namespace hump::baseline_detail {

// The scene before a movement: objects where the earlier movements left them, the one held
// (HeldObject, hand_posture.hpp; no covering spheres: the baselines use the true shapes).
struct TaskState {
  Scene scene;
  std::optional<HeldObject> held;
  // The previous movement grasped or released without a retreat: its contact goes on into
  // this movement's first phase ("lift-off" or "release"), near the start.
  std::string carry_reason;
  std::string carry_object;
};

// The state after movements 0 … movement − 1 of the task, reconstructed from the task alone: a
// picked object is held as the nominal grasp holds it (palm exactly on the grasp's palm pose),
// a placed one stands where the nominal place puts it (its grasp frame on the target).
// Throws std::invalid_argument naming the earlier movement that cannot be done.
TaskState task_state_before(const Problem& problem, int movement);

// A TrueGeometry of `state` at posture q (the held object attached).
TrueGeometry make_geometry(const Problem& problem, const TaskState& state, const Eigen::VectorXd& q);

// A contact the task intends during a phase.
struct ContactRule {
  std::string reason;  // "grasp", "lift-off", "set-down", "release", "held"
  std::string object;  // grasped / carried / released
  bool supports = false;  // the held object against the supports; else hand parts vs object
  bool at_end = false;    // its instant (reference) is the phase's end, else the phase's start
  // Only while the palm point is within the contact zone of this point (a grasp or release
  // without its own approach or retreat); empty: the whole phase.
  std::optional<Eigen::Vector3d> zone_center_W;
  std::string label() const { return reason + " " + object; }
};

// One phase: the hand while the arm moves (a hand-only segment into it first, when the hand
// is elsewhere), the arm's goal, the hand-only segment after it, the intended contacts.
struct PhaseScript {
  std::string name;  // "transport", "approach", "retreat"
  std::string label; // what the goal is, for messages: "grasp of bottle"
  Eigen::VectorXd hand;
  std::optional<Eigen::Isometry3d> X_WP;   // palm pose at the end of the arm motion
  std::optional<Eigen::VectorXd> arm;      // or the arm joints (a move to a posture)
  std::optional<Eigen::VectorXd> hand_end; // closes at a grasp
  bool contact_goal = false;  // the goal is a grasp or a place: IK polished
  std::vector<ContactRule> contacts;
};

struct MovementScript {
  std::vector<PhaseScript> phases;
  // The grasp (pick) or release (place) happens before phase `change` (== phases.size(): at
  // the movement's end); `object` is what is grasped or released.
  size_t change = 0;
  bool grasp = false, release = false;
  std::string object;
};

// The phases of `spec` from `state`, the movement starting at posture `start` (its palm is
// the centre of a carried contact's zone). Throws std::invalid_argument with the reason (no
// such object or target, nothing held to place, a grasp the hand cannot make).
MovementScript movement_script(const Problem& problem, const MovementSpec& spec,
                               const TaskState& state, const Eigen::VectorXd& start);

// The grasp: the object is held as it is now relative to the palm at posture q.
void attach(TrueGeometry& geometry, const std::string& object, const Eigen::VectorXd& q);
// The release at posture q: the object stays where the hand has it.
void detach(TrueGeometry& geometry, const Eigen::VectorXd& q);
// Distance of every hand–held-object pair at q (+∞ for the other pairs): the "held" contact's
// reference, taken where the holding begins.
std::vector<double> held_reference(TrueGeometry& geometry, const Eigen::VectorXd& q);

// The contacts of one phase resolved on the geometry's current held state: which pairs each
// covers, and how deep each pair may go under it (its floor, min(0, distance at the rule's
// contact instant)). A pair may be covered by several rules (a lift-off near the start and a
// set-down near the end of one transport).
class ContactSet {
 public:
  // `held_ref` per pair (held_reference()); `zone` the contact zone radius (m).
  ContactSet(TrueGeometry& geometry, std::vector<ContactRule> rules,
             const std::vector<double>& held_ref, double zone);

  // References of the rules whose instant is the phase's end (at_end) or start, at q.
  void set_reference(const Eigen::VectorXd& q, bool at_end);

  // The first rule that covers pair i and applies with the palm at p_W; −1: none.
  int applying(int pair, const Eigen::Vector3d& p_W) const;
  bool covered(int pair) const { return !rules_of_[static_cast<size_t>(pair)].empty(); }
  const std::vector<int>& rules_of(int pair) const { return rules_of_[static_cast<size_t>(pair)]; }
  double reference(int rule, int pair) const {
    return reference_[static_cast<size_t>(rule)][static_cast<size_t>(pair)];
  }
  double floor(int rule, int pair) const { return std::min(0.0, reference(rule, pair)); }
  const std::vector<ContactRule>& rules() const { return rules_; }
  const std::vector<int>& active_pairs() const { return active_; }
  bool any_contact() const;  // a rule other than "held"

  // Posture q valid: every active pair keeps `margin`, a pair of an applying contact its
  // floor instead. `why` (if given) receives the first pair that does not.
  bool valid(const Eigen::VectorXd& q, double margin, std::string* why = nullptr);

 private:
  bool applies(int rule, const Eigen::Vector3d& p_W) const;

  TrueGeometry& g_;
  std::vector<ContactRule> rules_;
  std::vector<std::vector<int>> rules_of_;     // per pair
  std::vector<int> active_;
  std::vector<std::vector<double>> reference_;  // per rule, per pair
  double zone_ = 0.0;
};

// The palm point of the geometry's current posture.
Eigen::Vector3d palm_point(const TrueGeometry& geometry);

}  // namespace hump::baseline_detail
