// verify_plan: resample every phase's closed form, measure each instant on the true shapes and
// against the limits, check the boundaries and the final poses. The task's geometry (where the
// hand must be, what it carries, when) is worked out from the problem and the plan alone.
#include "hump/verify/verify.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "hump/plan/hand_posture.hpp"
#include "hump/plan/target_posture.hpp"
#include "hump/verify/true_geometry.hpp"

namespace hump {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Start times of consecutive phases must agree to this (s): they are sums of durations.
constexpr double kTimeGap = 1e-9;

// What a phase must end at.
struct Requirement {
  std::string label;
  std::optional<Eigen::Isometry3d> X_WP;  // required palm pose
  std::optional<Eigen::VectorXd> arm;     // required arm joints (a move to a posture)
  Eigen::VectorXd hand;                   // required hand joints
};

// A window of a phase in which some pairs may touch: hand vs `object` (grasp, release) or the
// carried object vs the supports (lift-off, set-down). Times in the phase's own clock (s).
struct Allowance {
  std::string reason;
  int object = -1;
  bool supports = false;  // held object vs supports (else: hand vs object)
  double t0 = 0.0, t1 = kInf;
  bool instant_at_end = false;  // the grasp/release instant is the phase's end (else its start)
};

// Whether a pair is one an allowance covers (in the geometry's current held state).
bool allowance_covers(const Allowance& al, const GeometryPair& gp, const TrueGeometry& geo) {
  if (al.supports)
    return gp.kind == PairKind::kObjectObject && geo.held() == al.object &&
           geo.is_support(gp.a == al.object ? gp.b : gp.a);
  return gp.kind == PairKind::kRobotObject && gp.a_hand && gp.b == al.object;
}

// Boundary state: q, q̇, q̈ at the end of the previous phase.
Jump make_jump(const std::string& where, double time, const JointState& before,
               const JointState& after) {
  Jump j;
  j.where = where;
  j.time = time;
  auto largest = [](const Eigen::VectorXd& a, const Eigen::VectorXd& b, double& value, int& joint) {
    value = 0.0;
    joint = -1;
    for (Eigen::Index k = 0; k < a.size(); ++k) {
      const double d = std::abs(a[k] - b[k]);
      if (d > value || std::isnan(d)) {
        value = std::isnan(d) ? kInf : d;
        joint = static_cast<int>(k);
      }
    }
  };
  largest(before.q, after.q, j.position, j.position_joint);
  largest(before.qd, after.qd, j.velocity, j.velocity_joint);
  largest(before.qdd, after.qdd, j.acceleration, j.acceleration_joint);
  // Distance from rest on either side: the larger of |before| and |after| per joint.
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(before.q.size());
  const Eigen::VectorXd qd = before.qd.cwiseAbs().cwiseMax(after.qd.cwiseAbs());
  const Eigen::VectorXd qdd = before.qdd.cwiseAbs().cwiseMax(after.qdd.cwiseAbs());
  largest(qd, zero, j.rest_velocity, j.rest_velocity_joint);
  largest(qdd, zero, j.rest_acceleration, j.rest_acceleration_joint);
  return j;
}

// Every boundary is continuous in q, q̇, q̈; a stop is moreover at rest on both sides (a
// velocity or acceleration that changes there is a jump in acceleration or unbounded jerk).
void judge_jump(Jump& j, const VerifyOptions& o) {
  const bool at_stop = !j.stop.empty() && j.stop != "hand-over";
  j.violation = j.position > o.position_jump || std::abs(j.time_gap) > kTimeGap ||
                j.velocity > o.velocity_jump || j.acceleration > o.acceleration_jump ||
                (at_stop && (j.rest_velocity > o.stop_velocity ||
                             j.rest_acceleration > o.stop_acceleration));
}

bool finite_options(const VerifyOptions& o) {
  for (double v : {o.sample_period, o.distance_tolerance, o.position_slack, o.velocity_slack,
                   o.acceleration_slack, o.position_jump, o.velocity_jump, o.acceleration_jump,
                   o.stop_velocity, o.stop_acceleration,
                   o.position_slack_pose, o.orientation_slack_pose, o.posture_tolerance,
                   o.contact_window, o.contact_depth_slack, o.max_contact_depth, o.tilt_slack})
    if (!std::isfinite(v)) return false;
  return o.sample_period >= 1e-5 && o.position_slack >= 0.0 && o.velocity_slack >= 0.0 &&
         o.acceleration_slack >= 0.0 && o.position_jump >= 0.0 && o.velocity_jump >= 0.0 &&
         o.acceleration_jump >= 0.0 && o.stop_velocity >= 0.0 && o.stop_acceleration >= 0.0 &&
         o.contact_window >= 0.0 && o.posture_tolerance >= 0.0 &&
         o.contact_depth_slack >= 0.0 && o.max_contact_depth >= 0.0 && o.tilt_slack >= 0.0 &&
         o.exact_below > o.distance_tolerance;  // NaN fails too
}

// The phase names a movement may have, in order.
std::vector<std::string> expected_phases(const MovementSpec& spec) {
  std::vector<std::string> out = {"transport"};
  if (spec.type != MovementType::kMove) {
    if (spec.approach) out.push_back("approach");
    if (spec.retreat) out.push_back("retreat");
  }
  return out;
}

// The required end of each phase of a movement, from the task and the scene's current state.
// Fills `grasp` for a pick. Throws what the grasp computation throws.
std::vector<std::pair<std::string, Requirement>> requirements(const Problem& problem,
                                                              const MovementSpec& spec,
                                                              const Scene& scene,
                                                              const Eigen::VectorXd& q_now,
                                                              const std::optional<HeldObject>& held,
                                                              std::optional<PowerGrasp>& grasp) {
  const RobotModel& robot = problem.robot;
  const Eigen::VectorXd hand_now = q_now.tail(robot.hand_dof());
  std::vector<std::pair<std::string, Requirement>> out;
  if (spec.type == MovementType::kMove) {
    Requirement r;
    r.hand = spec.hand ? *spec.hand : hand_now;
    if (spec.posture) {
      r.label = "posture";
      r.arm = spec.posture->head(robot.arm_dof());
    } else {
      const Target* t = scene.find_target(spec.target);
      if (!t) throw std::invalid_argument("no target named " + spec.target);
      r.label = "target " + spec.target;
      r.X_WP = palm_pose_for_target(t->X_WT, 0.0);
    }
    out.emplace_back("transport", r);
    return out;
  }
  Eigen::Isometry3d X_WT;
  double palm_distance = 0.0;
  Eigen::VectorXd hand_tran, hand_app, hand_ret;
  std::string what;
  if (spec.type == MovementType::kPick) {
    const Object* object = scene.find_object(spec.object);
    if (!object) throw std::invalid_argument("no object named " + spec.object);
    const GraspSpec* gs = problem.find_grasp(spec.object);
    const GraspSpec none;
    grasp = plan_power_grasp(robot, grasp_width(*object, gs ? *gs : none), problem.settings);
    X_WT = object->X_WO * (gs ? gs->X_OG : none.X_OG);
    palm_distance = grasp->palm_distance;
    hand_tran = spec.approach ? grasp->preshape : grasp->grasp;
    hand_app = grasp->grasp;
    hand_ret = grasp->held();
    what = "grasp of " + spec.object;
  } else {
    if (!held) throw std::invalid_argument("nothing is held to place");
    const Target* t = scene.find_target(spec.target);
    if (!t) throw std::invalid_argument("no target named " + spec.target);
    X_WT = t->X_WT;
    palm_distance = held->grasp.palm_distance;
    hand_tran = held->grasp.held();
    hand_app = held->grasp.held();
    hand_ret = held->grasp.release;
    what = "placing " + held->object + " at " + spec.target;
  }
  Requirement tran;
  tran.hand = hand_tran;
  tran.label = spec.approach ? "approach start for " + what : what;
  tran.X_WP = palm_pose_for_target(spec.approach ? approach_start_pose(X_WT, *spec.approach) : X_WT,
                                   palm_distance);
  out.emplace_back("transport", tran);
  if (spec.approach) {
    Requirement app;
    app.hand = hand_app;
    app.label = what;
    app.X_WP = palm_pose_for_target(X_WT, palm_distance);
    out.emplace_back("approach", app);
  }
  if (spec.retreat) {
    Requirement ret;
    ret.hand = hand_ret;
    ret.label = "retreat end after " + what;
    ret.X_WP = palm_pose_for_target(retreat_end_pose(X_WT, *spec.retreat), palm_distance);
    out.emplace_back("retreat", ret);
  }
  return out;
}

PoseCheck check_pose(const Requirement& r, const Eigen::VectorXd& q, const Eigen::Isometry3d& X_WP,
                     const Problem& problem, const VerifyOptions& o) {
  PoseCheck c;
  c.target = r.label;
  const int n = problem.robot.arm_dof();
  c.posture_error = r.hand.size() == 0
                        ? 0.0
                        : (q.tail(problem.robot.hand_dof()) - r.hand).cwiseAbs().maxCoeff();
  if (r.arm) c.posture_error = std::max(c.posture_error, (q.head(n) - *r.arm).cwiseAbs().maxCoeff());
  if (r.X_WP) {
    c.has_pose = true;
    const Eigen::Matrix3d R = X_WP.linear(), Rt = r.X_WP->linear();
    c.position_error = (X_WP.translation() - r.X_WP->translation()).norm();
    c.orientation_error = (R.col(0) - Rt.col(0)).squaredNorm() + (R.col(2) - Rt.col(2)).squaredNorm();
    c.angle_error = Eigen::AngleAxisd(Rt.transpose() * R).angle();
  }
  const PlannerSettings& s = problem.settings;
  c.violation = !(c.posture_error <= o.posture_tolerance) ||
                !(c.position_error <= s.position_tolerance + o.position_slack_pose) ||
                !(c.orientation_error <= s.orientation_tolerance + o.orientation_slack_pose);
  return c;
}

ObstacleDistance obstacle_row(const std::string& name) {
  ObstacleDistance d;
  d.obstacle = name;
  return d;
}

IntendedContact contact_row(const std::string& reason, const std::string& part,
                            const std::string& other) {
  IntendedContact c;
  c.reason = reason;
  c.part = part;
  c.other = other;
  return c;
}

// The limits of one phase, updated sample by sample.
struct LimitTracker {
  LimitViolation v[3];  // position, velocity, acceleration
  explicit LimitTracker() {
    v[0].kind = "position";
    v[1].kind = "velocity";
    v[2].kind = "acceleration";
  }
  // Excess of a value over [lo, hi] (≤ 0 inside); NaN counts as infinitely far out.
  static double excess(double x, double lo, double hi) {
    if (std::isnan(x)) return kInf;
    return std::max(lo - x, x - hi);
  }
  double worst[3] = {-kInf, -kInf, -kInf};
  void add(int kind, int joint, double x, double lo, double hi, double slack, double t) {
    const double e = excess(x, lo, hi);
    if (e <= slack) return;
    LimitViolation& r = v[kind];
    ++r.samples;
    if (e > worst[kind]) {
      worst[kind] = e;
      r.joint = joint;
      r.value = x;
      r.limit = x < lo ? lo : hi;
      r.time = t;
    }
  }
};

}  // namespace

