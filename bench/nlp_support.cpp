// Rebuilding a movement's NLPs from a plan: the steps of plan_movement (src/plan/planner.cpp)
// that lead to its transport's target posture and first bounce solve, with public API only.
#include "nlp_support.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <ctime>
#include <stdexcept>

#include "hump/io/scenario_file.hpp"
#include "hump/detail/collision_set.hpp"
#include "hump/robot/kinematics.hpp"

namespace hump::bench {

namespace {

Eigen::Isometry3d palm_pose(const Kinematics& kin, const Eigen::VectorXd& q) {
  KinematicsData d = kin.make_data();
  kin.forward(q, d);
  return d.X_WF[kin.palm_frame()];
}

const PhaseResult* find_phase(const MovementResult& m, const std::string& name) {
  for (const PhaseResult& p : m.phases)
    if (p.name == name) return &p;
  return nullptr;
}

// Where the hand is at the grasp or release: the approach's end (or the transport's).
Eigen::VectorXd contact_posture(const MovementResult& m) {
  if (const PhaseResult* a = find_phase(m, "approach")) return a->trajectory.end_state().q;
  if (const PhaseResult* t = find_phase(m, "transport")) return t->trajectory.end_state().q;
  throw std::runtime_error("movement " + m.name + " has neither an approach nor a transport");
}

struct HeldState {
  std::string object;
  Eigen::Isometry3d X_PO = Eigen::Isometry3d::Identity();
  PowerGrasp grasp;
  std::vector<CollisionSphere> spheres;
};

PowerGrasp grasp_of(const Problem& problem, const Object& object) {
  const GraspSpec* gs = problem.find_grasp(object.name);
  const GraspSpec fallback;
  return plan_power_grasp(problem.robot, grasp_width(object, gs ? *gs : fallback),
                          problem.settings);
}

Eigen::Isometry3d grasp_frame(const Problem& problem, const Object& object) {
  const GraspSpec* gs = problem.find_grasp(object.name);
  return object.X_WO * (gs ? gs->X_OG : GraspSpec{}.X_OG);
}

}  // namespace

Problem load_scenario(const std::string& relative_path) {
  return read_scenario_file(std::string(HUMP_SOURCE_DIR) + "/" + relative_path);
}

double quantile(std::vector<double> values, double p) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double pos = std::clamp(p, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, values.size() - 1);
  const double w = pos - static_cast<double>(lo);
  return values[lo] * (1.0 - w) + values[hi] * w;
}

double process_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

int movement_index(const Problem& problem, const std::string& name) {
  for (size_t i = 0; i < problem.task.size(); ++i)
    if (problem.task[i].name == name) return static_cast<int>(i);
  throw std::runtime_error("no movement named " + name + " in " + problem.source);
}

