// The task as the baselines see it: the scene state after the earlier movements, each
// movement's phases with hump's palm poses and hands (plan/target_posture.hpp,
// plan/hand_posture.hpp), and the contacts a grasp or a place intends, as hump verify allows
// them (src/verify/verify.cpp). Choices: docs/baselines.md.
#include "task_state.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "hump/plan/target_posture.hpp"
#include "hump/robot/kinematics.hpp"

namespace hump::baseline_detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string movement_label(const Problem& problem, int m) {
  return "movement " + std::to_string(m) + " (" + problem.task[static_cast<size_t>(m)].name + ")";
}

// The grasp of `object`: hump's power grasp and its target frame X_WT (object × grasp offset).
PowerGrasp grasp_of(const Problem& problem, const Object& object, Eigen::Isometry3d& X_WT) {
  const GraspSpec* gs = problem.find_grasp(object.name);
  const GraspSpec none;
  const GraspSpec& g = gs ? *gs : none;
  X_WT = object.X_WO * g.X_OG;
  try {
    return plan_power_grasp(problem.robot, grasp_width(object, g), problem.settings);
  } catch (const std::exception& e) {
    throw std::invalid_argument("grasp of " + object.name + ": " + e.what());
  }
}

Eigen::Isometry3d palm_pose_at(const TrueGeometry& g) {
  return g.kinematics_data().X_WF[static_cast<size_t>(g.kinematics().palm_frame())];
}

}  // namespace

TaskState task_state_before(const Problem& problem, int movement) {
  TaskState s;
  s.scene = problem.scene;
  for (int m = 0; m < movement; ++m) {
    const MovementSpec& spec = problem.task[static_cast<size_t>(m)];
    s.carry_reason.clear();
    s.carry_object.clear();
    if (spec.type == MovementType::kPick) {
      const Object* object = s.scene.find_object(spec.object);
      if (!object) throw std::invalid_argument(movement_label(problem, m) + ": no object named " + spec.object);
      if (s.held)
        throw std::invalid_argument(movement_label(problem, m) + ": picks " + spec.object +
                                    " while holding " + s.held->object);
      Eigen::Isometry3d X_WT;
      HeldObject h;
      h.object = spec.object;
      h.grasp = grasp_of(problem, *object, X_WT);
      // The nominal grasp: the palm exactly on the grasp's palm pose.
      h.X_PO = palm_pose_for_target(X_WT, h.grasp.palm_distance).inverse() * object->X_WO;
      s.held = h;
      if (!spec.retreat) {
        s.carry_reason = "lift-off";
        s.carry_object = spec.object;
      }
    } else if (spec.type == MovementType::kPlace) {
      if (!s.held) throw std::invalid_argument(movement_label(problem, m) + ": nothing is held to place");
      const Target* target = s.scene.find_target(spec.target);
      if (!target) throw std::invalid_argument(movement_label(problem, m) + ": no target named " + spec.target);
      // The nominal place: the palm exactly on the place's palm pose.
      const Eigen::Isometry3d X_WO =
          palm_pose_for_target(target->X_WT, s.held->grasp.palm_distance) * s.held->X_PO;
      for (Object& o : s.scene.objects)
        if (o.name == s.held->object) o.X_WO = X_WO;
      if (!spec.retreat) {
        s.carry_reason = "release";
        s.carry_object = s.held->object;
      }
      s.held.reset();
    }
  }
  return s;
}

TrueGeometry make_geometry(const Problem& problem, const TaskState& state, const Eigen::VectorXd& q) {
  TrueGeometry g(problem.robot, state.scene);
  g.set_posture(q);
  if (state.held) {
    g.set_held(state.held->object, state.held->X_PO);
    g.set_posture(q);
  }
  return g;
}

