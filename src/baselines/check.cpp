// The 1 ms verdict on a baseline path: every sample on the true geometry (by obstacle, as hump
// verify groups them) and against the joint limits; for a whole movement the scene state
// changes where it grasps or releases, and the contacts the task intends are judged as
// hump verify judges them (src/verify/verify.cpp): not deeper than at their instant.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>

#include "hump/baselines/baselines.hpp"
#include "task_state.hpp"

namespace hump {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Joint position, velocity and acceleration limits over the samples of a check.
struct LimitTally {
  int limit_samples = 0, speed_samples = 0, accel_samples = 0;
  std::string first_limit;

  void add(const RobotModel& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
           const Eigen::VectorXd& qdd, double t, const BaselineCheckOptions& o, BaselineCheck& c) {
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      const double excess = std::max(robot.q_min[i] - q[i], q[i] - robot.q_max[i]);
      c.worst_limit_excess = std::max(c.worst_limit_excess, excess);
      if (excess > o.slack && limit_samples++ == 0) {
        char line[128];
        std::snprintf(line, sizeof line, "position limit: joint %d at %.6f rad, t = %.3f s",
                      static_cast<int>(i), q[i], t);
        first_limit = line;
      }
      c.peak_velocity_ratio = std::max(c.peak_velocity_ratio, std::abs(qd[i]) / robot.omega_max[i]);
      c.peak_acceleration_ratio = std::max(c.peak_acceleration_ratio, std::abs(qdd[i]) / robot.alpha_max[i]);
      if (std::abs(qd[i]) > robot.omega_max[i] + o.slack) ++speed_samples;
      if (std::abs(qdd[i]) > robot.alpha_max[i] + o.slack) ++accel_samples;
    }
  }

  void report(BaselineCheck& c) const {
    char line[128];
    if (limit_samples > 0) c.violations.push_back(first_limit);
    if (speed_samples > 0) {
      std::snprintf(line, sizeof line, "velocity limit: %d samples, peak %.4f × ω_max", speed_samples,
                    c.peak_velocity_ratio);
      c.violations.push_back(line);
    }
    if (accel_samples > 0) {
      std::snprintf(line, sizeof line, "acceleration limit: %d samples, peak %.4f × α_max",
                    accel_samples, c.peak_acceleration_ratio);
      c.violations.push_back(line);
    }
  }
};

// The obstacle a pair is about and its robot-side part, as hump verify groups them: the
// carried object is part of the robot ("self" against the arm).
std::pair<std::string, std::string> obstacle_of(const TrueGeometry& g, const GeometryPair& gp) {
  const int held = g.held();
  switch (gp.kind) {
    case PairKind::kRobotSelf: return {"self", gp.a_name};
    case PairKind::kRobotObject: return {gp.b == held ? "self" : gp.b_name, gp.a_name};
    case PairKind::kRobotBody: return {gp.b_name, gp.a_name};
    case PairKind::kObjectObject:
      return gp.a == held ? std::pair{gp.b_name, "held:" + gp.a_name} : std::pair{gp.a_name, "held:" + gp.b_name};
    case PairKind::kObjectBody: return {gp.b_name, "held:" + gp.a_name};
  }
  return {gp.b_name, gp.a_name};
}

// One sample's pair distances into the rows by obstacle (pairs `skip` says are not rows).
template <class Skip>
void add_distances(TrueGeometry& g, const std::vector<int>& pairs, double t, double exact_below,
                   std::map<std::string, BaselineDistance>& rows, Skip skip) {
  for (int i : pairs) {
    if (skip(i)) continue;
    const auto [key, part] = obstacle_of(g, g.pair(i));
    BaselineDistance& bd = rows[key];
    if (bd.obstacle.empty()) bd.obstacle = key;
    // A bound above min(bd, exact_below): not closer than the row, or not near.
    const double d = g.pair_distance(i, std::min(bd.distance, exact_below));
    if (d < bd.distance) bd = {key, d, part, t};
  }
}

void report_distances(std::map<std::string, BaselineDistance>& rows, const BaselineCheckOptions& o,
                      BaselineCheck& c) {
  char line[256];
  for (auto& [name, bd] : rows) {
    c.min_distance = std::min(c.min_distance, bd.distance);
    if (bd.distance < o.distance_tolerance) {
      std::snprintf(line, sizeof line, "collision %s / %s %.2f mm at %.3f s", bd.part.c_str(),
                    name.c_str(), bd.distance * 1e3, bd.time);
      c.violations.push_back(line);
    }
    c.distances.push_back(std::move(bd));
  }
}

}  // namespace

