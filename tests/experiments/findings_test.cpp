// The paper's findings, as tests on our reruns of its experiments (docs/experiments.md).
// Each test states its tolerance; none is tuned to our output. Where the planner disagrees
// with the paper the test fails and docs/experiments.md says why.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <cstdio>
#include <iostream>

#include "hump/io/scenario_file.hpp"
#include "hump/metrics/measures.hpp"
#include "hump/plan/hand_posture.hpp"
#include "hump/plan/planner.hpp"
#include "hump/report/hand_samples.hpp"
#include "hump/report/paper_results.hpp"
#include "hump/report/reach_shape.hpp"
#include "hump/report/report.hpp"
#include "hump/robot/kinematics.hpp"
#include "hump/verify/verify.hpp"

namespace hump {
namespace {

// Findings where our planner disagrees with the paper today, each with its cause
// (docs/experiments.md, "Where we disagree"). The default run skips them and says why; the
// `experiments_disagreements_test` binary (label `disagreement`: `ctest -L disagreement`) is
// built with HUMP_RUN_DISAGREEMENTS and runs them for real, so they fail there until fixed.
#ifdef HUMP_RUN_DISAGREEMENTS
#define KNOWN_DISAGREEMENT(cause) (void)0
#else
#define KNOWN_DISAGREEMENT(cause) GTEST_SKIP() << "known disagreement with the paper: " << cause
#endif

std::string examples(const std::string& rel) {
  return std::string(HUMP_SOURCE_DIR) + "/examples/" + rel;
}

Problem read_experiment(const std::string& name) {
  const PaperExperiment* e = find_paper_experiment(name);
  if (e == nullptr) throw std::runtime_error("no experiment " + name);
  return read_scenario_file(examples(e->scenario));
}

const MovementResult& movement(const Plan& plan, const std::string& name) {
  for (const MovementResult& m : plan.movements)
    if (m.name == name) return m;
  throw std::runtime_error("no movement " + name);
}

std::string failures(const Plan& plan) {
  std::string s;
  for (const MovementResult& m : plan.movements)
    if (!m.ok())
      s += m.name + " failed in " + m.failure_phase + " (" + m.failure_nlp() +
           "): " + m.failure_reason;
  return s;
}

// ---- The scenario files -----------------------------------------------------------------

// Every experiment's scenario reads, starts with its one-line description, and the sixteen
// obstacle-study files hold what their label says (reference/experiments.md §1).
TEST(ExperimentFiles, ScenariosMatchTheirLabels) {
  int obstacle_files = 0;
  for (const PaperExperiment& e : paper_experiments()) {
    SCOPED_TRACE(e.name);
    std::ifstream in(examples(e.scenario));
    std::string first;
    ASSERT_TRUE(std::getline(in, first)) << e.scenario;
    EXPECT_EQ(first.rfind("# ", 0), 0u) << "first line describes the scenario: " << first;
    const Problem p = read_scenario_file(examples(e.scenario));
    const auto config = parse_obstacle_label(e.name);
    if (!config) continue;
    ++obstacle_files;
    EXPECT_NE(first.find(e.name), std::string::npos);
    const Object* o = p.scene.find_object("obstacle");
    ASSERT_NE(o, nullptr);
    const auto* cyl = std::get_if<Cylinder>(&o->shape);
    ASSERT_NE(cyl, nullptr);
    const double y[] = {0.060, 0.140, 0.135, 0.215};
    EXPECT_NEAR(o->X_WO.translation().x(), -0.410, 1e-12);
    EXPECT_NEAR(o->X_WO.translation().y(), y[config->obstacle - 1], 1e-12);
    EXPECT_NEAR(o->X_WO.translation().z(), config->tall ? 1.042 : 0.971, 1e-12);
    EXPECT_NEAR(cyl->radius, 0.040, 1e-12);
    EXPECT_NEAR(cyl->height, config->tall ? 0.280 : 0.140, 1e-12);
    ASSERT_EQ(p.task.size(), 2u);
    EXPECT_EQ(p.task[1].type, MovementType::kPlace);
    EXPECT_EQ(p.task[1].target, config->target == 1 ? "T1" : "T2");
    EXPECT_EQ(p.task[1].avoid_obstacles, config->avoidance);
    EXPECT_EQ(e.expect_plan, config->avoidance);
  }
  EXPECT_EQ(obstacle_files, 16);
}

// ---- Obstacle-free move (Figure 6) ------------------------------------------------------

// Paper: NJS 24.8, NMU 1. A minimum-jerk straight line has NJS √360 = 18.97, so [18.9, 30]
// admits a smooth single stroke with a little curvature and nothing jerkier; both L
// conventions are held to it.
TEST(Findings, ObstacleFreeMoveIsOneSmoothStroke) {
  const Problem problem = read_experiment("move_free");
  const Plan plan = plan_task(problem);
  ASSERT_TRUE(plan.ok()) << failures(plan);
  const Measures& m = plan.movements[0].measures;
  EXPECT_GE(m.njs, 18.9);
  EXPECT_LE(m.njs, 30.0);
  EXPECT_GE(m.njs_chord, 18.9);
  EXPECT_LE(m.njs_chord, 30.0);
  EXPECT_EQ(m.nmu, 1);
}

// ---- Toy vehicle and drink: every movement plans, NMU 1 for pick, place and move ----------

// Paper Figures 9–11: pick, place and move each have one movement unit (NMU exact; the
// paper's convention: a movement's retreat belongs to the next movement).
TEST(Findings, ToyVehicleMovementsPlanWithOneMovementUnitEach) {
  KNOWN_DISAGREEMENT("the place and the move home have NMU 2: the place's transport dips "
                     "below the approach's hand-over speed and rises into it (0.044 to 0.055 "
                     "m/s against a 0.129 peak); the move home, from rest after the place's "
                     "retreat, needs a bounce whose early term gives a shoulder (0.0167, dip "
                     "to 0.0159, then the 0.145 peak) (docs/experiments.md)");
  const Problem problem = read_experiment("toy_vehicle");
  const Plan plan = plan_task(problem);
  ASSERT_TRUE(plan.ok()) << failures(plan);
  ASSERT_EQ(plan.movements.size(), 3u);
  for (const MovementResult& m : plan.movements) EXPECT_EQ(m.measures.nmu, 1) << m.name;
}

// Paper Figures 15–21: pick, place 1, place 2 and the move have one unit (the move "with the
// previous retreat", Figure 21); pour and post-pour have two in the paper: ours are recorded.
TEST(Findings, DrinkMovementsPlanWithOneMovementUnitForPickPlaceAndMove) {
  KNOWN_DISAGREEMENT("place_2 has NMU 2: its bounce term gives the transport two peaks "
                     "(0.126 m/s, dip to 0.074, 0.112); its retreat ends at rest (the move "
                     "cannot take over its end velocity), so the retreat and the move are two "
                     "units, not one (docs/experiments.md)");
  const Problem problem = read_experiment("drink_serving");
  const Plan plan = plan_task(problem);
  ASSERT_TRUE(plan.ok()) << failures(plan);
  ASSERT_EQ(plan.movements.size(), 6u);
  for (const char* name : {"pick", "place_1", "place_2", "move"})
    EXPECT_EQ(movement(plan, name).measures.nmu, 1) << name << " (paper: 1)";
  for (const char* name : {"pour", "post_pour"}) {
    const int nmu = movement(plan, name).measures.nmu;
    RecordProperty(std::string(name) + "_nmu", nmu);
    std::cout << "[ info ] " << name << ": NMU " << nmu << " (paper: 2)\n";
  }
  // The retreat of place 2 and the move together: one unit (Figure 21).
  const int place2 = 4;
  std::vector<PhaseRef> refs{{place2, static_cast<int>(plan.movements[place2].phases.size()) - 1}};
  ASSERT_EQ(plan.movements[place2].phases.back().name, "retreat");
  for (const PhaseRef& r : movement_phases(plan, 5)) refs.push_back(r);
  const HandSamples s = sample_hand(problem.robot, plan, refs);
  EXPECT_EQ(nmu(s.path()), 1) << "place_2's retreat + move (paper Figure 21: 1)";
}

// The drink's pouring poses (reference/experiments.md §3): after place 1 the bottle's axis
// point (palm + dFH·z_H) is at the published pouring position with z_H = (−0.73, −0.69, 0);
// after the pour its top points along the published x_H = (0, −0.78, −0.63), the axis point
// at the published (−511, 231) and 25 mm above the published 1127 mm (docs/experiments.md).
// Tolerances from what the planner promises: the palm within position_tolerance (1 mm) and
// ‖Δx_H‖² + ‖Δz_H‖² ≤ orientation_tolerance (0.001), so each axis within √0.001 rad (1.8°),
// which moves the axis point dFH·√0.001 ≈ 3 mm; plus 0.01 mm for the file's rounding.
TEST(Findings, DrinkBottleReachesThePublishedPouringPoses) {
  const Problem problem = read_experiment("drink_serving");
  const Plan plan = plan_task(problem);
  ASSERT_GE(plan.movements.size(), 3u);
  ASSERT_TRUE(plan.movements[2].ok()) << failures(plan);
  const double dfh = plan_power_grasp(problem.robot, 0.0922, problem.settings).palm_distance;
  const Kinematics kin(problem.robot);
  KinematicsData d = kin.make_data();
  auto expect_pose = [&](const MovementResult& m, const Eigen::Vector3d& axis_point,
                         const Eigen::Vector3d& axis, int column) {
    kin.forward(m.phases.back().trajectory.end_state().q, d);
    const Eigen::Isometry3d& X = d.X_WF[kin.palm_frame()];
    const Eigen::Vector3d p = X.translation() + dfh * X.linear().col(2);
    const double axis_tol = std::sqrt(problem.settings.orientation_tolerance);
    EXPECT_LT((p - axis_point).norm(), problem.settings.position_tolerance + dfh * axis_tol + 1e-5)
        << m.name << ": " << p.transpose();
    const double angle =
        std::acos(std::clamp(X.linear().col(column).dot(axis.normalized()), -1.0, 1.0));
    EXPECT_LT(angle, axis_tol + 1e-3) << m.name << ": axis " << X.linear().col(column).transpose();
  };
  expect_pose(plan.movements[1], {-0.501, 0.250, 1.078}, {-0.73, -0.69, 0.0}, 2);
  expect_pose(plan.movements[2], {-0.511, 0.231, 1.152}, {0.0, -0.78, -0.63}, 0);
}

// ---- The shape of a reach (paper, "Classification and segmentation of a movement") -------

// Prints a plan's reach shapes (ReachShape: time to peak speed and when the hand is widest
// open, as fractions of transport + approach; peak/mean speed) and returns them.
std::vector<ReachShape> print_reach_shapes(const std::string& name, const Problem& problem,
                                           const Plan& plan) {
  std::vector<ReachShape> out;
  for (int i = 0; i < static_cast<int>(plan.movements.size()); ++i) {
    const MovementResult& m = plan.movements[static_cast<std::size_t>(i)];
    out.push_back(reach_shape(problem.robot, plan, i));
    const ReachShape& r = out.back();
    std::printf("[ info ] %s %s (%s): peak at %.3f, peak/mean %.3f, approach from %.3f, widest "
                "open at %.3f (%.1f mm), %.2f s\n",
                name.c_str(), m.name.c_str(), std::string(to_string(m.type)).c_str(), r.peak_time_fraction,
                r.peak_to_mean, r.approach_start_fraction, r.largest_aperture_fraction,
                r.largest_aperture * 1000, r.duration);
  }
  return out;
}

// Human reaches accelerate for a shorter time than they decelerate, more so with precision;
// the paper builds its transport + approach on that (Milner; its Figure 3). Every pick and
// place of the toy and drink tasks and every place of the obstacle study peaks before the
// middle of its transport + approach (time to peak speed < 0.5 of it).
TEST(Findings, PicksAndPlacesPeakBeforeTheMiddleOfTheirReach) {
  for (const char* name : {"toy_vehicle", "drink_serving", "T1O1SY", "T1O2TY", "T2O3SY", "T2O4TY"}) {
    const Problem problem = read_experiment(name);
    const Plan plan = plan_task(problem);
    ASSERT_TRUE(plan.ok()) << name << ": " << failures(plan);
    const std::vector<ReachShape> r = print_reach_shapes(name, problem, plan);
    const bool study = parse_obstacle_label(name).has_value();
    for (std::size_t i = 0; i < r.size(); ++i) {
      const MovementType type = plan.movements[i].type;
      if (type == MovementType::kPlace || (type == MovementType::kPick && !study))
        EXPECT_LT(r[i].peak_time_fraction, 0.5) << name << " " << plan.movements[i].name;
    }
  }
}

// The same for the obstacle study's pick (the same pick in all 16 files) and the example
// pick_place_move's pick: their transport never peaks, its speed rises into the approach.
TEST(Findings, ShortPicksPeakBeforeTheMiddleOfTheirReach) {
  KNOWN_DISAGREEMENT("the transport's palm speed rises all the way into the approach (100 mm, "
                     "30 % of the reach, timed by the same law as the transport) and peaks in "
                     "it: 0.80 of the reach (docs/experiments.md, \"The shape of a reach\")");
  for (const char* name : {"T1O1SY", "pick_place_move"}) {
    const std::string file = std::string(name) == "pick_place_move"
                                 ? examples("scenarios/pick_place_move.yaml")
                                 : "";
    const Problem problem = file.empty() ? read_experiment(name) : read_scenario_file(file);
    const Plan plan = plan_task(problem);
    ASSERT_TRUE(plan.ok()) << name << ": " << failures(plan);
    const std::vector<ReachShape> r = print_reach_shapes(name, problem, plan);
    EXPECT_EQ(plan.movements[0].type, MovementType::kPick);
    EXPECT_LT(r[0].peak_time_fraction, 0.5) << name << " " << plan.movements[0].name;
  }
}

// The drink grasp's palm distance (docs/experiments.md, "The grasp"): the planner puts the
// palm dFH = 94.6 mm from the bottle's axis, the Barrett closure's fingertip height, so the
// fingertips meet the bottle's widest line. The paper's figures give 45.6 mm. With the palm
// there (the grasp frame moved 48.9 mm beyond the axis) the grasp — the approach's target
// posture — cannot be reached: a finger's base link would be inside the bottle.
TEST(Findings, PublishedPalmDistanceLeavesTheFingerBaseInsideTheBottle) {
  Problem problem = read_scenario_file(examples("scenarios/drink_pick.yaml"));
  const double dfh = plan_power_grasp(problem.robot, 0.0922, problem.settings).palm_distance;
  EXPECT_NEAR(dfh, 0.0946, 1e-4);  // the closure for the 92.2 mm bottle
  ASSERT_EQ(problem.grasps.size(), 1u);
  GraspSpec& g = problem.grasps[0].second;
  g.X_OG.translation() += (dfh - 0.0456) * g.X_OG.linear().col(2);
  const Plan plan = plan_task(problem);
  ASSERT_EQ(plan.movements.size(), 1u);
  const MovementResult& m = plan.movements[0];
  EXPECT_FALSE(m.ok());
  EXPECT_EQ(m.failure_phase, "approach");
  EXPECT_NE(m.failure_reason.find("/ juice_bottle"), std::string::npos) << m.failure_reason;
  std::cout << "[ info ] palm 45.6 mm from the axis: " << m.failure_reason.substr(0, 200) << "\n";
}

// ---- Naturalistic obstacle avoidance (Table 11, Figures 24–31) ---------------------------

bool collides_with(const VerifyReport& v, const std::string& movement, const std::string& phase,
                   const std::string& obstacle, double* distance) {
  for (const MovementReport& m : v.movements)
    if (m.name == movement)
      for (const PhaseReport& p : m.phases)
        if (p.name == phase)
          for (const ObstacleDistance& d : p.distances)
            if (d.obstacle == obstacle && d.violation) {
              if (distance) *distance = d.distance;
              return true;
            }
  return false;
}

// Paper Figures 25–26: without avoidance the hand collides with the tall obstacle at O4.
// (1) The planner, avoidance off, refuses the place and names the obstacle. (2) The direct
// movement itself, checked independently on the true shapes (verify_plan, FCL): planned
// without the obstacle (avoidance off, so it stays direct) and verified with it.
TEST(Findings, T2O4TNCollidesWithTheObstacle) {
  const Problem problem = read_experiment("T2O4TN");
  const Plan plan = plan_task(problem);
  ASSERT_EQ(plan.movements.size(), 2u);
  const MovementResult& place = plan.movements[1];
  EXPECT_FALSE(place.ok());
  EXPECT_EQ(place.failure_phase, "transport");
  EXPECT_NE(place.failure_reason.find("/ obstacle"), std::string::npos)
      << "the colliding pair should be the obstacle: " << place.failure_reason;

  Problem free = problem;
  std::erase_if(free.scene.objects, [](const Object& o) { return o.name == "obstacle"; });
  const Plan direct = plan_task(free);
  ASSERT_TRUE(direct.ok()) << "the direct movement without the obstacle: " << failures(direct);
  for (const PhaseResult& ph : direct.movements[1].phases) EXPECT_FALSE(ph.bounce_used);
  const VerifyReport v = verify_plan(problem, direct);
  double distance = 0.0;
  EXPECT_TRUE(collides_with(v, "place", "transport", "obstacle", &distance)) << verify_summary(v);
  std::cout << "[ info ] T2O4TN direct movement vs obstacle: " << distance * 1000 << " mm\n";
}

class AvoidanceOn : public ::testing::TestWithParam<std::string> {};

// Every configuration with avoidance on plans and is collision-free on the true shapes
// (verify_plan: FCL, 1 ms resampling, any overlap counts; intended grasp and support
// contacts are not collisions).
TEST_P(AvoidanceOn, PlansCollisionFree) {
  const Problem problem = read_experiment(GetParam());
  const Plan plan = plan_task(problem);
  ASSERT_TRUE(plan.ok()) << failures(plan);
  const VerifyReport v = verify_plan(problem, plan);
  for (const MovementReport& m : v.movements)
    for (const PhaseReport& p : m.phases)
      for (const ObstacleDistance& d : p.distances)
        EXPECT_FALSE(d.violation) << m.name << "/" << p.name << ": " << d.part << " / " << d.other
                                  << " at " << d.distance * 1000 << " mm, t = " << d.time << " s";
}

// Approximately planar (paper, after Grimme et al.: "the hand path is planar during most of
// the time"; the transport / lift-descend decomposition (40)–(41) presumes the path lies in
// one plane). Measured by the flatness of the place's transport over its middle 80 %: the RMS
// distance from its best-fit plane over the RMS spread of the path within that plane
// (docs/metrics.md, "Path shape"). The bound 0.1: a planar path gives 0 and a planar path
// with noise σ gives σ/spread; a 30 cm detour that swings 10 cm sideways and then 10 cm up,
// winding round an obstacle, gives 0.65 (tests/metrics/path_shape_test.cpp). Pointwise
// torsion is not the measure: on a nearly straight stretch it is large for a path within
// 0.1 mm of a plane; its median and the weighted torsion are printed for the record.
TEST_P(AvoidanceOn, TransportIsApproximatelyPlanar) {
  const std::string label = GetParam();
  if (label == "T1O1TY" || label == "T1O2SY" || label == "T2O3TY" || label == "T2O4SY")
    KNOWN_DISAGREEMENT("flatness 0.19–0.25 (bound 0.1): the direct movement (22) alone, "
                       "planned without the obstacle, already has 0.18 (T1) and 0.32 (T2) — "
                       "a joint-space straight line bends the hand 1.5–2.6 mm out of its "
                       "plane while bending it only 8 mm within it — and these bounces add "
                       "too small a detour (spread 11–25 mm) to flatten it "
                       "(docs/experiments.md)");
  const Problem problem = read_experiment(GetParam());
  const Plan plan = plan_task(problem);
  ASSERT_TRUE(plan.ok()) << failures(plan);
  const AvoidanceAnalysis a = analyse_avoidance(problem.robot, plan, 0);
  std::printf("[ info ] %s: flatness %.4f (plane RMS %.2f mm, spread %.1f mm), median |torsion| "
              "%.2f /m, weighted torsion %.2f /m, power law beta %.3f R2 %.3f\n",
              GetParam().c_str(), a.plane_flatness, a.plane_rms * 1000, a.plane_spread * 1000,
              a.median_abs_torsion, a.weighted_torsion, a.power_law_exponent,
              a.power_law_r_squared);
  EXPECT_LE(a.plane_flatness, 0.1)
      << GetParam() << ": plane RMS " << a.plane_rms * 1000 << " mm, largest " << a.plane_max * 1000
      << " mm, spread " << a.plane_spread * 1000 << " mm, bounce " << a.bounce_used;
}

INSTANTIATE_TEST_SUITE_P(ObstacleStudy, AvoidanceOn,
                         ::testing::Values("T1O1SY", "T1O1TY", "T1O2SY", "T1O2TY", "T2O3SY",
                                           "T2O3TY", "T2O4SY", "T2O4TY"));

// Without the obstacle the place's transport is the direct movement (22) alone: a straight
// line in joint space. Its hand path is not planar by the flatness bound (0.1), whatever the
// avoidance does (docs/experiments.md, finding 2): the measurement behind the planarity
// disagreements.
TEST(Findings, DirectTransportIsNotPlanar) {
  for (const char* name : {"T1O1SY", "T2O3SY"}) {
    Problem problem = read_experiment(name);
    std::erase_if(problem.scene.objects, [](const Object& o) { return o.name == "obstacle"; });
    const Plan plan = plan_task(problem);
    ASSERT_TRUE(plan.ok()) << name << ": " << failures(plan);
    const AvoidanceAnalysis a = analyse_avoidance(problem.robot, plan, 0);
    EXPECT_FALSE(a.bounce_used);
    std::printf("[ info ] %s without the obstacle: flatness %.4f (plane RMS %.2f mm, spread %.1f "
                "mm), median |torsion| %.2f /m, weighted torsion %.2f /m, peak |dl/dt| %.1f "
                "mm/s\n",
                name, a.plane_flatness, a.plane_rms * 1000, a.plane_spread * 1000,
                a.median_abs_torsion, a.weighted_torsion, a.peak_lift_rate * 1000);
    EXPECT_GT(a.plane_flatness, 0.1) << name;
  }
}

// How far the place's transport leaves the start–goal line sideways (horizontally) and how
// high it rises above the start (m), on the stretch's samples.
struct Detour {
  double sideways = 0.0, rise = 0.0;
};
Detour place_detour(const Problem& problem, const Plan& plan) {
  const HandSamples h = sample_hand(problem.robot, plan, avoidance_segment(plan, 0));
  const Eigen::Vector3d p0 = h.p.col(0);
  const Eigen::Vector3d u = (h.p.col(h.p.cols() - 1) - p0).normalized();
  const Eigen::Vector3d side = Eigen::Vector3d::UnitZ().cross(u).normalized();
  Detour d;
  for (const PhaseSpan& sp : h.spans)
    if (sp.movement == plan.movements[1].name && sp.phase == "transport")
      for (Eigen::Index i = sp.first; i <= sp.last; ++i) {
        const Eigen::Vector3d w = h.p.col(i) - p0;
        d.sideways = std::max(d.sideways, std::abs(w.dot(side)));
        d.rise = std::max(d.rise, w.z());
      }
  return d;
}

double bounce_expense(const Problem& problem, const Plan& plan) {
  const Phase& p = plan.movements[1].phases[0].trajectory;
  if (!p.bounce()) return 0.0;
  const Eigen::VectorXd d = p.bounce()->q - p.start_position();
  const Eigen::VectorXd l = problem.settings.lambda.size() == d.size()
                                ? problem.settings.lambda
                                : Eigen::VectorXd::Ones(d.size());
  return (l.array() * d.array().square()).sum();
}

class ObstacleHeight : public ::testing::TestWithParam<std::string> {};

// The avoidance adapts to the obstacle's height at every position (the paper's claim behind
// the lift finding): the small obstacle's movement collides with the tall one (verify_plan on
// the tall scene), and the tall one is passed at least 20 mm farther from the line, sideways
// or above. Printed: the bounce expense (16), the sideways detour and the rise, tall / small.
TEST_P(ObstacleHeight, TallObstacleIsPassedFartherFromTheLine) {
  const Problem small = read_experiment(GetParam() + "SY");
  const Problem tall = read_experiment(GetParam() + "TY");
  const Plan ps = plan_task(small), pt = plan_task(tall);
  ASSERT_TRUE(ps.ok() && pt.ok()) << failures(ps) << failures(pt);
  const Detour ds = place_detour(small, ps), dt = place_detour(tall, pt);
  std::printf("[ info ] %s tall / small: bounce expense %.4f / %.4f, sideways %.1f / %.1f mm, "
              "rise %.1f / %.1f mm, peak |dl/dt| %.1f / %.1f mm/s\n",
              GetParam().c_str(), bounce_expense(tall, pt), bounce_expense(small, ps),
              dt.sideways * 1000, ds.sideways * 1000, dt.rise * 1000, ds.rise * 1000,
              analyse_avoidance(tall.robot, pt, 0).peak_lift_rate * 1000,
              analyse_avoidance(small.robot, ps, 0).peak_lift_rate * 1000);
  double depth = 0.0;
  EXPECT_TRUE(collides_with(verify_plan(tall, ps), "place", "transport", "obstacle", &depth))
      << "the small obstacle's movement should hit the tall one";
  std::cout << "[ info ] the small obstacle's movement against the tall one: " << depth * 1000
            << " mm\n";
  EXPECT_GE(std::max(dt.sideways - ds.sideways, dt.rise - ds.rise), 0.020);
}

INSTANTIATE_TEST_SUITE_P(ObstacleStudy, ObstacleHeight,
                         ::testing::Values("T1O1", "T1O2", "T2O3", "T2O4"));

class ObstaclePosition : public ::testing::TestWithParam<std::string> {};

// With avoidance on, the tall obstacle needs a larger lift/descend component than the small
// one at the same position (paper: "the magnitude of the lift/descend component, which was
// often correlated with the height of the obstacle"): peak |dl/dt| over the place's transport
// (AvoidanceAnalysis: not the pick's retreat nor the place's approach, which lift the object
// off its support and lower it onto the target whatever the obstacle), larger by at least
// 5 % — a difference one can see in the figures; below that it is the noise of two separate
// solves, not an effect of the obstacle's height.
TEST_P(ObstaclePosition, TallObstacleGivesALargerLiftComponent) {
  if (GetParam() == "T1O1" || GetParam() == "T2O3")
    KNOWN_DISAGREEMENT("at O1 and O3 the least-cost bounce posture carries the bottle round "
                       "the tall obstacle, not over it: 67–69 mm sideways against 23–31 mm for "
                       "the small one, at 7–15 times its joint expense (16), while every "
                       "transport passes 250 mm above the start–goal line, so l (eq. 40) "
                       "grows by 9 mm and peak |dl/dt| stays the descent into the approach "
                       "(docs/experiments.md)");
  double peak[2] = {0.0, 0.0};
  for (int tall = 0; tall < 2; ++tall) {
    const std::string label = GetParam() + (tall ? "TY" : "SY");
    const Problem problem = read_experiment(label);
    const Plan plan = plan_task(problem);
    ASSERT_TRUE(plan.ok()) << label << ": " << failures(plan);
    peak[tall] = analyse_avoidance(problem.robot, plan, 0).peak_lift_rate;
  }
  EXPECT_GE(peak[1], 1.05 * peak[0])
      << GetParam() << ": tall " << peak[1] * 1000 << " mm/s, small " << peak[0] * 1000 << " mm/s";
}

INSTANTIATE_TEST_SUITE_P(ObstacleStudy, ObstaclePosition,
                         ::testing::Values("T1O1", "T1O2", "T2O3", "T2O4"));

}  // namespace
}  // namespace hump
