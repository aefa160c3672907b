// The result writer: a small plan built by hand (ARoS, a composite transport with a bounce and
// a retreat, timed by compute_timing, sampled) must round-trip every number through the JSON,
// rebuild its closed forms from the written parameters, and give the same bytes twice; the CSV
// files must read back (the palm path through the `hump metrics` reader).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "hump/io/csv.hpp"
#include "hump/io/result_json.hpp"
#include "hump/metrics/measures.hpp"
#include "hump/robot/aros.hpp"
#include "hump/robot/collision.hpp"
#include "hump/robot/kinematics.hpp"
#include "hump/trajectory/timing.hpp"

namespace hump {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

TimingOptions timing_options(const RobotModel& robot) {
  TimingOptions o;
  o.q_min = robot.q_min;
  o.q_max = robot.q_max;
  o.lambda = Eigen::VectorXd::Ones(robot.dof());
  o.omega_max = robot.omega_max;
  o.alpha_max = robot.alpha_max;
  return o;
}

// A phase timed by (32)–(37), sampled at its N + 1 planner steps, with the palm path.
PhaseResult timed_phase(const RobotModel& robot, const std::string& name, const Phase& shape,
                        double start_time) {
  const TimingResult timing = compute_timing(shape, timing_options(robot));
  EXPECT_TRUE(timing.limits_met) << name;
  const Phase phase = shape.with_duration(timing.final_duration);
  const SampledTrajectory samples = phase.sample(timing.steps);
  const Kinematics kin(robot);
  KinematicsData data = kin.make_data();
  Eigen::Matrix3Xd palm(3, samples.samples());
  for (int i = 0; i < samples.samples(); ++i) {
    kin.forward(samples.q.col(i), data);
    palm.col(i) = kin.point(data, kPalm);
  }
  return PhaseResult{name,
                     phase,
                     timing,
                     start_time,
                     samples,
                     palm,
                     phase.bounce().has_value(),
                     0.0123,
                     "palm#3 / bottle"};
}

NlpRecord nlp_record(const std::string& name, SolveStatus status, int constraints, int iterations,
                     double objective, double solve_ms) {
  NlpRecord r;
  r.name = name;
  r.phase = "transport";
  r.status = status;
  r.variables = 11;
  r.constraints = constraints;
  r.iterations = iterations;
  r.objective = objective;
  r.max_violation = status == SolveStatus::kSolved ? 1e-9 : 0.0;
  r.solve_ms = solve_ms;
  return r;
}

struct Fixture {
  Problem problem;
  Plan plan;
};

Fixture make_fixture() {
  Fixture f;
  Problem& p = f.problem;
  p.robot = make_aros(ArmSide::kRight);
  p.start_posture = p.robot.home;
  p.source = "hand-built.yaml";
  p.task.resize(2);
  p.task[0].name = "reach";
  p.task[0].type = MovementType::kPick;
  p.task[1].name = "stuck";

  Eigen::VectorXd q1 = p.robot.home, q2 = p.robot.home;
  q1.head(7) += Eigen::VectorXd::LinSpaced(7, 0.3, -0.2);
  q2.head(7) = q1.head(7) + Eigen::VectorXd::Constant(7, 0.05);
  Eigen::VectorXd bounce = p.robot.home;
  bounce.head(7) += Eigen::VectorXd::Constant(7, 0.1);
  const Phase transport = Phase::composite(JointState::at_rest(p.robot.home),
                                           JointState::at_rest(q1), Bounce{bounce, 0.5}, 1.0);
  MovementResult reach;
  reach.name = "reach";
  reach.type = MovementType::kPick;
  reach.failure = FailureKind::kNone;
  reach.phases.push_back(timed_phase(p.robot, "transport", transport, 0.0));
  const double t1 = reach.phases[0].trajectory.duration();
  reach.phases.push_back(timed_phase(p.robot, "retreat", Phase::retreat(q1, q2, 1.0), t1));
  reach.nlps.push_back(nlp_record("target posture", SolveStatus::kSolved, 120, 17, 0.4251, 12.5));
  reach.nlps.push_back(
      nlp_record("bounce posture", SolveStatus::kSolvedAcceptable, 300, 40, 0.1, 30.25));
  reach.solve_ms = 45.0;
  // Measures of the palm path over both phases (the shared boundary sample once).
  std::vector<double> t;
  std::vector<Eigen::Vector3d> x;
  for (const PhaseResult& ph : reach.phases)
    for (int i = t.empty() ? 0 : 1; i < ph.samples.samples(); ++i) {
      t.push_back(ph.start_time + ph.samples.t[i]);
      x.push_back(ph.palm.col(i));
    }
  Eigen::Matrix3Xd xs(3, static_cast<Eigen::Index>(x.size()));
  for (std::size_t i = 0; i < x.size(); ++i) xs.col(static_cast<Eigen::Index>(i)) = x[i];
  reach.measures = measure(
      HandPath(Eigen::Map<Eigen::VectorXd>(t.data(), static_cast<Eigen::Index>(t.size())), xs));
  reach.end_state = reach.phases.back().trajectory.end_state();

  MovementResult stuck;
  stuck.name = "stuck";
  stuck.type = MovementType::kMove;
  stuck.failure = FailureKind::kTargetPosture;
  stuck.failure_phase = "transport";
  stuck.failure_reason = "target unreachable";
  stuck.nlps.push_back(nlp_record("target posture", SolveStatus::kInfeasible, 120, 3000, 0, 750));
  stuck.solve_ms = 800.0;
  stuck.measures.njs = std::numeric_limits<double>::quiet_NaN();

  f.plan.movements = {reach, stuck};
  f.plan.solve_ms = 845.0;
  return f;
}

void expect_vector(const json& j, const Eigen::VectorXd& v, const std::string& what) {
  ASSERT_TRUE(j.is_array()) << what;
  ASSERT_EQ(j.size(), static_cast<std::size_t>(v.size())) << what;
  for (Eigen::Index i = 0; i < v.size(); ++i)
    EXPECT_EQ(j[static_cast<std::size_t>(i)].get<double>(), v[i]) << what << "[" << i << "]";
}

// Sample matrices are written one array per instant (column).
void expect_columns(const json& j, const Eigen::MatrixXd& m, const std::string& what) {
  ASSERT_EQ(j.size(), static_cast<std::size_t>(m.cols())) << what;
  for (Eigen::Index c = 0; c < m.cols(); ++c)
    expect_vector(j[static_cast<std::size_t>(c)], m.col(c), what + "[" + std::to_string(c) + "]");
}

Eigen::VectorXd to_vector(const json& j) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(j.size()));
  for (std::size_t i = 0; i < j.size(); ++i) v[static_cast<Eigen::Index>(i)] = j[i].get<double>();
  return v;
}

