// verify_plan on the repository's example scenarios, planned here with plan_task: clean as
// planned and after a round trip through the result file; and with faults injected — an
// obstacle in the palm's path, a transport dipping through the table, a phase sped up past the
// velocity limit, jumps between phases, fingers cutting through the grasped object — each
// reported with its movement, phase, what and when.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "hump/io/result_json.hpp"
#include "hump/io/result_reader.hpp"
#include "hump/io/scenario_file.hpp"
#include "hump/plan/planner.hpp"
#include "hump/robot/kinematics.hpp"
#include "hump/verify/verify.hpp"

namespace hump {
namespace {

struct Planned {
  Problem problem;
  Plan plan;
};

// Each example planned once per test binary.
const Planned& planned(const std::string& name) {
  static std::map<std::string, Planned> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    Problem problem =
        read_scenario_file(std::string(HUMP_SOURCE_DIR) + "/examples/scenarios/" + name + ".yaml");
    Plan plan = plan_task(problem);
    it = cache.emplace(name, Planned{std::move(problem), std::move(plan)}).first;
  }
  return it->second;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

const ObstacleDistance& row(const PhaseReport& p, const std::string& obstacle) {
  for (const ObstacleDistance& d : p.distances)
    if (d.obstacle == obstacle) return d;
  throw std::runtime_error("no distance row " + obstacle);
}

const IntendedContact* contact(const PhaseReport& p, const std::string& reason) {
  for (const IntendedContact& c : p.contacts)
    if (c.reason == reason) return &c;
  return nullptr;
}

Eigen::Vector3d palm_at(const RobotModel& robot, const Eigen::VectorXd& q) {
  const Kinematics kin(robot);
  KinematicsData d = kin.make_data();
  kin.forward(q, d);
  return kin.point(d, kPalm);
}

bool is_hand_or_wrist(const std::string& part) {
  return part == "palm" || part == "hand_body" || part.rfind("f1_", 0) == 0 ||
         part.rfind("f2_", 0) == 0 || part.rfind("f3_", 0) == 0;
}

TEST(VerifyExamples, MoveAndPickPlaceMoveAreClean) {
  for (const std::string& name : {std::string("move_free"), std::string("pick_place_move")}) {
    const Planned& p = planned(name);
    ASSERT_TRUE(p.plan.ok()) << name;
    const VerifyReport r = verify_plan(p.problem, p.plan);
    EXPECT_TRUE(r.clean()) << name << "\n" << joined(r.violations());
    ASSERT_EQ(r.movements.size(), p.plan.movements.size());
    for (size_t m = 0; m < r.movements.size(); ++m) {
      ASSERT_EQ(r.movements[m].phases.size(), p.plan.movements[m].phases.size());
      for (size_t j = 0; j < r.movements[m].phases.size(); ++j) {
        const PhaseReport& ph = r.movements[m].phases[j];
        const double T = p.plan.movements[m].phases[j].trajectory.duration();
        EXPECT_GE(ph.samples, static_cast<int>(T / 1e-3));  // 1 ms resampling
        EXPECT_LE(ph.samples, static_cast<int>(T / 1e-3) + 2);
        for (const ObstacleDistance& d : ph.distances) EXPECT_GT(d.distance, 0.0) << d.obstacle;
        EXPECT_LE(ph.peak_velocity_ratio, 1.0 + 1e-9);
        EXPECT_LE(ph.peak_acceleration_ratio, 1.0 + 1e-9);
        EXPECT_LE(ph.pose.position_error, p.problem.settings.position_tolerance + 1e-6);
      }
    }
    EXPECT_GT(r.samples, 4000);
  }
}

TEST(VerifyExamples, PickPlaceReportsItsGraspContactsAsIntended) {
  const Planned& p = planned("pick_place_move");
  const VerifyReport r = verify_plan(p.problem, p.plan);
  const MovementReport& pick = r.movements[0];
  ASSERT_EQ(pick.phases.size(), 3u);
  const IntendedContact* grasp = contact(pick.phases[1], "grasp");
  ASSERT_NE(grasp, nullptr);
  EXPECT_EQ(grasp->other, "bottle");
  EXPECT_TRUE(is_hand_or_wrist(grasp->part)) << grasp->part;
  EXPECT_FALSE(grasp->violation);
  // The retreat lifts the carried bottle off the table and holds it in the hand.
  EXPECT_EQ(pick.phases[2].held, "bottle");
  ASSERT_NE(contact(pick.phases[2], "lift-off"), nullptr);
  EXPECT_EQ(contact(pick.phases[2], "lift-off")->other, "table");
  ASSERT_NE(contact(pick.phases[2], "held"), nullptr);
  // The carried object leaves the obstacle rows while it is held.
  for (const ObstacleDistance& d : pick.phases[2].distances) EXPECT_NE(d.obstacle, "bottle");
  // The stop at the grasp: the arm arrives and leaves at rest, velocity and acceleration 0.
  const Jump& entry = pick.phases[2].entry;
  EXPECT_EQ(entry.stop, "grasp");
  EXPECT_LT(entry.rest_velocity, 1e-12);
  EXPECT_LT(entry.rest_acceleration, 1e-12);
  EXPECT_LT(entry.position, 1e-12);
  EXPECT_FALSE(entry.violation);
  // The place sets it down, releases it, and it is an obstacle again afterwards.
  const MovementReport& place = r.movements[1];
  ASSERT_NE(contact(place.phases[1], "set-down"), nullptr);
  ASSERT_NE(contact(place.phases[2], "release"), nullptr);
  EXPECT_EQ(place.phases[2].entry.stop, "release");
  EXPECT_GT(row(r.movements[2].phases[0], "bottle").distance, 0.0);
}

TEST(VerifyExamples, ATouchingGraspIsAllowed) {
  // The bottle 12 mm wider than planned (the grasp width kept; the fingers keep ~4.6 mm off
  // it as planned): the fingers now press ~1.4 mm into it
  // at the grasp, which is what a grasp does.
  Planned p = planned("pick_place_move");
  bool found = false;
  for (Object& o : p.problem.scene.objects)
    if (o.name == "bottle") {
      std::get<Cylinder>(o.shape).radius += 0.006;
      found = true;
    }
  ASSERT_TRUE(found);
  bool grasp_found = false;
  for (auto& [name, g] : p.problem.grasps)
    if (name == "bottle") {
      g.width = 0.092;
      grasp_found = true;
    }
  if (!grasp_found) p.problem.grasps.push_back({"bottle", GraspSpec{Eigen::Isometry3d::Identity(), 0.092}});
  const VerifyReport r = verify_plan(p.problem, p.plan);
  const IntendedContact* grasp = contact(r.movements[0].phases[1], "grasp");
  ASSERT_NE(grasp, nullptr);
  EXPECT_TRUE(grasp->touching);
  EXPECT_LT(grasp->distance, 0.0);
  EXPECT_FALSE(grasp->violation);
  const IntendedContact* held = contact(r.movements[0].phases[2], "held");
  ASSERT_NE(held, nullptr);
  EXPECT_TRUE(held->touching);
  EXPECT_TRUE(r.movements[0].phases[1].clean()) << joined(r.violations());
  EXPECT_TRUE(r.movements[0].phases[2].clean()) << joined(r.violations());
}

// Regression: with the approach printed in the paper read along y_G (the fingers' closing
// direction) and the planner skipping finger–target pairs, F1/F2 cut 14.6 mm into the bottle
// during the approach; the grasp also left the distal links inside small objects. Now the
// approach descends (drink_pick.yaml), the fingers keep clearance 0 from the target in the
// planner's model and the grip opens for the fingertips: the pick is clean on true geometry.
TEST(VerifyExamples, DrinkPickIsClean) {
  const Planned& p = planned("drink_pick");
  ASSERT_TRUE(p.plan.ok());
  const VerifyReport r = verify_plan(p.problem, p.plan);
  EXPECT_TRUE(r.violations().empty()) << joined(r.violations());
  // The fingers end off the bottle at the grasp: the allowed contact is a gap, no depth.
  for (const PhaseReport& ph : r.movements[0].phases)
    for (const IntendedContact& c : ph.contacts)
      if (c.reason == "grasp") {
        EXPECT_GT(c.reference, 0.0) << c.part;
      }
  // The task ends at rest: its last retreat is the rest-to-rest direct movement.
  EXPECT_EQ(r.task_end.stop, "task end");
  EXPECT_LT(r.task_end.rest_velocity, 1e-12);
  EXPECT_LT(r.task_end.rest_acceleration, 1e-12);
  EXPECT_FALSE(r.task_end.violation);
  EXPECT_TRUE(p.plan.movements.back().retreat_ends_at_rest);
}

// Regression: the approach was the paper's (26), which stops with q̈ = −5Δ/T² (0.167 rad/s² at
// the drink's grasp), and the task ended in the last retreat's (29) motion (0.265 rad/s); verify
// allowed both. A stop that is not at rest, and a task that ends moving, are violations now.
TEST(VerifyFaults, AStopOrATaskEndNotAtRestIsAViolation) {
  const Planned& base = planned("drink_pick");
  ASSERT_TRUE(base.plan.ok());
  {
    // The approach replaced by (26): same ends, q̈(T) = −5Δ/T².
    Planned p = base;
    PhaseResult& app = p.plan.movements[0].phases[1];
    ASSERT_EQ(app.name, "approach");
    const Phase& a = app.trajectory;
    const double T = a.duration();
    const Eigen::VectorXd delta = a.target_position() - a.start_position();
    const JointState start = a.start_state();
    const JointState end{a.target_position(), Eigen::VectorXd::Zero(delta.size()), -5.0 / (T * T) * delta};
    const JointState start26{start.q, 1.25 / T * delta, Eigen::VectorXd::Zero(delta.size())};
    app.trajectory = Phase::direct(start26, end, T);
    // Keep the transport's hand-over continuous so that only the stop is at fault.
    PhaseResult& tran = p.plan.movements[0].phases[0];
    tran.trajectory = Phase::direct(tran.trajectory.start_state(), start26, tran.trajectory.duration());
    const VerifyReport r = verify_plan(p.problem, p.plan);
    const Jump& grasp = r.movements[0].phases[2].entry;
    EXPECT_EQ(grasp.stop, "grasp");
    EXPECT_TRUE(grasp.violation);
    EXPECT_NEAR(grasp.rest_acceleration, (5.0 / (T * T) * delta).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_FALSE(r.movements[0].phases[1].entry.violation);
    EXPECT_FALSE(r.clean());
    bool named = false;
    for (const std::string& v : r.violations()) named |= v.find("stop (grasp)") != std::string::npos;
    EXPECT_TRUE(named) << joined(r.violations());
  }
  {
    // The last retreat as (29): the task ends moving.
    Planned p = base;
    PhaseResult& ret = p.plan.movements[0].phases.back();
    ASSERT_EQ(ret.name, "retreat");
    ret.trajectory = Phase::retreat(ret.trajectory.start_position(), ret.trajectory.target_position(),
                                    ret.trajectory.duration());
    VerifyReport r = verify_plan(p.problem, p.plan);
    EXPECT_TRUE(r.task_end.violation);
    EXPECT_GT(r.task_end.rest_velocity, 1e-3);
    EXPECT_FALSE(r.clean());
    // Unless the scenario asks for a hand-over at the end: then only continuity is checked.
    p.problem.settings.hand_over_at_end = true;
    r = verify_plan(p.problem, p.plan);
    EXPECT_EQ(r.task_end.stop, "hand-over");
    EXPECT_FALSE(r.task_end.violation);
    for (const std::string& v : r.violations()) EXPECT_EQ(v.find("task end"), std::string::npos) << v;
  }
}

TEST(VerifyExamples, WithoutApproachesAndRetreatsTheContactWindowsMoveToTheTransports) {
  // pick_place_move's task with no approach or retreat, and a plan made of one slow direct
  // transport per movement through the planned grasp and place postures: the grasp ends the
  // pick's transport, the lift-off and the set-down are in the place's, the release opens
  // move_home's.
  const Planned& base = planned("pick_place_move");
  Problem problem = base.problem;
  for (int m = 0; m < 2; ++m) {
    problem.task[m].approach.reset();
    problem.task[m].retreat.reset();
  }
  const Eigen::VectorXd q_grasp = base.plan.movements[0].phases[1].trajectory.end_state().q;
  const Eigen::VectorXd q_place = base.plan.movements[1].phases[1].trajectory.end_state().q;
  // A move to a posture keeps the hand as it is (no release posture without a retreat).
  Eigen::VectorXd q_home = problem.start_posture;
  q_home.tail(RobotModel::kHandJoints) = q_place.tail(RobotModel::kHandJoints);
  const Eigen::VectorXd stops[4] = {problem.start_posture, q_grasp, q_place, q_home};
  Plan plan;
  double clock = 0.0;
  for (int m = 0; m < 3; ++m) {
    MovementResult mr;
    mr.name = problem.task[m].name;
    mr.type = problem.task[m].type;
    mr.failure = FailureKind::kNone;
    const Phase phase = Phase::direct(JointState::at_rest(stops[m]), JointState::at_rest(stops[m + 1]), 20.0);
    mr.phases.push_back(PhaseResult{"transport", phase, {}, clock, {}, {}, false, 0.0, ""});
    clock += phase.duration();
    plan.movements.push_back(mr);
  }
  const VerifyReport r = verify_plan(problem, plan);
  const PhaseReport& pick = r.movements[0].phases[0];
  const IntendedContact* grasp = contact(pick, "grasp");
  ASSERT_NE(grasp, nullptr);
  EXPECT_LT(grasp->time, pick.start_time + pick.duration + 1e-9);
  EXPECT_GT(grasp->time, pick.start_time + pick.duration - 0.25 - 1e-9);  // the window
  EXPECT_FALSE(pick.pose.violation) << pick.pose.target;                  // at the grasp
  const PhaseReport& carry = r.movements[1].phases[0];
  EXPECT_EQ(carry.held, "bottle");
  EXPECT_EQ(carry.entry.stop, "grasp");
  ASSERT_NE(contact(carry, "lift-off"), nullptr);
  ASSERT_NE(contact(carry, "held"), nullptr);
  ASSERT_NE(contact(carry, "set-down"), nullptr);
  EXPECT_FALSE(carry.pose.violation) << carry.pose.target;
  const PhaseReport& home = r.movements[2].phases[0];
  EXPECT_EQ(home.entry.stop, "release");
  EXPECT_TRUE(home.held.empty());
  ASSERT_NE(contact(home, "release"), nullptr);
  EXPECT_LT(contact(home, "release")->time, home.start_time + 0.25 + 1e-9);
  EXPECT_FALSE(home.pose.violation);
  for (const MovementReport& m : r.movements) EXPECT_FALSE(m.phases[0].entry.violation);
}

TEST(VerifyExamples, RoundTripThroughTheResultFileGivesTheSameReport) {
  const Planned& p = planned("pick_place_move");
  const std::string path = (std::filesystem::temp_directory_path() / "hump_verify_roundtrip.json").string();
  write_result_file(path, p.problem, p.plan);
  const ResultDocument doc = read_result_file(path);
  std::filesystem::remove(path);
  const VerifyReport a = verify_plan(p.problem, p.plan);
  const VerifyReport b = verify_plan(p.problem, doc.plan);
  EXPECT_TRUE(b.clean()) << joined(b.violations());
  ASSERT_EQ(a.movements.size(), b.movements.size());
  EXPECT_EQ(a.samples, b.samples);
  for (size_t m = 0; m < a.movements.size(); ++m)
    for (size_t j = 0; j < a.movements[m].phases.size(); ++j) {
      const PhaseReport &x = a.movements[m].phases[j], &y = b.movements[m].phases[j];
      ASSERT_EQ(x.distances.size(), y.distances.size());
      for (size_t k = 0; k < x.distances.size(); ++k) {
        EXPECT_NEAR(x.distances[k].distance, y.distances[k].distance, 1e-9);
        EXPECT_EQ(x.distances[k].part, y.distances[k].part);
      }
      EXPECT_NEAR(x.pose.position_error, y.pose.position_error, 1e-12);
      EXPECT_NEAR(x.peak_velocity_ratio, y.peak_velocity_ratio, 1e-9);
    }
}

TEST(VerifyFaults, AnObstacleInThePalmPathIsACollisionOfThatMovementAndPhase) {
  Planned p = planned("move_free");
  const PhaseResult& phase = p.plan.movements[0].phases[0];
  const double T = phase.trajectory.duration();
  const Eigen::Vector3d p_mid = palm_at(p.problem.robot, phase.trajectory.evaluate(T / 2).q);
  Object intruder;
  intruder.name = "intruder";
  intruder.shape = Box{Eigen::Vector3d(0.04, 0.04, 0.04)};
  intruder.X_WO.translation() = p_mid;
  p.problem.scene.objects.push_back(intruder);
  const VerifyReport r = verify_plan(p.problem, p.plan);
  EXPECT_FALSE(r.clean());
  const ObstacleDistance& d = row(r.movements[0].phases[0], "intruder");
  EXPECT_TRUE(d.violation);
  EXPECT_LT(d.distance, -0.01);  // the palm box passes through its centre
  EXPECT_TRUE(is_hand_or_wrist(d.part)) << d.part;
  EXPECT_NEAR(d.time, phase.start_time + T / 2, 0.5);
  const std::string v = joined(r.violations());
  EXPECT_NE(v.find("reach / transport: collision"), std::string::npos) << v;
  EXPECT_NE(v.find("intruder"), std::string::npos) << v;
}

TEST(VerifyFaults, ATransportDippingThroughTheTableIsReported) {
  // The place's transport replaced by a composite whose bounce posture puts the palm 5 cm or
  // more below the table top (found here by forward kinematics).
  Planned p = planned("pick_place_move");
  PhaseResult& tran = p.plan.movements[1].phases[0];
  ASSERT_EQ(tran.name, "transport");
  const JointState start = tran.trajectory.start_state(), end = tran.trajectory.end_state();
  const double T = tran.trajectory.duration();
  // The composite is the direct movement plus (θ_b − θ₀)·s(τ), s(t_b) = 1: at its middle it
  // is the direct movement's middle moved by θ_b − θ₀.
  const Eigen::VectorXd middle = Phase::direct(start, end, T).evaluate(T / 2).q;
  const double table_top = 0.9;
  // Arm joints that put the palm 10 cm below the table top: Gauss–Newton on its height.
  const Kinematics kin(p.problem.robot);
  KinematicsData kd = kin.make_data();
  Eigen::Matrix3Xd J(3, start.q.size());
  Eigen::VectorXd q = middle;
  const double goal = table_top - 0.10;
  for (int it = 0; it < 100; ++it) {
    kin.forward(q, kd);
    const double z = kin.point(kd, kPalm).z();
    if (z < goal) break;
    kin.key_point_jacobian(kd, kPalm, J);
    const Eigen::VectorXd jz = J.row(2).head(7).transpose();
    q.head(7) -= jz * (z - goal + 0.01) / jz.squaredNorm();
  }
  std::optional<Eigen::VectorXd> offset;
  if (palm_at(p.problem.robot, q).z() < table_top - 0.05) offset = q - middle;
  ASSERT_TRUE(offset.has_value());
  tran.trajectory = Phase::composite(start, end, Bounce{start.q + *offset, 0.5}, T);
  const VerifyReport r = verify_plan(p.problem, p.plan);
  EXPECT_TRUE(r.movements[0].clean()) << joined(r.violations());
  const PhaseReport& ph = r.movements[1].phases[0];
  const ObstacleDistance& d = row(ph, "table");
  EXPECT_TRUE(d.violation);
  EXPECT_LT(d.distance, -0.02);
  EXPECT_GT(d.time, tran.start_time);
  EXPECT_LT(d.time, tran.start_time + T);
  EXPECT_FALSE(ph.entry.violation);  // the composite keeps the boundary states
  EXPECT_NE(joined(r.violations()).find("place_bottle / transport: collision"), std::string::npos);
}

TEST(VerifyFaults, AShortenedPhaseExceedsTheVelocityLimitOfTheRightJoint) {
  Planned p = planned("move_free");
  PhaseResult& ph = p.plan.movements[0].phases[0];
  const RobotModel& robot = p.problem.robot;
  const VerifyReport before = verify_plan(p.problem, p.plan);
  const double ratio = before.movements[0].phases[0].peak_velocity_ratio;
  ASSERT_GT(ratio, 0.05);
  // 1.5 × the limit at the peak.
  ph.trajectory = ph.trajectory.with_duration(ph.trajectory.duration() * ratio / 1.5);
  // The worst joint, found independently by dense sampling of the sped-up phase.
  int worst = -1;
  double worst_ratio = 0.0, worst_speed = 0.0;
  const double T = ph.trajectory.duration();
  for (int i = 0; i <= 20000; ++i) {
    const JointSample s = ph.trajectory.evaluate(T * i / 20000);
    for (int k = 0; k < robot.dof(); ++k)
      if (std::abs(s.qd[k]) / robot.omega_max[k] > worst_ratio) {
        worst_ratio = std::abs(s.qd[k]) / robot.omega_max[k];
        worst_speed = std::abs(s.qd[k]);
        worst = k;
      }
  }
  ASSERT_NEAR(worst_ratio, 1.5, 0.01);
  const VerifyReport r = verify_plan(p.problem, p.plan);
  EXPECT_FALSE(r.clean());
  const PhaseReport& out = r.movements[0].phases[0];
  const LimitViolation* v = nullptr;
  for (const LimitViolation& l : out.limits)
    if (l.kind == "velocity") v = &l;
  ASSERT_NE(v, nullptr) << joined(r.violations());
  EXPECT_EQ(v->joint, worst);
  EXPECT_NEAR(std::abs(v->value), worst_speed, 1e-3 * worst_speed);
  EXPECT_NEAR(std::abs(v->limit), robot.omega_max[worst], 1e-12);
  EXPECT_GT(v->samples, 1);
  EXPECT_GE(v->time, 0.0);
  EXPECT_LE(v->time, T);
  EXPECT_NEAR(out.peak_velocity_ratio, 1.5, 0.01);
  EXPECT_NE(joined(r.violations()).find("reach / transport: velocity limit: q" +
                                        std::to_string(worst + 1)),
            std::string::npos);
}

TEST(VerifyFaults, JumpsInPositionOrVelocityBetweenMovementsAreReported) {
  const Planned& base = planned("pick_place_move");
  for (int what = 0; what < 2; ++what) {
    Planned p = base;
    PhaseResult& tran = p.plan.movements[1].phases[0];
    JointState start = tran.trajectory.start_state();
    if (what == 0) start.q[2] += 0.01;
    else start.qd[4] += 0.05;
    tran.trajectory = Phase::direct(start, tran.trajectory.end_state(), tran.trajectory.duration());
    const VerifyReport r = verify_plan(p.problem, p.plan);
    const Jump& j = r.movements[1].phases[0].entry;
    EXPECT_TRUE(j.violation) << what;
    EXPECT_TRUE(j.stop.empty());
    EXPECT_EQ(j.where, "pick_bottle: retreat -> place_bottle: transport");
    if (what == 0) {
      EXPECT_NEAR(j.position, 0.01, 1e-12);
      EXPECT_EQ(j.position_joint, 2);
    } else {
      EXPECT_LT(j.position, 1e-12);
      EXPECT_NEAR(j.velocity, 0.05, 1e-12);
      EXPECT_EQ(j.velocity_joint, 4);
    }
    EXPECT_FALSE(r.clean());
    EXPECT_NE(joined(r.violations()).find("place_bottle / transport: jump"), std::string::npos);
  }
}

TEST(VerifyFaults, FingersClosingThroughTheObjectBeforeTheGraspAreNotAGrasp) {
  // The pick's approach replaced by a composite that closes the fingers 0.6 rad further late
  // in the approach (the bounce term adds θ_b − θ₀ at t_b), then opens them to the planned
  // grasp: deeper than the grasp itself.
  Planned p = planned("pick_place_move");
  PhaseResult& app = p.plan.movements[0].phases[1];
  ASSERT_EQ(app.name, "approach");
  const RobotModel& robot = p.problem.robot;
  Eigen::VectorXd squeeze = app.trajectory.start_state().q;
  for (int f = 0; f < 3; ++f) squeeze[robot.finger_index(f)] += 0.6;
  app.trajectory = Phase::composite(app.trajectory.start_state(), app.trajectory.end_state(),
                                    Bounce{squeeze, 0.8}, app.trajectory.duration());
  const VerifyReport r = verify_plan(p.problem, p.plan);
  const IntendedContact* grasp = contact(r.movements[0].phases[1], "grasp");
  ASSERT_NE(grasp, nullptr);
  EXPECT_TRUE(grasp->violation);
  EXPECT_GT(grasp->excess, 0.002);
  EXPECT_NE(joined(r.violations()).find("pick_bottle / approach: contact (grasp)"), std::string::npos)
      << joined(r.violations());
}

TEST(VerifyReporting, SummaryAndJsonAgreeWithTheReport) {
  Planned p = planned("move_free");
  const VerifyReport clean = verify_plan(p.problem, p.plan);
  const std::string text = verify_summary(clean);
  EXPECT_NE(text.find("CLEAN"), std::string::npos) << text;
  EXPECT_NE(text.find("reach (move)"), std::string::npos) << text;
  const nlohmann::json j = nlohmann::json::parse(verify_to_json(clean));
  EXPECT_EQ(j["schema"], "hump.verify/2");
  EXPECT_EQ(j["status"], "ok");
  // One spelling of success in every hump document: "status": "ok" at each level, no "clean".
  EXPECT_EQ(j["movements"][0]["status"], "ok");
  EXPECT_EQ(j["movements"][0]["phases"][0]["status"], "ok");
  EXPECT_FALSE(j.contains("clean"));
  EXPECT_FALSE(j["movements"][0].contains("clean"));
  EXPECT_EQ(j["samples"], clean.samples);
  EXPECT_TRUE(j["violations"].empty());
  EXPECT_EQ(j["movements"][0]["phases"][0]["samples"], clean.movements[0].phases[0].samples);
  EXPECT_EQ(j["options"]["sample_period"], 1e-3);

  p.plan.movements[0].phases[0].trajectory =
      p.plan.movements[0].phases[0].trajectory.with_duration(0.5);
  const VerifyReport bad = verify_plan(p.problem, p.plan);
  const nlohmann::json jb = nlohmann::json::parse(verify_to_json(bad));
  EXPECT_EQ(jb["status"], "violation");
  EXPECT_EQ(jb["movements"][0]["status"], "violation");
  EXPECT_EQ(jb["violations"].size(), bad.violations().size());
  EXPECT_NE(verify_summary(bad).find("VIOLATION"), std::string::npos);
}

TEST(VerifyInputs, APlanOfAnotherTaskIsRejectedAndAFailedMovementHasNothingToCheck) {
  Planned p = planned("move_free");
  Plan renamed = p.plan;
  renamed.movements[0].name = "elsewhere";
  const auto mismatch = find_plan_mismatch(p.problem, renamed);
  ASSERT_TRUE(mismatch.has_value());
  EXPECT_EQ(mismatch->field, "movements[0].name");
  EXPECT_THROW(verify_plan(p.problem, renamed), std::invalid_argument);

  Plan failed = p.plan;
  failed.movements[0].failure = FailureKind::kTargetPosture;
  failed.movements[0].phases.clear();
  failed.movements[0].failure_reason = "target unreachable";
  const VerifyReport r = verify_plan(p.problem, failed);
  ASSERT_EQ(r.movements.size(), 1u);
  EXPECT_FALSE(r.movements[0].planned);
  EXPECT_NE(r.movements[0].failure.find("target unreachable"), std::string::npos);
  EXPECT_TRUE(r.clean());

  VerifyOptions bad;
  bad.sample_period = 0.0;
  EXPECT_THROW(verify_plan(p.problem, p.plan, bad), std::invalid_argument);
}

}  // namespace
}  // namespace hump

namespace hump {
namespace {

// exact_below skips what its bound keeps far: the verdict, every violation and every distance
// below the bound are those of the full check; a row never nearer holds a lower bound.
TEST(VerifyOptionsExactBelow, SameVerdictAndTheSameDistancesBelowIt) {
  for (const char* name : {"pick_place_move", "drink_pick"}) {
    Planned p = planned(name);
    // An intruder so that there is a violation to find as well.
    const PhaseResult& phase = p.plan.movements[0].phases[0];
    Object intruder;
    intruder.name = "intruder";
    intruder.shape = Box{Eigen::Vector3d(0.04, 0.04, 0.04)};
    intruder.X_WO.translation() =
        palm_at(p.problem.robot, phase.trajectory.evaluate(phase.trajectory.duration() / 2).q);
    p.problem.scene.objects.push_back(intruder);
    const VerifyReport full = verify_plan(p.problem, p.plan);
    VerifyOptions o;
    o.exact_below = 0.02;
    const VerifyReport fast = verify_plan(p.problem, p.plan, o);
    EXPECT_EQ(full.clean(), fast.clean()) << name;
    EXPECT_EQ(full.violations(), fast.violations()) << name;
    ASSERT_EQ(full.movements.size(), fast.movements.size());
    int below = 0, bounded = 0;
    for (std::size_t m = 0; m < full.movements.size(); ++m)
      for (std::size_t k = 0; k < full.movements[m].phases.size(); ++k) {
        const auto& a = full.movements[m].phases[k].distances;
        const auto& b = fast.movements[m].phases[k].distances;
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t r = 0; r < a.size(); ++r) {
          if (a[r].distance < o.exact_below) {
            ++below;
            EXPECT_DOUBLE_EQ(a[r].distance, b[r].distance) << name << " " << a[r].obstacle;
            EXPECT_EQ(a[r].part, b[r].part) << name << " " << a[r].obstacle;
          } else {
            ++bounded;
            EXPECT_LE(b[r].distance, a[r].distance + 1e-12) << name << " " << a[r].obstacle;
            EXPECT_GE(b[r].distance, o.exact_below) << name << " " << a[r].obstacle;
          }
        }
      }
    EXPECT_GT(below, 0) << name;
    EXPECT_GT(bounded, 0) << name;
  }
  VerifyOptions bad;
  bad.exact_below = 0.0;
  EXPECT_THROW(verify_plan(planned("move_free").problem, planned("move_free").plan, bad),
               std::invalid_argument);
}

}  // namespace
}  // namespace hump