BaselineCheck check_baseline_trajectory(const RobotModel& robot, TrueGeometry& geometry,
                                        const TimedPath& path, const BaselineCheckOptions& o) {
  const SampledTrajectory s = path.sample(o.sample_period);
  BaselineCheck check;
  check.samples = s.samples();
  std::map<std::string, BaselineDistance> rows;
  LimitTally limits;
  std::vector<int> pairs;
  for (int i = 0; i < geometry.pair_count(); ++i)
    if (geometry.pair_active(i) && !geometry.pair_is_grasp(i)) pairs.push_back(i);
  for (int j = 0; j < s.samples(); ++j) {
    const Eigen::VectorXd q = s.q.col(j);
    geometry.set_posture(q);
    add_distances(geometry, pairs, s.t[j], o.exact_below, rows, [](int) { return false; });
    limits.add(robot, q, s.qd.col(j), s.qdd.col(j), s.t[j], o, check);
  }
  report_distances(rows, o, check);
  limits.report(check);
  return check;
}

BaselineCheck check_baseline_result(const Problem& problem, int movement,
                                    const BaselineResult& result, const BaselineCheckOptions& o) {
  using namespace baseline_detail;
  if (movement < 0 || movement >= static_cast<int>(problem.task.size()))
    throw std::invalid_argument("check_baseline_result: no movement " + std::to_string(movement));
  BaselineCheck c;
  if (!result.path) {
    c.violations.push_back("no trajectory: " + (result.failure.empty() ? std::string("not planned") : result.failure));
    return c;
  }
  const RobotModel& robot = problem.robot;
  const int n = robot.arm_dof(), dof = robot.dof();
  const TimedPath& path = *result.path;
  if (path.waypoints().rows() != dof) {
    c.violations.push_back("path of " + std::to_string(path.waypoints().rows()) + " joints, the robot has " +
                           std::to_string(dof));
    return c;
  }
  Eigen::VectorXd q(dof), qd(dof), qdd(dof);
  path.evaluate(0.0, q, qd, qdd);
  const Eigen::VectorXd start = q;
  if (result.start.size() != dof || (result.start - start).cwiseAbs().maxCoeff() > o.posture_tolerance)
    c.violations.push_back("the path does not begin at the result's start posture");

  // The task: the scene state at the start and the phases the movement must have.
  TaskState state;
  MovementScript script;
  try {
    state = task_state_before(problem, movement);
    script = movement_script(problem, problem.task[static_cast<size_t>(movement)], state, start);
  } catch (const std::exception& e) {
    c.violations.push_back(std::string("task: ") + e.what());
    return c;
  }
  std::string found, expected;
  for (const BaselinePhase& p : result.phases) found += (found.empty() ? "" : ", ") + p.name;
  for (const PhaseScript& p : script.phases) expected += (expected.empty() ? "" : ", ") + p.name;
  bool times_ok = !result.phases.empty() && result.phases.front().start_time == 0.0 &&
                  std::abs(result.phases.back().end_time - path.duration()) <= 1e-9;
  for (size_t j = 0; j < result.phases.size(); ++j)
    times_ok = times_ok && result.phases[j].end_time >= result.phases[j].start_time &&
               (j == 0 || result.phases[j].start_time == result.phases[j - 1].end_time);
  if (found != expected || !times_ok) {
    c.violations.push_back("phases: found [" + found + "], expected [" + expected +
                           "] one after the other over the whole path");
    return c;
  }

  TrueGeometry g = make_geometry(problem, state, start);
  std::vector<double> held_ref = held_reference(g, start);
  const double zone = o.contact_zone + o.contact_depth_slack;
  const int palm_frame = g.kinematics().palm_frame();
  std::map<std::string, BaselineDistance> rows;
  LimitTally limits;
  DistanceRecord rec;
  char line[256];
  for (size_t j = 0; j < script.phases.size(); ++j) {
    const PhaseScript& ps = script.phases[j];
    const double t0 = result.phases[j].start_time, t1 = result.phases[j].end_time;
    Eigen::VectorXd q0(dof), q1(dof);
    path.evaluate(t0, q0, qd, qdd);
    path.evaluate(t1, q1, qd, qdd);
    if (j == script.change) {
      if (script.grasp) {
        attach(g, script.object, q0);
        held_ref = held_reference(g, q0);
      } else if (script.release) {
        detach(g, q0);
      }
    }
    ContactSet cs(g, ps.contacts, held_ref, zone);
    cs.set_reference(q0, false);
    cs.set_reference(q1, true);
    // One contact row per reason and object over the movement; its reference is the closest
    // of its pairs at the instant.
    std::vector<size_t> row_of_rule(cs.rules().size());
    for (size_t r = 0; r < cs.rules().size(); ++r) {
      const ContactRule& rule = cs.rules()[r];
      auto it = std::find_if(c.contacts.begin(), c.contacts.end(), [&](const BaselineContact& b) {
        return b.reason == rule.reason && b.object == rule.object;
      });
      if (it == c.contacts.end()) {
        BaselineContact b;
        b.reason = rule.reason;
        b.object = rule.object;
        c.contacts.push_back(b);
        it = c.contacts.end() - 1;
      }
      row_of_rule[r] = static_cast<size_t>(it - c.contacts.begin());
    }
    for (int i : cs.active_pairs())
      for (int r : cs.rules_of(i)) {
        BaselineContact& b = c.contacts[row_of_rule[static_cast<size_t>(r)]];
        b.reference = std::min(b.reference, cs.reference(r, i));
      }

    const int steps = std::max(1, static_cast<int>(std::ceil((t1 - t0) / o.sample_period - 1e-9)));
    c.samples += steps + 1;
    for (int k = 0; k <= steps; ++k) {
      const double t = t0 + (t1 - t0) * k / steps;
      path.evaluate(t, q, qd, qdd);
      limits.add(robot, q, qd, qdd, t, o, c);
      g.set_posture(q);
      const Eigen::Vector3d p = palm_point(g);
      auto contact = [&](int i) { return cs.covered(i) ? cs.applying(i, p) : -1; };
      for (int i : cs.active_pairs()) {
        const int r = contact(i);
        if (r < 0) continue;
        BaselineContact& b = c.contacts[row_of_rule[static_cast<size_t>(r)]];
        // Needed where it is closer than the row's best, or deeper than the pair's floor.
        const double floor = cs.floor(r, i);
        const double d = g.pair_distance(i, std::max(b.distance, floor));
        if (floor - d > b.excess) {
          b.excess = floor - d;
          b.excess_part = obstacle_of(g, g.pair(i)).second;
          b.excess_time = t;
        }
        if (d < b.distance) {
          g.pair_distance(i, kInf, &rec);
          b.distance = d;
          b.time = t;
          b.part = rec.part;
          b.other = rec.other;
        }
      }
      add_distances(g, cs.active_pairs(), t, o.exact_below, rows,
                    [&](int i) { return contact(i) >= 0 || g.pair_is_grasp(i); });
    }

    // The phase's end: the palm pose and the hand the task asks for.
    g.set_posture(q1);
    const Eigen::Isometry3d X = g.kinematics_data().X_WF[static_cast<size_t>(palm_frame)];
    if (ps.X_WP) {
      const double pe = (X.translation() - ps.X_WP->translation()).norm();
      const double oe = (X.linear().col(0) - ps.X_WP->linear().col(0)).squaredNorm() +
                        (X.linear().col(2) - ps.X_WP->linear().col(2)).squaredNorm();
      if (!(pe <= problem.settings.position_tolerance + o.pose_slack) ||
          !(oe <= problem.settings.orientation_tolerance + o.pose_slack)) {
        std::snprintf(line, sizeof line, "%s: palm %.3f mm, orientation %.2e from the %s", ps.name.c_str(),
                      pe * 1e3, oe, ps.label.c_str());
        c.violations.push_back(line);
      }
    }
    const Eigen::VectorXd& hand = ps.hand_end ? *ps.hand_end : ps.hand;
    double posture_error =
        hand.size() == 0 ? 0.0 : (q1.tail(robot.hand_dof()) - hand).cwiseAbs().maxCoeff();
    if (ps.arm) posture_error = std::max(posture_error, (q1.head(n) - *ps.arm).cwiseAbs().maxCoeff());
    if (!(posture_error <= o.posture_tolerance)) {
      std::snprintf(line, sizeof line, "%s: posture %.3e rad from the %s's", ps.name.c_str(),
                    posture_error, ps.label.c_str());
      c.violations.push_back(line);
    }
  }
  // A grasp or release at the very end: the state the next movement starts in.
  path.evaluate(path.duration(), q, qd, qdd);
  if (script.change == script.phases.size()) {
    if (script.grasp) attach(g, script.object, q);
    else if (script.release) detach(g, q);
  }
  g.set_posture(q);
  c.held_at_end = g.held() >= 0 ? g.object_name(g.held()) : "";
  for (int i = 0; i < g.object_count(); ++i) c.object_poses_at_end.emplace_back(g.object_name(i), g.object_pose(i));

  report_distances(rows, o, c);
  for (BaselineContact& b : c.contacts) {
    b.violation = b.excess > o.contact_depth_slack || -b.reference > o.max_contact_depth;
    if (!b.violation) continue;
    std::snprintf(line, sizeof line, "contact %s %s: %s %.2f mm deeper than allowed at %.3f s "
                  "(%.2f mm at the instant; closest %.2f mm)", b.reason.c_str(), b.object.c_str(),
                  b.excess_part.c_str(), b.excess * 1e3, b.excess_time, b.reference * 1e3, b.distance * 1e3);
    c.violations.push_back(line);
  }
  limits.report(c);
  return c;
}

}  // namespace hump