JointState to_state(const json& j) {
  return {to_vector(j["q"]), to_vector(j["qd"]), to_vector(j["qdd"])};
}

// The closed form, rebuilt from nothing but the document (docs/result-format.md).
Phase rebuild(const json& ph) {
  const std::string kind = ph["kind"];
  const double T = ph["duration"];
  const JointState start = to_state(ph["start_state"]), target = to_state(ph["target_state"]);
  if (kind == "direct") return Phase::direct(start, target, T);
  if (kind == "composite")
    return Phase::composite(start, target,
                            Bounce{to_vector(ph["bounce"]["q"]), ph["bounce"]["t_b"]}, T);
  if (kind == "back_and_forth")
    return Phase::back_and_forth(start.q, Bounce{to_vector(ph["bounce"]["q"]), ph["bounce"]["t_b"]},
                                 T);
  if (kind == "approach") return Phase::approach(start.q, target.q, T);
  return Phase::retreat(start.q, target.q, T);
}

TEST(ResultJson, TopLevelKeysInOrder) {
  const Fixture f = make_fixture();
  const json doc = json::parse(result_to_json(f.problem, f.plan));
  EXPECT_EQ(doc["schema"], "hump.result/1");
  EXPECT_EQ(doc["units"],
            json::parse(R"({"length": "m", "angle": "rad", "time": "s", "solve_time": "ms"})"));
  EXPECT_EQ(doc["robot"], "aros_right");
  EXPECT_EQ(doc["scenario"], "hand-built.yaml");
  EXPECT_EQ(doc["dof"], 11);
  EXPECT_EQ(doc["arm_dof"], 7);
  EXPECT_EQ(doc["status"], "failed");  // one movement failed
  EXPECT_EQ(doc["solve_ms"], 845.0);
  expect_vector(doc["start_posture"], f.problem.start_posture, "start_posture");
  // The writer's order, not nlohmann's alphabetical one: "schema" comes first.
  EXPECT_TRUE(result_to_json(f.problem, f.plan).starts_with("{\n  \"schema\": \"hump.result/1\""));
}