bool PhaseReport::clean() const {
  if (entry.violation || pose.violation || !limits.empty()) return false;
  if (tilt && tilt->violation) return false;
  for (const ObstacleDistance& d : distances)
    if (d.violation) return false;
  for (const IntendedContact& c : contacts)
    if (c.violation) return false;
  return true;
}

bool MovementReport::clean() const {
  for (const PhaseReport& p : phases)
    if (!p.clean()) return false;
  return true;
}

bool VerifyReport::clean() const {
  for (const MovementReport& m : movements)
    if (!m.clean()) return false;
  return !task_end.violation;
}

std::optional<PlanMismatch> find_plan_mismatch(const Problem& problem, const Plan& plan) {
  const auto& task = problem.task;
  if (plan.movements.size() > task.size())
    return PlanMismatch{"movements", "found " + std::to_string(plan.movements.size()) +
                                         " movements, expected at most the task's " +
                                         std::to_string(task.size())};
  bool all_ok = true;
  for (size_t i = 0; i < plan.movements.size(); ++i) {
    const MovementResult& m = plan.movements[i];
    const MovementSpec& spec = task[i];
    const std::string field = "movements[" + std::to_string(i) + "]";
    if (m.name != spec.name)
      return PlanMismatch{field + ".name", "found \"" + m.name + "\", expected the task's \"" +
                                               spec.name + "\""};
    if (m.type != spec.type)
      return PlanMismatch{field + ".type", std::string("found ") + std::string(to_string(m.type)) +
                                               ", expected the task's " + std::string(to_string(spec.type))};
    if (!m.ok()) {
      all_ok = false;
      if (i + 1 != plan.movements.size())
        return PlanMismatch{field + ".status", "a failed movement is followed by others"};
      continue;
    }
    // Phase names: a subsequence of the movement's phases, in order.
    const std::vector<std::string> names = expected_phases(spec);
    size_t next = 0;
    for (size_t j = 0; j < m.phases.size(); ++j) {
      const std::string pf = field + ".phases[" + std::to_string(j) + "]";
      while (next < names.size() && names[next] != m.phases[j].name) ++next;
      if (next == names.size())
        return PlanMismatch{pf + ".name", "found \"" + m.phases[j].name +
                                              "\", not a phase of this " + std::string(to_string(spec.type)) +
                                              " (or out of order)"};
      ++next;
      const double T = m.phases[j].trajectory.duration();
      if (!(T > 0.0 && T <= kMaxVerifyPhaseDuration))
        return PlanMismatch{pf + ".duration", "found " + std::to_string(T) +
                                                  " s, expected a duration in (0, " +
                                                  std::to_string(kMaxVerifyPhaseDuration) + "] s"};
      if (m.phases[j].trajectory.dof() != problem.robot.dof())
        return PlanMismatch{pf, "phase of " + std::to_string(m.phases[j].trajectory.dof()) +
                                    " joints, expected the robot's " +
                                    std::to_string(problem.robot.dof())};
    }
  }
  if (all_ok && plan.movements.size() < task.size())
    return PlanMismatch{"movements", "found " + std::to_string(plan.movements.size()) +
                                         " movements, all ok, but the task has " +
                                         std::to_string(task.size())};
  return std::nullopt;
}

