#include "hump/io/result_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <variant>

#include "hump/io/atomic_file.hpp"
#include "hump/robot/collision.hpp"
#include "hump/robot/kinematics.hpp"

namespace hump {

namespace {

// Insertion order is the key order of the document: fixed, and readable top-down.
using Json = nlohmann::ordered_json;

Json vector_json(const Eigen::VectorXd& v) {
  Json out = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v[i]);
  return out;
}

// One array per column: column j of a sample matrix is the instant j.
Json columns_json(const Eigen::MatrixXd& m) {
  Json out = Json::array();
  for (Eigen::Index j = 0; j < m.cols(); ++j) out.push_back(vector_json(m.col(j)));
  return out;
}

Json state_json(const JointState& s) {
  Json out = Json::object();
  out["q"] = vector_json(s.q);
  out["qd"] = vector_json(s.qd);
  out["qdd"] = vector_json(s.qdd);
  return out;
}

Json measures_json(const Measures& m) {
  Json out = Json::object();
  out["njs"] = m.njs;
  out["njs_chord"] = m.njs_chord;
  out["nmu"] = m.nmu;
  out["ldlj"] = m.ldlj;
  out["sparc"] = m.sparc;
  out["duration"] = m.duration;
  out["path_length"] = m.path_length;
  out["chord_length"] = m.chord_length;
  out["peak_speed"] = m.peak_speed;
  out["peak_speed_time"] = m.peak_speed_time;
  return out;
}

Json nlp_json(const NlpRecord& r, const ResultOptions& options) {
  Json out = Json::object();
  out["name"] = r.name;
  out["phase"] = r.phase;
  out["status"] = std::string(to_string(r.status));
  out["variables"] = r.variables;
  out["constraints"] = r.constraints;
  out["iterations"] = r.iterations;
  out["backend"] = std::string(to_string(r.backend));
  out["fallbacks"] = r.fallbacks;
  out["objective"] = r.objective;
  out["max_violation"] = r.max_violation;
  out["solve_ms"] = options.wall_clock ? r.solve_ms : 0.0;
  return out;
}

Json timing_json(const TimingResult& t) {
  Json out = Json::object();
  out["status"] = std::string(to_string(t.status));
  out["steps"] = t.steps;
  out["duration"] = t.duration;
  out["initial_time_step"] = t.initial_time_step;
  out["time_step"] = t.time_step;
  out["final_duration"] = t.final_duration;
  out["rounds"] = t.rounds;
  out["peak_velocity"] = vector_json(t.peak_velocity);
  out["peak_acceleration"] = vector_json(t.peak_acceleration);
  return out;
}

Json phase_json(const PhaseResult& p) {
  const Phase& phase = p.trajectory;
  Json out = Json::object();
  out["name"] = p.name;
  out["kind"] = std::string(to_string(phase.kind()));
  out["start_time"] = p.start_time;
  out["duration"] = phase.duration();
  out["steps"] = p.timing.steps;
  out["time_step"] = p.timing.time_step;
  out["bounce_used"] = p.bounce_used;
  out["min_clearance"] = p.min_clearance;
  out["min_clearance_pair"] = p.min_clearance_pair;
  out["held_tilt"] = p.held_tilt;
  out["timing"] = timing_json(p.timing);
  // With kind, duration and the bounce, these rebuild the closed form (docs/result-format.md).
  out["start_state"] = state_json(phase.start_state());
  out["target_state"] = state_json(phase.end_state());
  if (const std::optional<Bounce>& bounce = phase.bounce()) {
    Json b = Json::object();
    b["q"] = vector_json(bounce->q);
    b["t_b"] = bounce->t_b;
    out["bounce"] = b;
  } else {
    out["bounce"] = nullptr;
  }
  if (phase.kind() == PhaseKind::kVia) {
    // The vias and their times rebuild it; the pieces let a reader evaluate it without
    // solving the system (the viewer).
    Json v = Json::object();
    v["q"] = columns_json(phase.via_postures());
    v["t"] = vector_json(phase.via_times());
    Json pieces = Json::array();
    for (const auto& c : phase.via_pieces()) pieces.push_back(columns_json(c.transpose()));
    v["pieces"] = pieces;
    out["via"] = v;
  } else {
    out["via"] = nullptr;
  }
  Json samples = Json::object();
  samples["t"] = vector_json(p.samples.t);
  samples["q"] = columns_json(p.samples.q);
  samples["qd"] = columns_json(p.samples.qd);
  samples["qdd"] = columns_json(p.samples.qdd);
  out["samples"] = samples;
  out["palm"] = columns_json(p.palm);
  return out;
}

Json movement_json(const MovementResult& m, const ResultOptions& options) {
  Json out = Json::object();
  out["name"] = m.name;
  out["type"] = std::string(to_string(m.type));
  out["status"] = m.ok() ? "ok" : m.deadline_passed() ? "deadline" : "failed";
  if (m.ok()) {
    out["failure"] = nullptr;
  } else {
    Json failure = Json::object();
    failure["phase"] = m.failure_phase;
    failure["nlp"] = m.failure_nlp();
    failure["reason"] = m.failure_reason;
    out["failure"] = failure;
  }
  if (m.ok())
    out["strategy"] = m.strategy;
  else
    out["strategy"] = nullptr;
  out["solve_ms"] = options.wall_clock ? m.solve_ms : 0.0;
  out["retreat_ends_at_rest"] = m.retreat_ends_at_rest;
  if (m.tilt) {
    Json t = Json::object();
    t["object"] = m.tilt->object;
    t["allowed"] = m.tilt->allowed;
    t["largest"] = m.tilt->largest;
    out["tilt"] = t;
  } else {
    out["tilt"] = nullptr;
  }
  if (m.phases.empty()) {
    out["start_time"] = nullptr;
    out["duration"] = nullptr;
    out["measures"] = nullptr;
    out["measures_all_phases"] = nullptr;
  } else {
    const PhaseResult& last = m.phases.back();
    out["start_time"] = m.phases.front().start_time;
    out["duration"] = last.start_time + last.trajectory.duration() - m.phases.front().start_time;
    out["measures"] = measures_json(m.measures);
    out["measures_all_phases"] = measures_json(m.measures_all_phases);
  }
  out["end_state"] = state_json(m.end_state);
  Json nlps = Json::array();
  for (const NlpRecord& r : m.nlps) nlps.push_back(nlp_json(r, options));
  out["nlps"] = nlps;
  out["nlps_reused"] = m.nlps_reused;
  Json phases = Json::array();
  for (const PhaseResult& p : m.phases) phases.push_back(phase_json(p));
  out["phases"] = phases;
  return out;
}

// --- What the viewer draws: the robot model, the scene, the task (docs/result-format.md) ---

Json point_json(const Eigen::Vector3d& p) { return Json::array({p.x(), p.y(), p.z()}); }

// Position and rotation matrix (rows) of a pose: the exact numbers, no angle conversion.
Json pose_json(const Eigen::Isometry3d& X) {
  Json rotation = Json::array();
  for (int r = 0; r < 3; ++r)
    rotation.push_back(Json::array({X.linear()(r, 0), X.linear()(r, 1), X.linear()(r, 2)}));
  Json out = Json::object();
  out["position"] = point_json(X.translation());
  out["rotation"] = rotation;
  return out;
}

Json dh_json(const DhRow& row) {
  Json out = Json::object();
  out["alpha"] = row.alpha;
  out["a"] = row.a;
  out["d"] = row.d;
  out["theta_offset"] = row.theta_offset;
  return out;
}

Json hand_json(const BarrettHand& h) {
  Json out = Json::object();
  out["type"] = "barrett";
  out["Aw"] = h.Aw;
  out["A1"] = h.A1;
  out["A2"] = h.A2;
  out["A3"] = h.A3;
  out["D3"] = h.D3;
  out["phi2"] = h.phi2;
  out["phi3"] = h.phi3;
  out["max_aperture"] = h.max_aperture;
  out["distal_coupling"] = h.distal_coupling;
  out["r"] = Json::array({h.r[0], h.r[1], h.r[2]});
  out["j"] = Json::array({h.j[0], h.j[1], h.j[2]});
  return out;
}

Json frame_point_json(const FramePoint& p) {
  Json out = Json::object();
  out["frame"] = p.frame;
  out["offset"] = point_json(p.offset_F);
  return out;
}

Json model_json(const RobotModel& robot) {
  const Kinematics kin(robot);
  Json out = Json::object();
  out["base"] = pose_json(robot.X_WB);
  Json arm = Json::array();
  for (const DhRow& row : robot.arm) arm.push_back(dh_json(row));
  out["arm"] = arm;
  if (robot.hand_kind == HandKind::kBarrett) {
    out["hand"] = hand_json(robot.hand);
  } else {
    Json g = Json::object();
    g["type"] = "parallel_gripper";
    g["width"] = robot.gripper.width;
    g["depth"] = robot.gripper.depth;
    out["hand"] = g;
  }
  // The tree exactly as Kinematics evaluates it (arm rows, then four frames per finger).
  Json frames = Json::array();
  for (int f = 0; f < kin.frame_count(); ++f) {
    const KinematicFrame& fr = kin.frame(f);
    Json j = Json::object();
    if (fr.chain) {  // a URDF joint: origin, then a turn about (or shift along) the axis
      j["origin"] = pose_json(fr.origin);
      j["axis"] = point_json(fr.axis);
      j["prismatic"] = fr.prismatic;
    } else {
      j = dh_json(fr.row);
    }
    j["parent"] = fr.parent;
    j["joint"] = fr.joint;
    j["coupling"] = fr.coupling;
    frames.push_back(j);
  }
  out["frames"] = frames;
  out["palm_frame"] = kin.palm_frame();
  Json keys = Json::array();
  for (int k = 0; k < kKeyPointCount; ++k) {
    Json j = Json::object();
    j["name"] = std::string(key_point_name(k));
    j["frame"] = kin.key_frame(k);
    keys.push_back(j);
  }
  out["key_points"] = keys;
  out["q_min"] = vector_json(robot.q_min);
  out["q_max"] = vector_json(robot.q_max);
  out["home"] = vector_json(robot.home);

  Json shapes = Json::object();
  Json capsules = Json::array();
  for (const CapsuleLink& c : robot.shapes.capsules) {
    Json j = Json::object();
    j["name"] = c.name;
    j["from"] = std::string(key_point_name(c.point_a));
    j["to"] = std::string(key_point_name(c.point_b));
    j["frame_from"] = kin.key_frame(c.point_a);
    j["frame_to"] = kin.key_frame(c.point_b);
    j["start"] = c.start;
    j["end"] = c.end;
    j["radius"] = c.radius;
    capsules.push_back(j);
  }
  shapes["capsules"] = capsules;
  Json palm = Json::object();
  palm["frame"] = kin.palm_frame();
  palm["center"] = point_json(robot.shapes.palm.center_P);
  palm["size"] = point_json(2.0 * robot.shapes.palm.half_extents);
  shapes["palm_box"] = palm;
  Json body = Json::array();
  for (const BodyBox& b : robot.shapes.body) {
    Json j = Json::object();
    j["name"] = b.name;
    j["pose"] = pose_json(b.X_WB);
    j["size"] = point_json(2.0 * b.half_extents);
    body.push_back(j);
  }
  shapes["body"] = body;
  out["shapes"] = shapes;

  Json spheres = Json::array();
  for (const CollisionSphere& s : make_collision_spheres(robot, kin)) {
    Json j = Json::object();
    j["link"] = s.link;
    j["a"] = frame_point_json(s.a);
    j["b"] = frame_point_json(s.b);
    j["u"] = s.u;
    j["radius"] = s.radius;
    spheres.push_back(j);
  }
  out["collision_spheres"] = spheres;
  return out;
}

Json shape_json(const Shape& shape) {
  Json out = Json::object();
  out["type"] = shape_kind(shape);
  if (const Box* b = std::get_if<Box>(&shape)) {
    out["size"] = point_json(b->size);
  } else if (const Cylinder* c = std::get_if<Cylinder>(&shape)) {
    out["radius"] = c->radius;
    out["height"] = c->height;
  } else if (const Sphere* s = std::get_if<Sphere>(&shape)) {
    out["radius"] = s->radius;
  }
  return out;
}

Json scene_json(const Problem& problem) {
  Json out = Json::object();
  Json objects = Json::array();
  for (const Object& o : problem.scene.objects) {
    Json j = Json::object();
    j["name"] = o.name;
    j["pose"] = pose_json(o.X_WO);
    j["shape"] = shape_json(o.shape);
    j["support"] = o.support;
    objects.push_back(j);
  }
  out["objects"] = objects;
  Json targets = Json::array();
  for (const Target& t : problem.scene.targets) {
    Json j = Json::object();
    j["name"] = t.name;
    j["pose"] = pose_json(t.X_WT);
    targets.push_back(j);
  }
  out["targets"] = targets;
  Json grasps = Json::array();
  for (const auto& [object, g] : problem.grasps) {
    Json j = Json::object();
    j["object"] = object;
    j["X_OG"] = pose_json(g.X_OG);
    j["width"] = g.width ? Json(*g.width) : Json(nullptr);
    grasps.push_back(j);
  }
  out["grasps"] = grasps;
  return out;
}

Json linear_motion_json(const std::optional<LinearMotion>& m) {
  if (!m) return nullptr;
  Json out = Json::object();
  out["direction"] = point_json(m->direction_T);
  out["distance"] = m->distance;
  return out;
}

Json optional_string(const std::string& s) { return s.empty() ? Json(nullptr) : Json(s); }

Json optional_vector(const std::optional<Eigen::VectorXd>& v) {
  return v ? vector_json(*v) : Json(nullptr);
}

Json task_json(const Problem& problem) {
  Json out = Json::array();
  for (const MovementSpec& m : problem.task) {
    Json j = Json::object();
    j["name"] = m.name;
    j["type"] = std::string(to_string(m.type));
    j["object"] = optional_string(m.object);
    j["target"] = optional_string(m.target);
    j["posture"] = optional_vector(m.posture);
    j["hand"] = optional_vector(m.hand);
    j["approach"] = linear_motion_json(m.approach);
    j["retreat"] = linear_motion_json(m.retreat);
    j["avoid_obstacles"] = m.avoid_obstacles;
    out.push_back(j);
  }
  return out;
}

}  // namespace