TEST(ResultJson, MovementsNlpsAndMeasuresRoundTrip) {
  const Fixture f = make_fixture();
  const json doc = json::parse(result_to_json(f.problem, f.plan));
  ASSERT_EQ(doc["movements"].size(), 2u);
  const json& ok = doc["movements"][0];
  const MovementResult& m = f.plan.movements[0];
  EXPECT_EQ(ok["name"], "reach");
  EXPECT_EQ(ok["type"], "pick");
  EXPECT_EQ(ok["status"], "ok");
  EXPECT_TRUE(ok["failure"].is_null());
  EXPECT_EQ(ok["solve_ms"], 45.0);
  EXPECT_EQ(ok["start_time"], 0.0);
  EXPECT_EQ(ok["duration"].get<double>(),
            m.phases[1].start_time + m.phases[1].trajectory.duration());
  ASSERT_EQ(ok["nlps"].size(), 2u);
  const json& nlp = ok["nlps"][1];
  EXPECT_EQ(nlp["name"], "bounce posture");
  EXPECT_EQ(nlp["phase"], "transport");
  EXPECT_EQ(nlp["status"], "solved_acceptable");
  EXPECT_EQ(nlp["variables"], 11);
  EXPECT_EQ(nlp["constraints"], 300);
  EXPECT_EQ(nlp["iterations"], 40);
  EXPECT_EQ(nlp["objective"], 0.1);
  EXPECT_EQ(nlp["max_violation"], 0.0);
  EXPECT_EQ(nlp["solve_ms"], 30.25);
  const json& ms = ok["measures"];
  EXPECT_EQ(ms["njs"].get<double>(), m.measures.njs);
  EXPECT_EQ(ms["njs_chord"].get<double>(), m.measures.njs_chord);
  EXPECT_EQ(ms["nmu"].get<int>(), m.measures.nmu);
  EXPECT_EQ(ms["ldlj"].get<double>(), m.measures.ldlj);
  EXPECT_EQ(ms["sparc"].get<double>(), m.measures.sparc);
  EXPECT_EQ(ms["duration"].get<double>(), m.measures.duration);
  EXPECT_EQ(ms["path_length"].get<double>(), m.measures.path_length);
  EXPECT_EQ(ms["peak_speed"].get<double>(), m.measures.peak_speed);
  EXPECT_EQ(ms["peak_speed_time"].get<double>(), m.measures.peak_speed_time);
  expect_vector(ok["end_state"]["qd"], m.end_state.qd, "end_state.qd");

  const json& failed = doc["movements"][1];
  EXPECT_EQ(failed["type"], "move");
  EXPECT_EQ(failed["status"], "failed");
  EXPECT_EQ(failed["failure"], json::parse(R"({"phase": "transport", "nlp": "target posture",
                                               "reason": "target unreachable"})"));
  EXPECT_EQ(failed["nlps"][0]["status"], "infeasible");
  EXPECT_TRUE(failed["measures"].is_null());  // no phases, nothing measured
  EXPECT_TRUE(failed["start_time"].is_null());
  EXPECT_TRUE(failed["phases"].empty());
}

TEST(ResultJson, PhasesRoundTripEveryNumber) {
  const Fixture f = make_fixture();
  const json doc = json::parse(result_to_json(f.problem, f.plan));
  const json& phases = doc["movements"][0]["phases"];
  ASSERT_EQ(phases.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const PhaseResult& p = f.plan.movements[0].phases[k];
    const json& ph = phases[k];
    EXPECT_EQ(ph["name"], p.name);
    EXPECT_EQ(ph["kind"], std::string(to_string(p.trajectory.kind())));
    EXPECT_EQ(ph["start_time"].get<double>(), p.start_time);
    EXPECT_EQ(ph["duration"].get<double>(), p.trajectory.duration());
    EXPECT_EQ(ph["steps"].get<int>(), p.timing.steps);
    EXPECT_EQ(ph["time_step"].get<double>(), p.timing.time_step);
    EXPECT_EQ(ph["bounce_used"].get<bool>(), p.bounce_used);
    EXPECT_EQ(ph["min_clearance"].get<double>(), 0.0123);
    EXPECT_EQ(ph["min_clearance_pair"], "palm#3 / bottle");
    EXPECT_EQ(ph["timing"]["status"], "ok");
    EXPECT_EQ(ph["timing"]["rounds"].get<int>(), p.timing.rounds);
    EXPECT_EQ(ph["timing"]["final_duration"].get<double>(), p.timing.final_duration);
    expect_vector(ph["timing"]["peak_velocity"], p.timing.peak_velocity, "peak_velocity");
    expect_vector(ph["samples"]["t"], p.samples.t, p.name + ".t");
    expect_columns(ph["samples"]["q"], p.samples.q, p.name + ".q");
    expect_columns(ph["samples"]["qd"], p.samples.qd, p.name + ".qd");
    expect_columns(ph["samples"]["qdd"], p.samples.qdd, p.name + ".qdd");
    expect_columns(ph["palm"], p.palm, p.name + ".palm");
    expect_vector(ph["start_state"]["qd"], p.trajectory.start_state().qd, "start_state.qd");
    expect_vector(ph["target_state"]["qdd"], p.trajectory.end_state().qdd, "target_state.qdd");
  }
  EXPECT_EQ(phases[0]["kind"], "composite");
  EXPECT_EQ(phases[0]["bounce"]["t_b"], 0.5);
  expect_vector(phases[0]["bounce"]["q"], f.plan.movements[0].phases[0].trajectory.bounce()->q,
                "bounce.q");
  EXPECT_TRUE(phases[1]["bounce"].is_null());
  EXPECT_EQ(phases[1]["kind"], "retreat");
}

