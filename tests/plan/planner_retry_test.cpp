// The planner's retry layers on scenarios where the paper's single start fails: another
// target posture from the seeds over the arm's redundancy, and no NLP solved twice.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <tuple>

#include "hump/io/scenario_file.hpp"
#include "hump/plan/planner.hpp"
#include "hump/verify/verify.hpp"

namespace hump {
namespace {

Problem scenario(const std::string& name) {
  return read_scenario_file(std::string(HUMP_SOURCE_DIR) + "/tests/data/scenarios/" + name + ".yaml");
}

// The plan passes verify (true geometry, limits, jumps, final poses), or the first finding.
void expect_verifies(const Problem& problem, const Plan& plan) {
  const VerifyReport report = verify_plan(problem, plan);
  EXPECT_TRUE(report.clean()) << (report.violations().empty() ? "" : report.violations().front());
}

// Regression (hump random --seed 4242, scenario 3): the paper's transport target posture of the
// pick leads into an approach that brings the forearm 3.3 mm into the torso's clearance; the
// movement failed there. Now a target posture from another start is taken, and the task plans
// and verifies.
TEST(PlannerRetries, APickWhoseApproachFailsTakesAnotherTargetPosture) {
  const Problem problem = scenario("random_4242_3_approach_into_torso");
  const Plan plan = plan_task(problem);
  ASSERT_FALSE(plan.movements.empty());
  const MovementResult& pick = plan.movements[0];
  ASSERT_TRUE(pick.ok()) << pick.failure_phase << ": " << pick.failure_reason;
  ASSERT_TRUE(plan.ok()) << plan.movements.back().name << ": " << plan.movements.back().failure_reason;
  // The paper's three target postures, then seeded ones: more than three target NLPs.
  int targets = 0;
  for (const NlpRecord& r : pick.nlps) targets += r.name == "target posture" ? 1 : 0;
  EXPECT_GT(targets, 3);
  expect_verifies(problem, plan);
}

// hump random --seed 4242, scenario 2: the move home cannot be planned (it reaches home through
// the placed box, where no bounce helps). The wider-margin retries pose the identical bounce
// NLPs again (a move to a posture has no target posture the margin could change): they are
// reused, not solved again, and the failure says where and why.
TEST(PlannerRetries, AnIdenticalNlpIsSolvedOnlyOnce) {
  const Problem problem = scenario("random_4242_2_move_home_blocked");
  const Plan plan = plan_task(problem);
  ASSERT_EQ(plan.movements.size(), 3u);
  const MovementResult& home = plan.movements[2];
  ASSERT_FALSE(home.ok());
  EXPECT_EQ(home.failure_phase, "transport");
  EXPECT_EQ(home.failure, FailureKind::kBouncePosture) << to_string(home.failure);
  EXPECT_NE(home.failure_reason.find("no bounce can clear it"), std::string::npos)
      << home.failure_reason;
  EXPECT_GE(home.nlps_reused, 1);
  // Every solved NLP differs from the others in what it found.
  std::set<std::tuple<std::string, int, int, double>> seen;
  for (const NlpRecord& r : home.nlps)
    EXPECT_TRUE(seen.insert({r.name, r.iterations, r.constraints, r.objective}).second)
        << r.name << " solved twice (" << r.iterations << " iterations)";
}

// The pick's transport ends at rest and the approach starts there, as a rest-to-rest movement
// along the approach's line; everything verifies.
void expect_transport_stops_before_the_approach(const Problem& problem, const Plan& plan) {
  const MovementResult& pick = plan.movements[0];
  ASSERT_EQ(pick.phases.size(), 3u);
  const PhaseResult& transport = pick.phases[0];
  const PhaseResult& approach = pick.phases[1];
  EXPECT_EQ(approach.name, "approach");
  EXPECT_EQ(approach.trajectory.kind(), PhaseKind::kDirect);
  EXPECT_LT(transport.trajectory.end_state().qd.norm(), 1e-12);
  EXPECT_LT(approach.trajectory.start_state().qd.norm(), 1e-12);
  expect_verifies(problem, plan);
}

// Regression (hump random --seed 4242 --count 200, scenario 162): the direct transport handing
// over into the approach dips 5e-7 rad past q2's limit, the bounce's limits are infeasible,
// and the via-postures through the same hand-over passed the limit too (a 77 s movement).
TEST(PlannerRetries, ATransportThatTheHandOverCarriesPastALimitStopsBeforeTheApproach) {
  const Problem problem = scenario("random_4242_162_handover_past_q2_limit");
  const Plan plan = plan_task(problem);
  ASSERT_FALSE(plan.movements.empty());
  const MovementResult& pick = plan.movements[0];
  ASSERT_TRUE(pick.ok()) << pick.failure_phase << ": " << pick.failure_reason;
  EXPECT_EQ(pick.strategy, "direct");
  expect_transport_stops_before_the_approach(problem, plan);
  EXPECT_TRUE(plan.ok()) << plan.movements.back().name << ": " << plan.movements.back().failure_reason;
}

// Regression (same run, scenario 69): no bounce clears the forearm from the torso near the
// transport's end; through via-postures that still hand over into the approach the timing law
// stretched the movement past 50 s (its last piece had to reach the approach's speed within
// α_max) and it still failed. Stopping before the approach, one via-posture clears.
TEST(PlannerRetries, AViaTransportStopsBeforeTheApproach) {
  const Problem problem = scenario("random_4242_69_via_stops_before_approach");
  const Plan plan = plan_task(problem);
  ASSERT_FALSE(plan.movements.empty());
  const MovementResult& pick = plan.movements[0];
  ASSERT_TRUE(pick.ok()) << pick.failure_phase << ": " << pick.failure_reason;
  EXPECT_EQ(pick.strategy.rfind("via(", 0), 0u) << pick.strategy;
  EXPECT_EQ(pick.phases[0].trajectory.kind(), PhaseKind::kVia);
  expect_transport_stops_before_the_approach(problem, plan);
  // ARoS's own direct pick of this reach takes 10.4 s by the law, its α_max 10 deg/s² more.
  EXPECT_LT(pick.phases[0].trajectory.duration(), 25.0);
}

// Regression (same run, scenario 158): the wider-margin retry of a failed bounce left no
// target posture, and the movement failed there instead of going on through via-postures.
TEST(PlannerRetries, AMarginRetryWithoutTargetPostureLeavesTheViaPosturesTheirTurn) {
  const Problem problem = scenario("random_4242_158_wider_margin_leaves_no_target");
  const Plan plan = plan_task(problem);
  ASSERT_FALSE(plan.movements.empty());
  const MovementResult& pick = plan.movements[0];
  ASSERT_TRUE(pick.ok()) << pick.failure_phase << " (" << pick.failure_nlp() << "): " << pick.failure_reason;
  EXPECT_EQ(pick.strategy.rfind("via(", 0), 0u) << pick.strategy;
  expect_verifies(problem, plan);
}

// Regression (same run, scenario 179): the place's retreat grazed the table's clearance by
// 0.7–0.9 mm from every transport target posture; a bounce posture on the retreat clears it,
// and the retreat still hands its end velocity over to the move home.
TEST(PlannerRetries, ARetreatThatGrazesAClearanceGetsABouncePosture) {
  const Problem problem = scenario("random_4242_179_retreat_grazes_table");
  const Plan plan = plan_task(problem);
  ASSERT_TRUE(plan.ok()) << plan.movements.back().name << ": " << plan.movements.back().failure_reason;
  const MovementResult& place = plan.movements[1];
  ASSERT_EQ(place.phases.size(), 3u);
  const PhaseResult& retreat = place.phases[2];
  EXPECT_EQ(retreat.name, "retreat");
  EXPECT_EQ(retreat.trajectory.kind(), PhaseKind::kComposite);
  EXPECT_TRUE(retreat.bounce_used);
  EXPECT_GE(retreat.min_clearance, 0.0);
  // The move home starts where and as the retreat ends.
  const JointState end = retreat.trajectory.end_state();
  const JointState next = plan.movements[2].phases.front().trajectory.start_state();
  EXPECT_LT((end.q - next.q).norm(), 1e-12);
  EXPECT_LT((end.qd - next.qd).norm(), 1e-12);
  expect_verifies(problem, plan);
}

// Scenario 160 of the same run: the retreat's near miss is not cleared by a bounce; the movement
// fails in the retreat, with at most kLinearBounceNlps retreat bounce NLPs over all its target
// postures (the failure took 6 s with one per target posture and repair).
TEST(PlannerRetries, ARetreatBounceThatDoesNotClearIsTriedOnABudget) {
  const Problem problem = scenario("random_4242_160_retreat_bounce_budget");
  const Plan plan = plan_task(problem);
  ASSERT_EQ(plan.movements.size(), 2u);
  const MovementResult& place = plan.movements[1];
  ASSERT_FALSE(place.ok());
  EXPECT_EQ(place.failure_phase, "retreat");
  int retreat_bounces = 0;
  for (const NlpRecord& r : place.nlps)
    retreat_bounces += r.name == "bounce posture" && r.phase == "retreat" ? 1 : 0;
  EXPECT_GE(retreat_bounces, 1);
  EXPECT_LE(retreat_bounces, 4);
  EXPECT_NE(place.failure_reason.find("with a bounce posture"), std::string::npos) << place.failure_reason;
}

}  // namespace
}  // namespace hump