std::string result_to_json(const Problem& problem, const Plan& plan, const ResultOptions& options) {
  Json doc = Json::object();
  doc["schema"] = kResultSchema;
  Json units = Json::object();
  units["length"] = "m";
  units["angle"] = "rad";
  units["time"] = "s";
  units["solve_time"] = "ms";
  doc["units"] = units;
  doc["robot"] = problem.robot.name;
  doc["scenario"] = problem.source;
  doc["dof"] = problem.robot.dof();
  doc["arm_dof"] = problem.robot.arm_dof();
  doc["status"] = plan.ok() ? "ok" : "failed";
  doc["solve_ms"] = options.wall_clock ? plan.solve_ms : 0.0;
  doc["start_posture"] = vector_json(problem.start_posture);
  Json movements = Json::array();
  for (const MovementResult& m : plan.movements) movements.push_back(movement_json(m, options));
  doc["movements"] = movements;
  // What the viewer needs to draw the plan; after the planner's keys (additive to /1).
  doc["model"] = model_json(problem.robot);
  doc["scene"] = scene_json(problem);
  doc["task"] = task_json(problem);
  // Replace rather than throw on a name that is not valid UTF-8: the plan must be written.
  return doc.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

void write_result_file(const std::string& path, const Problem& problem, const Plan& plan,
                       const ResultOptions& options) {
  write_file_atomically(path, result_to_json(problem, plan, options));
}

}  // namespace hump