TEST(ResultJson, ClosedFormsRebuildFromTheDocument) {
  const Fixture f = make_fixture();
  const json doc = json::parse(result_to_json(f.problem, f.plan));
  for (std::size_t k = 0; k < 2; ++k) {
    const PhaseResult& p = f.plan.movements[0].phases[k];
    const json& ph = doc["movements"][0]["phases"][k];
    const SampledTrajectory again = rebuild(ph).sample(ph["steps"].get<int>());
    ASSERT_EQ(again.samples(), p.samples.samples());
    // Rebuilt from boundary states evaluated at 0 and T: equal up to rounding.
    EXPECT_LT((again.t - p.samples.t).cwiseAbs().maxCoeff(), 1e-12) << p.name;
    EXPECT_LT((again.q - p.samples.q).cwiseAbs().maxCoeff(), 1e-12) << p.name;
    EXPECT_LT((again.qd - p.samples.qd).cwiseAbs().maxCoeff(), 1e-12) << p.name;
    EXPECT_LT((again.qdd - p.samples.qdd).cwiseAbs().maxCoeff(), 1e-11) << p.name;
  }
}

TEST(ResultJson, SameInputSameBytes) {
  const Fixture a = make_fixture();
  const Fixture b = make_fixture();
  EXPECT_EQ(result_to_json(a.problem, a.plan), result_to_json(a.problem, a.plan));
  EXPECT_EQ(result_to_json(a.problem, a.plan), result_to_json(b.problem, b.plan));
  // Only the wall-clock fields differ between runs, and wall_clock = false drops them.
  Plan slower = a.plan;
  slower.solve_ms += 1.0;
  slower.movements[0].solve_ms += 1.0;
  slower.movements[0].nlps[0].solve_ms += 1.0;
  EXPECT_NE(result_to_json(a.problem, a.plan), result_to_json(a.problem, slower));
  const ResultOptions no_clock{.wall_clock = false};
  EXPECT_EQ(result_to_json(a.problem, a.plan, no_clock),
            result_to_json(a.problem, slower, no_clock));
  const json doc = json::parse(result_to_json(a.problem, a.plan, no_clock));
  EXPECT_EQ(doc["solve_ms"], 0.0);
  EXPECT_EQ(doc["movements"][0]["nlps"][0]["solve_ms"], 0.0);
}

TEST(ResultJson, NonFiniteNumbersAreNull) {
  const Fixture f = make_fixture();
  Plan plan = f.plan;
  plan.movements[0].measures.sparc = std::numeric_limits<double>::quiet_NaN();
  plan.movements[0].measures.ldlj = std::numeric_limits<double>::infinity();
  const json doc = json::parse(result_to_json(f.problem, plan));
  EXPECT_TRUE(doc["movements"][0]["measures"]["sparc"].is_null());
  EXPECT_TRUE(doc["movements"][0]["measures"]["ldlj"].is_null());
}

Eigen::Isometry3d to_pose(const json& j) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    X.translation()[r] = j["position"][r].get<double>();
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = j["rotation"][r][c].get<double>();
  }
  return X;
}