MovementScript movement_script(const Problem& problem, const MovementSpec& spec,
                               const TaskState& state, const Eigen::VectorXd& start) {
  const RobotModel& robot = problem.robot;
  const int n = robot.arm_dof();
  MovementScript s;
  // A contact carried over from the previous movement: near the start's palm.
  std::vector<ContactRule> carry;
  if (!state.carry_reason.empty()) {
    const Kinematics kin(robot);
    KinematicsData data = kin.make_data();
    kin.forward(start, data);
    carry.push_back({state.carry_reason, state.carry_object, state.carry_reason == "lift-off",
                     false, data.X_WF[static_cast<size_t>(kin.palm_frame())].translation()});
  }
  const Eigen::VectorXd hand_now = start.tail(robot.hand_dof());

  if (spec.type == MovementType::kMove) {
    PhaseScript p;
    p.name = "transport";
    p.hand = hand_now;
    if (spec.hand) {
      if (spec.hand->size() != robot.hand_dof())
        throw std::invalid_argument("the movement's hand posture needs 4 joints");
      p.hand = *spec.hand;
    }
    if (spec.posture) {
      if (spec.posture->size() != robot.dof())
        throw std::invalid_argument("the movement's posture has " + std::to_string(spec.posture->size()) +
                                    " joints, the robot " + std::to_string(robot.dof()));
      p.arm = spec.posture->head(n);
      p.label = "posture";
    } else {
      const Target* t = state.scene.find_target(spec.target);
      if (!t) throw std::invalid_argument("no target named " + spec.target);
      p.X_WP = palm_pose_for_target(t->X_WT, 0.0);  // a move's target is the palm frame itself
      p.label = "target " + spec.target;
    }
    p.contacts = carry;
    s.phases.push_back(p);
    s.change = s.phases.size();
    return s;
  }

  // Pick and place: the grasp (or place) target frame, the palm distance and the hands of
  // each phase, exactly as hump's planner and verify take them.
  const bool pick = spec.type == MovementType::kPick;
  Eigen::Isometry3d X_WT;
  PowerGrasp grasp;
  Eigen::VectorXd hand_tran, hand_app, hand_ret;
  std::string what;
  if (pick) {
    if (state.held) throw std::invalid_argument("picks " + spec.object + " while holding " + state.held->object);
    const Object* object = state.scene.find_object(spec.object);
    if (!object) throw std::invalid_argument("no object named " + spec.object);
    grasp = grasp_of(problem, *object, X_WT);
    hand_tran = spec.approach ? grasp.preshape : grasp.grasp;
    hand_app = grasp.preshape;  // the arm approaches pre-shaped, then the hand closes
    hand_ret = grasp.held();
    s.object = spec.object;
    s.grasp = true;
    what = "grasp of " + spec.object;
  } else {
    if (!state.held) throw std::invalid_argument("nothing is held to place");
    const Target* t = state.scene.find_target(spec.target);
    if (!t) throw std::invalid_argument("no target named " + spec.target);
    X_WT = t->X_WT;
    grasp = state.held->grasp;
    hand_tran = grasp.held();
    hand_app = grasp.held();
    hand_ret = grasp.release;  // the hand opens at the place, then the arm retreats
    s.object = state.held->object;
    s.release = true;
    what = "placing " + s.object + " at " + spec.target;
  }
  const double d = grasp.palm_distance;
  // The contact at the grasp or the place: hand vs the object (pick), or the carried object
  // vs the supports (place, "set-down"), instant at the end of the phase that gets there.
  const ContactRule arrive{pick ? "grasp" : "set-down", s.object, !pick, true, std::nullopt};
  // And after it: the object leaves the support (pick, "lift-off"), the hand leaves the
  // object (place, "release"), instant at the start of the retreat.
  const ContactRule leave{pick ? "lift-off" : "release", s.object, pick, false, std::nullopt};

  PhaseScript tran;
  tran.name = "transport";
  tran.hand = hand_tran;
  tran.X_WP = palm_pose_for_target(spec.approach ? approach_start_pose(X_WT, *spec.approach) : X_WT, d);
  tran.label = spec.approach ? "approach start for " + what : what;
  tran.contacts = carry;
  if (!spec.approach) {
    ContactRule near = arrive;
    near.zone_center_W = tran.X_WP->translation();
    tran.contacts.push_back(near);
    tran.contact_goal = true;
  }
  s.phases.push_back(tran);
  if (spec.approach) {
    PhaseScript app;
    app.name = "approach";
    app.hand = hand_app;
    if (pick) app.hand_end = grasp.grasp;
    app.X_WP = palm_pose_for_target(X_WT, d);
    app.label = what;
    app.contacts = {arrive};
    app.contact_goal = true;
    s.phases.push_back(app);
  }
  s.change = s.phases.size();
  if (spec.retreat) {
    PhaseScript ret;
    ret.name = "retreat";
    ret.hand = hand_ret;
    ret.X_WP = palm_pose_for_target(retreat_end_pose(X_WT, *spec.retreat), d);
    ret.label = "retreat end after " + what;
    ret.contacts = {leave};
    s.phases.push_back(ret);
  }
  return s;
}

void attach(TrueGeometry& geometry, const std::string& object, const Eigen::VectorXd& q) {
  geometry.set_posture(q);
  const int i = geometry.object_index(object);
  const Eigen::Isometry3d X_PO = palm_pose_at(geometry).inverse() * geometry.object_pose(i);
  geometry.set_held(object, X_PO);
  geometry.set_posture(q);
}