MovementNlps movement_nlps(const Problem& problem, const Plan& plan, int index) {
  if (index < 0 || index >= static_cast<int>(problem.task.size()) ||
      index >= static_cast<int>(plan.movements.size()) || !plan.movements[static_cast<size_t>(index)].ok())
    throw std::runtime_error("movement " + std::to_string(index) + " of " + problem.source +
                             " was not planned");
  const RobotModel& robot = problem.robot;
  const PlannerSettings& s = problem.settings;
  const Kinematics kin(robot);

  // Replay the scene and the held object over the movements before `index`.
  Scene scene = problem.scene;
  std::optional<HeldState> held;
  for (int j = 0; j < index; ++j) {
    const MovementSpec& spec = problem.task[static_cast<size_t>(j)];
    const MovementResult& m = plan.movements[static_cast<size_t>(j)];
    if (spec.type == MovementType::kPick) {
      const Object* object = scene.find_object(spec.object);
      if (!object) throw std::runtime_error("no object " + spec.object);
      HeldState h;
      h.object = spec.object;
      h.grasp = grasp_of(problem, *object);
      h.X_PO = palm_pose(kin, contact_posture(m)).inverse() * object->X_WO;
      h.spheres = cover_held_object(*object, h.X_PO, kin.palm_frame(), robot.sphere_inflation,
                                    robot.palm_sphere_radius);
      held = h;
    } else if (spec.type == MovementType::kPlace && held) {
      const Eigen::Isometry3d X_WO = palm_pose(kin, contact_posture(m)) * held->X_PO;
      for (Object& o : scene.objects)
        if (o.name == held->object) o.X_WO = X_WO;
      held.reset();
    }
  }

  const MovementSpec& spec = problem.task[static_cast<size_t>(index)];
  const MovementResult& m = plan.movements[static_cast<size_t>(index)];
  MovementNlps out;
  out.spec = &spec;
  out.start = index == 0 ? JointState::at_rest(problem.start_posture)
                         : plan.movements[static_cast<size_t>(index - 1)].end_state;
  out.scene = scene;
  out.held = held ? held->object : "";
  out.target_settings = s;  // transport margin: the settings' own (no retry widened it)

  // Transport clearances and required palm pose, as plan_movement makes them.
  TargetClearanceSpec cs;
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
  Eigen::VectorXd hand = out.start.q.tail(RobotModel::kHandJoints);
  bool has_target = true;
  if (spec.type == MovementType::kMove) {
    if (spec.hand) hand = *spec.hand;
    if (spec.posture) {
      has_target = false;
    } else {
      const Target* t = scene.find_target(spec.target);
      if (!t) throw std::runtime_error("no target " + spec.target);
      X_WP = t->X_WT;
    }
  } else {
    Eigen::Isometry3d X_WT;
    double palm_distance = 0.0;
    if (spec.type == MovementType::kPick) {
      const Object* object = scene.find_object(spec.object);
      if (!object) throw std::runtime_error("no object " + spec.object);
      const PowerGrasp grasp = grasp_of(problem, *object);
      X_WT = grasp_frame(problem, *object);
      palm_distance = grasp.palm_distance;
      hand = spec.approach ? grasp.preshape : grasp.grasp;
      cs.target_object = spec.object;
      if (!spec.approach) cs.grasping_target = true;
    } else {
      if (!held) throw std::runtime_error("nothing held to place in " + spec.name);
      const Target* t = scene.find_target(spec.target);
      if (!t) throw std::runtime_error("no target " + spec.target);
      X_WT = t->X_WT;
      palm_distance = held->grasp.palm_distance;
      hand = held->grasp.held();
      if (!spec.approach) cs.held_on_support = true;
    }
    X_WP = palm_pose_for_target(spec.approach ? approach_start_pose(X_WT, *spec.approach) : X_WT,
                                palm_distance);
  }
  cs.obstacle_clearance = spec.obstacle_clearance;
  if (held) {
    cs.held_object = held->object;
    cs.held_spheres = held->spheres;
  }
  out.clearances = make_target_clearances(robot, scene, cs, s);
  if (has_target) {
    TargetPostureRequest req;
    req.robot = &problem.robot;
    req.start = out.start.q;
    req.hand = hand;
    req.X_WP = X_WP;
    req.clearances = *out.clearances;
    req.phase = "transport";
    out.target = req;
  }

  // The transport's direct movement: from the start to where the plan's transport ends (the
  // approach's start state when there is one, else at rest), timed as plan_transport times it.
  const PhaseResult* tran = find_phase(m, "transport");
  if (tran) {
    out.bounce_used_in_plan = tran->bounce_used;
    const PhaseResult* app = find_phase(m, "approach");
    const JointState end =
        app ? app->trajectory.start_state() : JointState::at_rest(tran->trajectory.end_state().q);
    out.planned_target = end.q;
    const JointState start = out.start;
    const TimingResult t = compute_timing(
        [&](double T) { return Phase::direct(start, end, T); }, planner_timing_options(robot, s),
        1.0);
    if (t && t.status != TimingStatus::kZeroMovement) {
      out.direct = Phase::direct(start, end, t.final_duration);
      out.steps = t.steps;
      out.bounce = make_bounce_spec(robot, s, spec.type, start.q, t.steps);
    }
  }
  return out;
}

}  // namespace hump::bench