TEST(ResultJson, ModelSceneAndTaskFollowTheMovements) {
  Fixture f = make_fixture();
  Problem& p = f.problem;
  Object box{"table", Eigen::Isometry3d(Eigen::Translation3d(-0.7, 0.0, 0.85)),
             Box{{0.9, 2.0, 0.1}}, true};
  Object can{"can", Eigen::Isometry3d(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ())),
             Cylinder{0.03, 0.12}, false};
  Object ball{"ball", Eigen::Isometry3d::Identity(), Sphere{0.05}, false};
  p.scene.objects = {box, can, ball};
  p.scene.targets = {{"spot", Eigen::Isometry3d(Eigen::Translation3d(-0.5, 0.2, 1.0))}};
  p.grasps = {{"can", GraspSpec{Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.01)), 0.06}}};
  p.task[0].object = "can";
  p.task[0].approach = LinearMotion{Eigen::Vector3d::UnitZ(), 0.1};
  const std::string text = result_to_json(p, f.plan);
  const json doc = json::parse(text);
  // After the planner's keys, in this order.
  EXPECT_LT(text.find("\n  \"movements\""), text.find("\n  \"model\""));
  EXPECT_LT(text.find("\n  \"model\""), text.find("\n  \"scene\""));
  EXPECT_LT(text.find("\n  \"scene\""), text.find("\n  \"task\""));

  // The written tree is the one Kinematics evaluates: rebuilt from the document alone, it
  // gives the same frame poses at a posture.
  const json& model = doc["model"];
  const Kinematics kin(p.robot);
  ASSERT_EQ(model["frames"].size(), static_cast<std::size_t>(kin.frame_count()));
  EXPECT_EQ(model["palm_frame"], kin.palm_frame());
  EXPECT_EQ(model["arm"].size(), 7u);
  EXPECT_EQ(model["hand"]["A2"].get<double>(), p.robot.hand.A2);
  Eigen::VectorXd q = p.robot.home;
  q.head(7) += Eigen::VectorXd::LinSpaced(7, -0.4, 0.5);
  q.tail(4) += Eigen::Vector4d(0.2, 0.3, -0.1, 0.4);
  KinematicsData data = kin.make_data();
  kin.forward(q, data);
  std::vector<Eigen::Isometry3d> X(model["frames"].size());
  X[0] = to_pose(model["base"]);
  for (std::size_t k = 1; k < X.size(); ++k) {
    const json& fr = model["frames"][k];
    const DhRow row{fr["alpha"], fr["a"], fr["d"], fr["theta_offset"]};
    double theta = row.theta_offset;
    if (fr["joint"].get<int>() >= 0)
      theta += fr["coupling"].get<double>() * q[fr["joint"].get<int>()];
    X[k] = X[fr["parent"].get<std::size_t>()] * dh_transform(row, theta);
    EXPECT_LT((X[k].matrix() - data.X_WF[k].matrix()).cwiseAbs().maxCoeff(), 1e-14)
        << "frame " << k;
  }
  ASSERT_EQ(model["key_points"].size(), static_cast<std::size_t>(kKeyPointCount));
  EXPECT_EQ(model["key_points"][kElbow]["name"], "elbow");
  EXPECT_EQ(model["key_points"][kElbow]["frame"], kin.key_frame(kElbow));

  // Link shapes and spheres, as the planner has them.
  const json& capsules = model["shapes"]["capsules"];
  ASSERT_EQ(capsules.size(), p.robot.shapes.capsules.size());
  const CapsuleLink& c0 = p.robot.shapes.capsules[0];
  EXPECT_EQ(capsules[0]["name"], c0.name);
  EXPECT_EQ(capsules[0]["frame_from"], kin.key_frame(c0.point_a));
  EXPECT_EQ(capsules[0]["radius"].get<double>(), c0.radius);
  EXPECT_EQ(model["shapes"]["palm_box"]["size"][2].get<double>(),
            2 * p.robot.shapes.palm.half_extents.z());
  EXPECT_EQ(model["shapes"]["body"][0]["name"], "torso");
  const std::vector<CollisionSphere> spheres = make_collision_spheres(p.robot, kin);
  ASSERT_EQ(model["collision_spheres"].size(), spheres.size());
  const CollisionSphere& last = spheres.back();
  const json& s = model["collision_spheres"].back();
  EXPECT_EQ(s["link"], last.link);
  EXPECT_EQ(s["a"]["frame"], last.a.frame);
  EXPECT_EQ(s["a"]["offset"][0].get<double>(), last.a.offset_F.x());
  EXPECT_EQ(s["radius"].get<double>(), last.radius);
  expect_vector(model["q_max"], p.robot.q_max, "q_max");

  // Scene: shapes with their sizes, exact poses; targets and grasps.
  const json& objects = doc["scene"]["objects"];
  ASSERT_EQ(objects.size(), 3u);
  EXPECT_EQ(objects[0]["shape"], json::parse(R"({"type": "box", "size": [0.9, 2.0, 0.1]})"));
  EXPECT_TRUE(objects[0]["support"].get<bool>());
  EXPECT_EQ(objects[1]["shape"],
            json::parse(R"({"type": "cylinder", "radius": 0.03, "height": 0.12})"));
  EXPECT_EQ(objects[2]["shape"], json::parse(R"({"type": "sphere", "radius": 0.05})"));
  EXPECT_EQ(to_pose(objects[1]["pose"]).matrix(), can.X_WO.matrix());
  EXPECT_EQ(doc["scene"]["targets"][0]["name"], "spot");
  EXPECT_EQ(doc["scene"]["grasps"][0]["object"], "can");
  EXPECT_EQ(doc["scene"]["grasps"][0]["width"].get<double>(), 0.06);

  // Task: one entry per movement of the scenario, nulls where a field does not apply.
  ASSERT_EQ(doc["task"].size(), 2u);
  EXPECT_EQ(doc["task"][0]["type"], "pick");
  EXPECT_EQ(doc["task"][0]["object"], "can");
  EXPECT_TRUE(doc["task"][0]["target"].is_null());
  EXPECT_EQ(doc["task"][0]["approach"]["distance"].get<double>(), 0.1);
  EXPECT_TRUE(doc["task"][0]["retreat"].is_null());
  EXPECT_TRUE(doc["task"][1]["posture"].is_null());
}

class ResultFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("hump_result_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  static std::string read_text(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  fs::path dir_;
};

TEST_F(ResultFiles, ResultFileHoldsTheDocument) {
  const Fixture f = make_fixture();
  const fs::path path = dir_ / "out" / "result.json";  // the folder is created
  write_result_file(path.string(), f.problem, f.plan);
  EXPECT_EQ(read_text(path), result_to_json(f.problem, f.plan));
}

TEST_F(ResultFiles, CsvPerMovement) {
  Fixture f = make_fixture();
  f.problem.robot.joint_names[0] = "shoulder_pan";  // the header takes the robot's names
  const std::vector<std::string> files = write_result_csv(dir_.string(), f.problem, f.plan);
  // The failed movement has no phases: no files for it.
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0], (dir_ / "reach_joints.csv").string());
  EXPECT_EQ(files[1], (dir_ / "reach_palm.csv").string());
  const MovementResult& m = f.plan.movements[0];
  const int n0 = m.phases[0].samples.samples(), n1 = m.phases[1].samples.samples();

  // Joints: every planner sample of every phase, t from the task start.
  std::istringstream joints(read_text(files[0]));
  std::string header;
  std::getline(joints, header);
  EXPECT_TRUE(header.starts_with("t,phase,q_shoulder_pan,q_joint_2,")) << header;
  EXPECT_NE(header.find(",q_f3,qd_shoulder_pan,"), std::string::npos) << header;
  EXPECT_TRUE(header.ends_with(",qdd_f2,qdd_f3")) << header;
  std::vector<std::string> rows;
  for (std::string line; std::getline(joints, line);) rows.push_back(line);
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(n0 + n1));
  // The first retreat row: its global time, the phase name, then q1 exactly.
  std::istringstream row(rows[static_cast<std::size_t>(n0)]);
  std::string t, phase, q1;
  std::getline(row, t, ',');
  std::getline(row, phase, ',');
  std::getline(row, q1, ',');
  EXPECT_EQ(std::stod(t), m.phases[1].start_time);
  EXPECT_EQ(phase, "retreat");
  EXPECT_EQ(std::stod(q1), m.phases[1].samples.q(0, 0));

  // Palm: the shared boundary instant once, so that `hump metrics` reads it.
  const HandPath path = read_hand_path_csv(fs::path(files[1]));
  ASSERT_EQ(path.size(), n0 + n1 - 1);
  EXPECT_EQ(path.t()(n0), m.phases[1].start_time + m.phases[1].samples.t[1]);
  EXPECT_EQ(path.position().col(n0 - 1), m.phases[0].palm.col(n0 - 1));
  EXPECT_EQ(path.position().col(n0 + n1 - 2), m.phases[1].palm.col(n1 - 1));
}

}  // namespace
}  // namespace hump