void detach(TrueGeometry& geometry, const Eigen::VectorXd& q) {
  geometry.set_posture(q);
  geometry.clear_held();
  geometry.set_posture(q);
}

std::vector<double> held_reference(TrueGeometry& geometry, const Eigen::VectorXd& q) {
  std::vector<double> ref(static_cast<size_t>(geometry.pair_count()), kInf);
  if (geometry.held() < 0) return ref;
  geometry.set_posture(q);
  for (int i = 0; i < geometry.pair_count(); ++i)
    if (geometry.pair_is_grasp(i)) ref[static_cast<size_t>(i)] = geometry.pair_distance(i);
  return ref;
}

Eigen::Vector3d palm_point(const TrueGeometry& geometry) { return palm_pose_at(geometry).translation(); }

ContactSet::ContactSet(TrueGeometry& geometry, std::vector<ContactRule> rules,
                       const std::vector<double>& held_ref, double zone)
    : g_(geometry), rules_(std::move(rules)), zone_(zone) {
  const int held = g_.held();
  if (held >= 0) rules_.push_back({"held", g_.object_name(held), false, false, std::nullopt});
  const size_t pairs = static_cast<size_t>(g_.pair_count());
  rules_of_.assign(pairs, {});
  reference_.assign(rules_.size(), std::vector<double>(pairs, kInf));
  for (int i = 0; i < g_.pair_count(); ++i) {
    if (!g_.pair_active(i)) continue;
    active_.push_back(i);
    const GeometryPair& gp = g_.pair(i);
    for (size_t r = 0; r < rules_.size(); ++r) {
      const ContactRule& rule = rules_[r];
      const int o = g_.object_index(rule.object);
      bool covers = false;
      if (rule.reason == "held") {
        covers = g_.pair_is_grasp(i);
        if (covers && static_cast<size_t>(i) < held_ref.size())
          reference_[r][static_cast<size_t>(i)] = held_ref[static_cast<size_t>(i)];
      } else if (rule.supports) {
        // The carried object against a support (the table it stands on).
        covers = gp.kind == PairKind::kObjectObject && held == o && (gp.a == o || gp.b == o) &&
                 g_.is_support(gp.a == o ? gp.b : gp.a);
      } else {
        // A part of the hand against the object it grasps or releases (not held then).
        covers = gp.kind == PairKind::kRobotObject && gp.a_hand && gp.b == o && o != held;
      }
      if (covers) rules_of_[static_cast<size_t>(i)].push_back(static_cast<int>(r));
    }
  }
}

void ContactSet::set_reference(const Eigen::VectorXd& q, bool at_end) {
  g_.set_posture(q);
  for (int i : active_)
    for (int r : rules_of(i)) {
      const ContactRule& rule = rules_[static_cast<size_t>(r)];
      if (rule.reason != "held" && rule.at_end == at_end)
        reference_[static_cast<size_t>(r)][static_cast<size_t>(i)] = g_.pair_distance(i);
    }
}

bool ContactSet::applies(int rule, const Eigen::Vector3d& p_W) const {
  const ContactRule& r = rules_[static_cast<size_t>(rule)];
  return !r.zone_center_W || (p_W - *r.zone_center_W).norm() < zone_;
}

int ContactSet::applying(int pair, const Eigen::Vector3d& p_W) const {
  for (int r : rules_of(pair))
    if (applies(r, p_W)) return r;
  return -1;
}

bool ContactSet::any_contact() const {
  for (const ContactRule& r : rules_)
    if (r.reason != "held") return true;
  return false;
}

bool ContactSet::valid(const Eigen::VectorXd& q, double margin, std::string* why) {
  g_.set_posture(q);
  const Eigen::Vector3d p = palm_point(g_);
  for (int i : active_) {
    const int r = covered(i) ? applying(i, p) : -1;
    if (r < 0 && g_.pair_is_grasp(i)) continue;  // (the "held" rule always applies)
    const double need = r >= 0 ? floor(r, i) : margin;
    if (g_.pair_distance(i, need) < need) {
      if (why) {
        DistanceRecord rec;
        g_.pair_distance(i, kInf, &rec);
        char line[200];
        std::snprintf(line, sizeof line, "%s / %s %.2f mm, needs %.2f mm", rec.part.c_str(),
                      rec.other.c_str(), rec.distance * 1e3, need * 1e3);
        *why = line;
        if (r >= 0) *why += " (" + rules_[static_cast<size_t>(r)].reason + ")";
      }
      return false;
    }
  }
  return true;
}

}  // namespace hump::baseline_detail