VerifyReport verify_plan(const Problem& problem, const Plan& plan, const VerifyOptions& options) {
  const auto t_start = std::chrono::steady_clock::now();
  if (!finite_options(options)) throw std::invalid_argument("verify_plan: invalid VerifyOptions");
  if (const auto mismatch = find_plan_mismatch(problem, plan))
    throw std::invalid_argument("verify_plan: the plan does not belong to the problem: " +
                                mismatch->field + ": " + mismatch->message);
  const RobotModel& robot = problem.robot;
  const int dof = robot.dof();
  if (problem.start_posture.size() != dof)
    throw std::invalid_argument("verify_plan: start posture of the wrong size");

  VerifyReport report;
  report.scenario = problem.source;
  report.options = options;
  TrueGeometry geo(robot, problem.scene);
  const int palm_frame = geo.kinematics().palm_frame();
  Scene scene = problem.scene;  // object poses change when objects are placed
  std::optional<HeldObject> held;
  DistanceRecord scratch;

  JointState prev = JointState::at_rest(problem.start_posture);
  std::string prev_label = "task start";
  std::string prev_stop;   // the previous boundary is a deliberate stop
  double clock = 0.0;      // s, end of the previous phase
  // Contact allowances carried into the next movement's first phase (a grasp or release
  // without its own retreat).
  std::vector<Allowance> carry;
  std::vector<double> held_ref;  // per pair: distance at the grasp instant (grasp pairs)
  JointSample s;

  for (size_t mi = 0; mi < plan.movements.size(); ++mi) {
    const MovementResult& m = plan.movements[mi];
    const MovementSpec& spec = problem.task[mi];
    MovementReport mr;
    mr.name = m.name;
    mr.type = m.type;
    if (!m.ok()) {
      mr.planned = false;
      mr.failure = m.failure_phase + " (" + m.failure_nlp() + "): " + m.failure_reason;
      report.movements.push_back(std::move(mr));
      break;
    }
    std::optional<PowerGrasp> grasp;
    std::vector<std::pair<std::string, Requirement>> reqs;
    std::string req_error;
    try {
      reqs = requirements(problem, spec, scene, prev.q, held, grasp);
    } catch (const std::exception& e) {
      req_error = e.what();
    }
    // The grasp (pick) or release (place) happens at the end of the last phase before the
    // retreat; `change` is the index of the first phase after it.
    const bool pick = m.type == MovementType::kPick, place = m.type == MovementType::kPlace;
    size_t change = m.phases.size();
    for (size_t j = 0; j < m.phases.size(); ++j)
      if (m.phases[j].name == "retreat") {
        change = j;
        break;
      }
    const int object = pick ? geo.object_index(spec.object) : place && held ? geo.object_index(held->object) : -1;

    for (size_t j = 0; j <= m.phases.size(); ++j) {
      // The grasp or the release, at the boundary before phase `change`.
      if (j == change && (pick || place) && object >= 0) {
        geo.set_posture(prev.q);
        const Eigen::Isometry3d X_WP = geo.kinematics_data().X_WF[palm_frame];
        if (pick) {
          const Eigen::Isometry3d X_WO = geo.object_pose(object);
          const Eigen::Isometry3d X_PO = X_WP.inverse() * X_WO;
          geo.set_held(spec.object, X_PO);
          held = HeldObject{spec.object, X_PO, grasp ? *grasp : PowerGrasp{}, {}};
          // The grasp as it is at its instant: the reference of the "held" contacts.
          held_ref.assign(geo.pair_count(), kInf);
          for (int i = 0; i < geo.pair_count(); ++i)
            if (geo.pair_is_grasp(i)) held_ref[i] = geo.pair_distance(i);
        } else {
          geo.clear_held();
          for (Object& o : scene.objects)
            if (o.name == held->object) o.X_WO = geo.object_pose(object);
          held.reset();
        }
        prev_stop = pick ? "grasp" : "release";
        const std::string reason = pick ? "lift-off" : "release";
        if (j < m.phases.size()) {
          // handled below with the phase's own allowances
        } else {
          carry.push_back({reason, object, pick, 0.0, options.contact_window, false});
        }
      }
      if (j == m.phases.size()) break;
      const PhaseResult& ph = m.phases[j];
      const Phase& phase = ph.trajectory;
      const double T = phase.duration();
      PhaseReport pr;
      pr.name = ph.name;
      pr.kind = std::string(to_string(phase.kind()));
      pr.start_time = ph.start_time;
      pr.duration = T;
      pr.held = geo.held() >= 0 ? geo.object_name(geo.held()) : "";

      // Entry boundary.
      const std::string here = m.name + ": " + ph.name;
      pr.entry = make_jump(prev_label + " -> " + here, ph.start_time, prev, phase.start_state());
      pr.entry.time_gap = ph.start_time - clock;
      pr.entry.stop = prev_stop;
      judge_jump(pr.entry, options);

      // Allowances of this phase.
      std::vector<Allowance> allow = std::move(carry);
      carry.clear();
      if ((pick || place) && object >= 0) {
        const bool last_before = j + 1 == change;
        if (last_before) {
          const double t0 = ph.name == "approach" ? 0.0 : std::max(0.0, T - options.contact_window);
          if (pick) allow.push_back({"grasp", object, false, t0, kInf, true});
          else allow.push_back({"set-down", object, true, t0, kInf, true});
        }
        if (j == change) {
          const double t1 = ph.name == "retreat" ? kInf : options.contact_window;
          if (pick) allow.push_back({"lift-off", object, true, 0.0, t1, false});
          else allow.push_back({"release", object, false, 0.0, t1, false});
        }
      }

      // Rows: one per scene object not carried, one per body part, and "self".
      const int n_obj = geo.object_count();
      std::vector<int> row_of_object(n_obj, -1);
      for (int o = 0; o < n_obj; ++o) {
        if (o == geo.held()) continue;
        row_of_object[o] = static_cast<int>(pr.distances.size());
        pr.distances.push_back(obstacle_row(geo.object_name(o)));
      }
      std::vector<int> row_of_body(geo.body_count());
      for (int b = 0; b < geo.body_count(); ++b) {
        row_of_body[b] = static_cast<int>(pr.distances.size());
        pr.distances.push_back(obstacle_row(robot.shapes.body[b].name));
      }
      const int self_row = static_cast<int>(pr.distances.size());
      pr.distances.push_back(obstacle_row("self"));
      // Contact records: one per allowance, and one for the carried object in the hand.
      for (const Allowance& a : allow)
        pr.contacts.push_back(contact_row(a.reason, a.supports ? "held:" + geo.object_name(a.object) : "hand",
                                          a.supports ? "support" : geo.object_name(a.object)));
      const int held_contact = static_cast<int>(pr.contacts.size());
      if (geo.held() >= 0) pr.contacts.push_back(contact_row("held", "hand", geo.object_name(geo.held())));

      // Each pair's distance at its contact instant: what the contact may reach, no deeper.
      std::vector<double> ref(geo.pair_count(), kInf);
      for (const Allowance& a : allow) {
        geo.set_posture(a.instant_at_end ? phase.end_state().q : phase.start_state().q);
        for (int i = 0; i < geo.pair_count(); ++i)
          if (geo.pair_active(i) && allowance_covers(a, geo.pair(i), geo)) ref[i] = geo.pair_distance(i);
      }
      if (geo.held() >= 0)
        for (int i = 0; i < geo.pair_count(); ++i)
          if (geo.pair_is_grasp(i) && i < static_cast<int>(held_ref.size())) ref[i] = held_ref[i];
      for (size_t a = 0; a <= allow.size() && a < pr.contacts.size(); ++a)
        for (int i = 0; i < geo.pair_count(); ++i) {
          const bool mine = a < allow.size() ? geo.pair_active(i) && allowance_covers(allow[a], geo.pair(i), geo)
                                             : geo.pair_is_grasp(i);
          if (mine) pr.contacts[a].reference = std::min(pr.contacts[a].reference, ref[i]);
        }

      // The carried object's upright cone, if the scenario keeps it upright.
      std::optional<KeepUpright> upright;
      if (geo.held() >= 0 && spec.keep_upright) {
        upright = spec.keep_upright;
        pr.tilt = TiltCheck{geo.object_name(geo.held()), upright->max_tilt, 0.0, ph.start_time, false};
      }

      // Sampling.
      const int n = std::max(1, static_cast<int>(std::ceil(T / options.sample_period - 1e-9)));
      pr.samples = n + 1;
      LimitTracker limits;
      for (int k = 0; k <= n; ++k) {
        const double t = T * k / n;
        const double t_task = ph.start_time + t;
        phase.evaluate(t, s);
        for (int q = 0; q < dof; ++q) {
          limits.add(0, q, s.q[q], robot.q_min[q], robot.q_max[q], options.position_slack, t_task);
          limits.add(1, q, s.qd[q], -robot.omega_max[q], robot.omega_max[q], options.velocity_slack, t_task);
          limits.add(2, q, s.qdd[q], -robot.alpha_max[q], robot.alpha_max[q], options.acceleration_slack, t_task);
          pr.peak_velocity_ratio = std::max(pr.peak_velocity_ratio, std::abs(s.qd[q]) / robot.omega_max[q]);
          pr.peak_acceleration_ratio = std::max(pr.peak_acceleration_ratio, std::abs(s.qdd[q]) / robot.alpha_max[q]);
        }
        if (!s.q.allFinite()) continue;  // reported as a limit violation
        geo.set_posture(s.q);
        if (upright) {
          const Eigen::Vector3d axis_W = geo.object_pose(geo.held()).linear() * upright->axis_O;
          const double tilt = std::acos(std::clamp(axis_W.normalized().z(), -1.0, 1.0));
          if (tilt > pr.tilt->largest) {
            pr.tilt->largest = tilt;
            pr.tilt->time = t_task;
          }
        }
        for (int i = 0; i < geo.pair_count(); ++i) {
          if (!geo.pair_active(i)) continue;
          const GeometryPair& gp = geo.pair(i);
          // Which record this pair feeds: an intended contact, or an obstacle row.
          double* best = nullptr;
          int contact = -1, row = -1;
          if (geo.pair_is_grasp(i)) {
            contact = held_contact;
          } else {
            for (size_t a = 0; a < allow.size(); ++a) {
              const Allowance& al = allow[a];
              if (t < al.t0 || t > al.t1) continue;
              if (allowance_covers(al, gp, geo)) {
                contact = static_cast<int>(a);
                break;
              }
            }
          }
          if (contact < 0) {
            switch (gp.kind) {
              case PairKind::kRobotObject: row = gp.b == geo.held() ? self_row : row_of_object[gp.b]; break;
              case PairKind::kRobotBody: row = row_of_body[gp.b]; break;
              case PairKind::kRobotSelf: row = self_row; break;
              case PairKind::kObjectObject: row = row_of_object[gp.a == geo.held() ? gp.b : gp.a]; break;
              case PairKind::kObjectBody: row = row_of_body[gp.b]; break;
            }
            if (row < 0) continue;
            best = &pr.distances[row].distance;
          } else {
            best = &pr.contacts[contact].distance;
          }
          // A contact pair is needed exactly where it is closer than its instant's depth too.
          const double floor = contact >= 0 ? std::min(ref[i], 0.0) : -kInf;
          const double skip = std::min(std::max(*best, floor), options.exact_below);
          scratch.pair = -1;
          const double d = geo.pair_distance(i, skip, &scratch);
          if (scratch.pair != i) {  // bounded, not evaluated: the bound stands for a row never nearer
            if (!(d < *best)) continue;
            scratch.part = gp.a_name;
            scratch.other = gp.b_name;
            scratch.depth_exact = true;
          }
          if (contact >= 0) {
            IntendedContact& c = pr.contacts[contact];
            if (floor - d > c.excess) {
              c.excess = floor - d;
              c.excess_part = scratch.part;
              c.excess_time = t_task;
              c.excess_distance = d;
              c.excess_reference = ref[i];
            }
            if (!(d < *best)) continue;
            c.distance = d;
            c.time = t_task;
            if (c.reason == "held" || !allow[contact].supports) c.part = scratch.part;
            c.other = scratch.other;
          } else {
            if (!(d < *best)) continue;
            ObstacleDistance& od = pr.distances[row];
            od.distance = d;
            od.part = scratch.part;
            od.other = scratch.other;
            od.time = t_task;
            od.depth_exact = scratch.depth_exact;
          }
        }
      }
      report.samples += pr.samples;
      for (ObstacleDistance& od : pr.distances) od.violation = od.distance < options.distance_tolerance;
      for (IntendedContact& c : pr.contacts) {
        c.touching = c.distance < options.distance_tolerance;
        c.violation = c.excess > options.contact_depth_slack || -c.reference > options.max_contact_depth;
      }
      for (const LimitViolation& v : limits.v)
        if (v.samples > 0) pr.limits.push_back(v);
      if (pr.tilt) pr.tilt->violation = pr.tilt->largest > pr.tilt->allowed + options.tilt_slack;

      // Final pose.
      const JointState end = phase.end_state();
      const auto req = std::find_if(reqs.begin(), reqs.end(),
                                    [&](const auto& r) { return r.first == ph.name; });
      if (req != reqs.end()) {
        geo.set_posture(end.q);
        pr.pose = check_pose(req->second, end.q, geo.kinematics_data().X_WF[palm_frame], problem, options);
      } else {
        pr.pose.target = req_error.empty() ? "no target for this phase" : "cannot tell: " + req_error;
        pr.pose.violation = true;
      }

      prev = end;
      prev_label = here;
      prev_stop.clear();
      clock = ph.start_time + T;
      mr.phases.push_back(std::move(pr));
    }
    report.movements.push_back(std::move(mr));
  }

  // The task ends at rest, unless the scenario hands the last velocity over to a caller.
  if (problem.settings.hand_over_at_end) {
    report.task_end = make_jump(prev_label + " -> hand-over", clock, prev, prev);
    report.task_end.stop = "hand-over";
  } else {
    report.task_end = make_jump(prev_label + " -> rest", clock, prev, JointState::at_rest(prev.q));
    report.task_end.stop = "task end";
  }
  judge_jump(report.task_end, options);
  report.verify_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_start).count();
  return report;
}

}  // namespace hump
