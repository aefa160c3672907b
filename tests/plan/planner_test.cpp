// The planner end to end: the example scenarios plan, every phase is continuous with the next
// (except at the deliberate stops), reaches its target, and passes an independent dense check;
// failures say which movement, phase and NLP; random reachable targets (seeded).
#include "hump/plan/planner.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <random>
#include <stdexcept>
#include <string>

#include "../support/property_env.hpp"
#include "../support/random_posture.hpp"
#include "hump/io/result_json.hpp"
#include "hump/io/scenario_file.hpp"
#include "hump/detail/phase_check.hpp"
#include "hump/plan/target_posture.hpp"
#include "hump/robot/aros.hpp"
#include "hump/verify/verify.hpp"

namespace hump {
namespace {

std::string scenario(const std::string& name) {
  return std::string(HUMP_SOURCE_DIR) + "/examples/scenarios/" + name + ".yaml";
}

double max_diff(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

// Checks continuity between consecutive phases of the whole task. At a grasp or release (the
// end of an approach) the arm stops: velocity 0 on both sides, the acceleration may jump.
void expect_continuous(const Plan& plan, const Eigen::VectorXd& start) {
  JointState prev = JointState::at_rest(start);
  bool stop = true;
  for (const auto& m : plan.movements) {
    for (const auto& ph : m.phases) {
      const JointState s = ph.trajectory.start_state();
      EXPECT_LT(max_diff(s.q, prev.q), 1e-9) << m.name << "/" << ph.name;
      EXPECT_LT(max_diff(s.qd, prev.qd), 1e-9) << m.name << "/" << ph.name;
      if (!stop) {
        EXPECT_LT(max_diff(s.qdd, prev.qdd), 1e-9) << m.name << "/" << ph.name;
      }
      prev = ph.trajectory.end_state();
      stop = ph.name == "approach";
      if (stop) {
        EXPECT_LT(prev.qd.cwiseAbs().maxCoeff(), 1e-12);
      }
    }
  }
}

TEST(Planner, ExampleScenariosPlanContinuouslyAndPassTheDenseCheck) {
  for (const char* name : {"move_free", "drink_pick", "pick_place_move"}) {
    const Problem problem = read_scenario_file(scenario(name));
    const Plan plan = plan_task(problem);
    ASSERT_TRUE(plan.ok()) << name << ": " << plan.movements.back().failure_reason;
    ASSERT_EQ(plan.movements.size(), problem.task.size());
    expect_continuous(plan, problem.start_posture);
    const Kinematics kin(problem.robot);
    for (const auto& m : plan.movements) {
      EXPECT_GE(m.measures.nmu, 1) << name << "/" << m.name;
      EXPECT_GT(m.measures.duration, 0.5) << name << "/" << m.name;
      for (const auto& ph : m.phases) {
        EXPECT_GE(ph.min_clearance, 0.0) << name << "/" << m.name << "/" << ph.name;
        EXPECT_LE(ph.timing.peak_velocity.maxCoeff(), problem.robot.omega_max.maxCoeff() + 1e-12);
        EXPECT_LE(ph.timing.peak_acceleration.maxCoeff(),
                  problem.robot.alpha_max.maxCoeff() + 1e-12);
        // Samples are the closed form at t_i = iT/N.
        const int n = ph.samples.samples() - 1;
        EXPECT_EQ(n, ph.timing.steps);
        EXPECT_NEAR(ph.samples.t[n], ph.trajectory.duration(), 1e-12);
      }
    }
  }
}

// The paper's convention: a movement's measures leave its retreat to the next movement.
TEST(Planner, MeasuresLeaveTheRetreatToTheNextMovement) {
  const Problem problem = read_scenario_file(scenario("pick_place_move"));
  const Plan plan = plan_task(problem);
  ASSERT_TRUE(plan.ok());
  const MovementResult& pick = plan.movements[0];
  ASSERT_EQ(pick.phases.back().name, "retreat");
  const double retreat = pick.phases.back().trajectory.duration();
  EXPECT_NEAR(pick.measures_all_phases.duration - pick.measures.duration, retreat, 1e-9);
  EXPECT_EQ(pick.measures.nmu, 1);             // transport + approach: one bell
  EXPECT_GE(pick.measures_all_phases.nmu, 2);  // the retreat rises again after the grasp stop
}

// Issue 3: pick, place and move in an obstacle-free scene each have one movement unit, and
// the task is continuous. (The pick has no retreat: docs/planner.md, "Hand-offs".)
TEST(Planner, ObstacleFreePickPlaceMoveHaveOneMovementUnitEach) {
  const Problem problem = read_scenario_file(std::string(HUMP_SOURCE_DIR) +
                                             "/tests/data/scenarios/pick_place_move_free.yaml");
  const Plan plan = plan_task(problem);
  ASSERT_TRUE(plan.ok()) << plan.movements.back().failure_reason;
  ASSERT_EQ(plan.movements.size(), 3u);
  expect_continuous(plan, problem.start_posture);
  for (const auto& m : plan.movements) EXPECT_EQ(m.measures.nmu, 1) << m.name;
  EXPECT_EQ(plan.movements[1].phases.size(), 3u) << "place: transport, approach, retreat";
}

// Regression: the drink pick's transport slowed before its moving hand-off to the approach
// (speed 0.0572 → 0.0554 → 0.0648 m/s, a second unit); the hand-off timing removes the dip.
TEST(Planner, TransportIntoAnApproachKeepsOneMovementUnit) {
  const Problem problem = read_scenario_file(scenario("drink_pick"));
  const Plan plan = plan_task(problem);
  ASSERT_TRUE(plan.ok());
  const MovementResult& pick = plan.movements[0];
  ASSERT_GE(pick.phases.size(), 2u);
  EXPECT_EQ(pick.phases[1].name, "approach");
  EXPECT_EQ(pick.measures.nmu, 1);
}

// Regression: the release opens the fingers during the place's retreat (29), which hands
// over at full speed; the move home closes them, so (22) carried joint 8 0.915 rad past its
// range, through its lower limit, and the move failed. The place is now planned again with
// its retreat ending at rest, and the move from rest.
TEST(Planner, ARetreatTheNextMovementCannotTakeOverEndsAtRest) {
  const Problem problem = read_scenario_file(scenario("toy_vehicle"));
  const Plan plan = plan_task(problem);
  ASSERT_TRUE(plan.ok()) << plan.movements.back().failure_reason;
  ASSERT_EQ(plan.movements.size(), 3u);
  const MovementResult& place = plan.movements[1];
  EXPECT_TRUE(place.retreat_ends_at_rest);
  ASSERT_EQ(place.phases.back().name, "retreat");
  EXPECT_EQ(place.phases.back().trajectory.kind(), PhaseKind::kDirect);
  EXPECT_LT(place.end_state.qd.norm(), 1e-12);
  // The move from rest keeps every joint within its range.
  const Phase& move = plan.movements[2].phases.front().trajectory;
  JointSample s;
  for (int i = 0; i <= 1000; ++i) {
    move.evaluate(move.duration() * i / 1000, s);
    EXPECT_TRUE((s.q.array() >= problem.robot.q_min.array() - 1e-9).all()) << i;
    EXPECT_TRUE((s.q.array() <= problem.robot.q_max.array() + 1e-9).all()) << i;
  }
}

// Determinism: the same scenario planned twice gives the same result document, byte for
// byte, apart from the wall-clock fields (no time limit, thread or address decides anything).
// drink_serving: six movements, bounces on IPOPT, a retreat ending at rest, a held object.
TEST(Planner, TheSameScenarioPlansToTheSameBytes) {
  const Problem problem = read_scenario_file(scenario("drink_serving"));
  const Plan first = plan_task(problem);
  const Plan second = plan_task(problem);
  ASSERT_TRUE(first.ok()) << first.movements.back().failure_reason;
  const ResultOptions no_clock{.wall_clock = false};
  const std::string a = result_to_json(problem, first, no_clock);
  EXPECT_EQ(a, result_to_json(problem, second, no_clock));
  EXPECT_GT(a.size(), 10000u);
}

TEST(Planner, MoveReachesItsTargetPose) {
  const Problem problem = read_scenario_file(scenario("move_free"));
  const Plan plan = plan_task(problem);
  ASSERT_TRUE(plan.ok());
  const Kinematics kin(problem.robot);
  KinematicsData d = kin.make_data();
  kin.forward(plan.movements[0].phases.back().trajectory.end_state().q, d);
  const Target* t = problem.scene.find_target(problem.task[0].target);
  ASSERT_NE(t, nullptr);
  const auto& X = d.X_WF[kin.palm_frame()];
  EXPECT_LE((X.translation() - t->X_WT.translation()).norm(),
            problem.settings.position_tolerance + 1e-6);
  const double orientation = (X.linear().col(0) - t->X_WT.linear().col(0)).squaredNorm() +
                             (X.linear().col(2) - t->X_WT.linear().col(2)).squaredNorm();
  EXPECT_LE(orientation, problem.settings.orientation_tolerance + 1e-6);
}

TEST(Planner, UnreachableTargetFailsWithMovementPhaseAndReason) {
  Problem problem = read_scenario_file(scenario("move_free"));
  problem.scene.targets[0].X_WT.translation() = Eigen::Vector3d(-2.5, 0.4, 1.0);
  const Plan plan = plan_task(problem);
  ASSERT_EQ(plan.movements.size(), 1u);
  const MovementResult& m = plan.movements[0];
  EXPECT_FALSE(m.ok());
  EXPECT_TRUE(m.phases.empty()) << "a failed movement hands out no trajectory";
  EXPECT_EQ(m.failure_phase, "transport");
  EXPECT_EQ(m.failure, FailureKind::kTargetPosture) << to_string(m.failure);
  EXPECT_NE(m.failure_reason.find("unreachable"), std::string::npos) << m.failure_reason;
}

// An obstacle-study scenario with its place lowered only the last 100 mm (the study's files
// until session 8; they lower 200 mm now): the tall obstacle at O2 then stands beside the
// place's transport target, the geometry the two regressions below need.
Problem obstacle_study_lowered_100_mm(const std::string& label) {
  Problem problem = read_scenario_file(std::string(HUMP_SOURCE_DIR) +
                                       "/examples/scenarios/obstacle_study/" + label + ".yaml");
  if (problem.task.size() != 2u || !problem.task[1].approach)
    throw std::runtime_error(label + ": expected a pick and a place with an approach");
  problem.task[1].approach->distance = 0.100;
  return problem;
}

// Regression: T1O2TY/TN's place transport target (the bottle 100 mm above T1, the fingers
// beside the tall obstacle at O2) was reported a collision: the solve from the pick's retreat
// end stalled 283 mm off the pose behind the obstacle, although the posture that reaches the
// pose without clearances is within 0.9 mm of them. The same problem solved again from that
// posture finds it; the place then fails where every avoidance-off place does, on the direct
// transport's collision with the obstacle.
TEST(Planner, TargetPostureBehindAnObstacleIsFoundFromThePostureThatReachesThePose) {
  const Problem problem = obstacle_study_lowered_100_mm("T1O2TN");
  const Plan plan = plan_task(problem);
  ASSERT_EQ(plan.movements.size(), 2u);
  const MovementResult& place = plan.movements[1];
  EXPECT_FALSE(place.ok());
  EXPECT_EQ(place.failure_phase, "transport");
  EXPECT_NE(place.failure, FailureKind::kTargetPosture) << place.failure_reason;
  EXPECT_NE(place.failure_reason.find("obstacle"), std::string::npos) << place.failure_reason;
  const NlpRecord* target = nullptr;
  for (const NlpRecord& r : place.nlps)
    if (r.phase == "transport" && r.name == "target posture") target = &r;
  ASSERT_NE(target, nullptr);
  EXPECT_TRUE(succeeded(target->status)) << to_string(target->status);
}

// A bounce cannot clear what the direct movement hits just before its end: (14) vanishes there
// with its first two derivatives. The failure says where the direct movement is last short and
// how little of the bounce is left there. T1O2TY lowered 100 mm: its place's transport target
// is below the tall obstacle's top with the fingers 4 mm from its side, and the direct
// transport arrives there through it (the paper's method alone: through via-postures, with
// the transport stopping before its approach, the place plans; below).
TEST(Planner, AFailedBounceSaysWhereTheDirectMovementIsLastShort) {
  Problem problem = obstacle_study_lowered_100_mm("T1O2TY");
  problem.settings.via_postures = false;
  const Plan plan = plan_task(problem);
  ASSERT_EQ(plan.movements.size(), 2u);
  EXPECT_TRUE(plan.movements[0].ok()) << plan.movements[0].failure_reason;
  const MovementResult& place = plan.movements[1];
  ASSERT_FALSE(place.ok());
  EXPECT_EQ(place.failure_phase, "transport");
  EXPECT_EQ(place.failure, FailureKind::kBouncePosture) << to_string(place.failure);
  const std::string& why = place.failure_reason;
  const std::string key = "last short at tau = ";
  const size_t at = why.find(key);
  ASSERT_NE(at, std::string::npos) << why;
  EXPECT_GT(std::stod(why.substr(at + key.size())), 0.9) << why;
  EXPECT_NE(why.find("/ obstacle", at), std::string::npos) << why;
  EXPECT_NE(why.find("no bounce can clear it there", at), std::string::npos) << why;
}

// The same place with via-postures: the transport ends at rest at its target posture and the
// approach starts from there, so the hand-over velocity no longer carries the fingers through
// the obstacle's clearance on the way in; the plan verifies.
TEST(Planner, APlaceWhoseTransportArrivesThroughAClearancePlansStoppingBeforeTheApproach) {
  const Problem problem = obstacle_study_lowered_100_mm("T1O2TY");
  const Plan plan = plan_task(problem);
  ASSERT_EQ(plan.movements.size(), 2u);
  const MovementResult& place = plan.movements[1];
  ASSERT_TRUE(place.ok()) << place.failure_phase << ": " << place.failure_reason;
  ASSERT_GE(place.phases.size(), 2u);
  EXPECT_EQ(place.phases[1].name, "approach");
  EXPECT_EQ(place.phases[1].trajectory.kind(), PhaseKind::kDirect);
  EXPECT_LT(place.phases[0].trajectory.end_state().qd.norm(), 1e-12);
  const VerifyReport report = verify_plan(problem, plan);
  EXPECT_TRUE(report.clean()) << (report.violations().empty() ? "" : report.violations().front());
}

}  // namespace
}  // namespace hump

namespace hump {
namespace {

// Regression: drink_serving's bottle tilted 16-18 deg during place_1 and place_2 (the transport's
// joint interpolation between two upright postures). keep_upright holds it within 5 deg in the
// planner's check, and verify measures the same on the true geometry at 1 ms; with the cone
// opened to 90 deg the same movements tilt past 5 deg, so the constraint is what holds them.
TEST(Planner, DrinkServingKeepsTheBottleUpright) {
  const Problem problem = read_scenario_file(std::string(HUMP_SOURCE_DIR) +
                                             "/examples/scenarios/drink_serving.yaml");
  const Plan plan = plan_task(problem);
  ASSERT_TRUE(plan.ok());
  int upright = 0;
  for (const MovementResult& m : plan.movements) {
    const MovementSpec& spec = problem.task[static_cast<size_t>(&m - plan.movements.data())];
    ASSERT_EQ(m.tilt.has_value(), spec.keep_upright.has_value()) << m.name;
    if (!m.tilt) continue;
    ++upright;
    EXPECT_EQ(m.tilt->object, "juice_bottle");
    EXPECT_LE(m.tilt->largest, m.tilt->allowed) << m.name;
    EXPECT_NEAR(m.tilt->allowed, 5.0 * std::numbers::pi / 180.0, 1e-12);
  }
  EXPECT_EQ(upright, 3);  // the pick's retreat, place_1, place_2
  const VerifyReport r = verify_plan(problem, plan);
  EXPECT_TRUE(r.clean());
  int checked = 0;
  for (const MovementReport& m : r.movements)
    for (const PhaseReport& p : m.phases)
      if (p.tilt) {
        ++checked;
        EXPECT_LE(p.tilt->largest, p.tilt->allowed) << m.name << " / " << p.name;
      }
  EXPECT_GE(checked, 4);

  Problem open = problem;
  for (MovementSpec& spec : open.task)
    if (spec.keep_upright) spec.keep_upright->max_tilt = std::numbers::pi / 2.0;
  const Plan loose = plan_task(open);
  ASSERT_TRUE(loose.ok());
  for (const MovementResult& m : loose.movements)
    if (m.name == "place_1" || m.name == "place_2") {
      ASSERT_TRUE(m.tilt.has_value());
      EXPECT_GT(m.tilt->largest, 10.0 * std::numbers::pi / 180.0) << m.name;
    }
}

}  // namespace
}  // namespace hump

namespace hump {
namespace {

// Every complete scenario a page of the docs shows (a ```yaml block with a top-level task:)
// plans — every movement — and passes verify. Regression: docs/scenario-file.md's example
// parsed (a test read it) but did not plan (exit 3, forearm / table −10.1 mm).
TEST(Planner, EveryScenarioTheDocsShowPlans) {
  int scenarios = 0;
  const std::filesystem::path docs = std::filesystem::path(HUMP_SOURCE_DIR) / "docs";
  std::vector<std::filesystem::path> pages;
  for (const auto& entry : std::filesystem::directory_iterator(docs))
    if (entry.path().extension() == ".md") pages.push_back(entry.path());
  pages.push_back(std::filesystem::path(HUMP_SOURCE_DIR) / "README.md");
  for (const std::filesystem::path& page : pages) {
    std::ifstream in(page);
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    for (std::size_t at = text.find("```yaml\n"); at != std::string::npos;
         at = text.find("```yaml\n", at + 1)) {
      const std::size_t end = text.find("```", at + 8);
      ASSERT_NE(end, std::string::npos) << page;
      const std::string block = text.substr(at + 8, end - at - 8);
      // A scenario has a task and a robot; a block with only one of them is a fragment that a
      // guide builds a scenario from (docs/own-scenario.md).
      const auto has_key = [&](const char* key) {
        return block.find(std::string("\n") + key) != std::string::npos || block.rfind(key, 0) == 0;
      };
      if (!has_key("task:") || !has_key("robot:")) continue;
      ++scenarios;
      const std::string name = page.filename().string() + " at offset " + std::to_string(at);
      const Problem problem = read_scenario_string(block, name, docs.string());
      const Plan plan = plan_task(problem);
      for (const MovementResult& m : plan.movements)
        EXPECT_TRUE(m.ok()) << name << ": " << m.name << ": " << m.failure_reason;
      ASSERT_TRUE(plan.ok()) << name;
      const VerifyReport r = verify_plan(problem, plan);
      EXPECT_TRUE(r.clean()) << name;
    }
  }
  EXPECT_GE(scenarios, 1);
}

}  // namespace
}  // namespace hump
