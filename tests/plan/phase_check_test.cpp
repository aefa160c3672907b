// The planner's dense check of a phase: joint limits between the samples as well as at them
// (regression: the random stress found transports 2e-5 rad past q2's limit between samples),
// without rejecting a joint that rests on its stop.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>

#include "../support/property_env.hpp"
#include "../support/random_posture.hpp"
#include "hump/io/scenario_file.hpp"
#include "hump/detail/collision_set.hpp"
#include "hump/detail/phase_check.hpp"
#include "hump/plan/target_posture.hpp"
#include "hump/robot/aros.hpp"
#include "hump/robot/kinematics.hpp"

namespace hump {
namespace {

struct Fixture {
  RobotModel robot = make_aros(ArmSide::kRight);
  Kinematics kin{robot};
  ClearanceSet none{{}, {}};
};

// Joint 1 leaves q0 upwards at 0.2 rad/s and comes back to q0 at rest: its peak (τ ≈ 0.26 for
// (22) with ω₀ only) lies between samples 0.1 s apart.
Phase up_and_back(const RobotModel& robot, double T) {
  JointState start = JointState::at_rest(robot.home);
  start.qd[0] = 0.2;
  return Phase::direct(start, JointState::at_rest(robot.home), T);
}

double peak_of_joint_1(const Phase& p) {
  double peak = -1e300;
  JointSample s;
  for (int i = 0; i <= 10000; ++i) {
    p.evaluate(p.duration() * i / 10000, s);
    peak = std::max(peak, s.q[0]);
  }
  return peak;
}

TEST(PhaseCheck, AJointPastItsLimitBetweenSamplesFails) {
  Fixture f;
  const Phase p = up_and_back(f.robot, 2.0);
  const double peak = peak_of_joint_1(p);
  double sampled = -1e300;
  JointSample s;
  for (int i = 0; i <= 20; ++i) {
    p.evaluate(p.duration() * i / 20, s);
    sampled = std::max(sampled, s.q[0]);
  }
  ASSERT_LT(sampled, peak - 1e-7) << "the samples must miss the peak";
  Eigen::VectorXd q_max = f.robot.q_max;
  q_max[0] = 0.5 * (sampled + peak);  // above every sample, below the peak
  const PhaseCheck c = check_phase(p, 1, 20, f.kin, f.none, f.robot.q_min, q_max);
  EXPECT_FALSE(c.ok);
  EXPECT_NE(c.reason.find("joint 1"), std::string::npos) << c.reason;
  EXPECT_NE(c.reason.find("between samples"), std::string::npos) << c.reason;
  // With the limit above the peak it passes: the bound is not far off.
  q_max[0] = peak + 1e-6;
  EXPECT_TRUE(check_phase(p, 1, 20, f.kin, f.none, f.robot.q_min, q_max).ok);
}

// The check is tight at a limit: a movement that rises to a peak between coarse samples
// passes a limit 1 nm above its true peak (the limit slack is 1e-9 rad) and fails one 10 nm
// below it. Regression: a pick transport whose q2 approached its limit for seconds was
// rejected because the bound between samples lay 1.3e-7 rad below the true minimum. Seeded
// random rise-and-return movements of joint 1; HUMP_PROPERTY_CASES / _SEED override 200 / 31.
TEST(PhaseCheck, LimitsAreTightToTheTruePeakBetweenSamples) {
  Fixture f;
  const int cases = test::property_cases(200);
  std::mt19937_64 rng(test::property_seed(31));
  std::uniform_real_distribution<double> speed(0.02, 0.6), duration(0.5, 8.0), step(0.0, 0.3);
  for (int n = 0; n < cases; ++n) {
    JointState start = JointState::at_rest(f.robot.home);
    start.qd[0] = speed(rng);
    Eigen::VectorXd end = f.robot.home;
    end[0] += step(rng) * (n % 2 == 0 ? 1.0 : -1.0);
    const Phase p = Phase::direct(start, JointState::at_rest(end), duration(rng));
    // The true peak: the finest grid, then golden-section refinement around its best sample.
    JointSample s;
    const int fine = 20000;
    int best = 0;
    double peak = -1e300;
    for (int i = 0; i <= fine; ++i) {
      p.evaluate(p.duration() * i / fine, s);
      if (s.q[0] > peak) peak = s.q[0], best = i;
    }
    double a = p.duration() * std::max(0, best - 1) / fine, b = p.duration() * std::min(fine, best + 1) / fine;
    const double g = (std::sqrt(5.0) - 1.0) / 2.0;
    for (int k = 0; k < 100; ++k) {
      const double x1 = b - g * (b - a), x2 = a + g * (b - a);
      JointSample s1, s2;
      p.evaluate(x1, s1);
      p.evaluate(x2, s2);
      if (s1.q[0] > s2.q[0]) b = x2; else a = x1;
      peak = std::max({peak, s1.q[0], s2.q[0]});
    }
    Eigen::VectorXd q_min = f.robot.q_min, q_max = f.robot.q_max;
    q_min[0] = -10.0;  // only the peak is tested
    q_max[0] = peak + 1e-9;
    const PhaseCheck above = check_phase(p, 1, 10, f.kin, f.none, q_min, q_max);
    EXPECT_TRUE(above.ok) << "case " << n << ": " << above.reason;
    q_max[0] = peak - 1e-8;
    const PhaseCheck below = check_phase(p, 1, 10, f.kin, f.none, q_min, q_max);
    EXPECT_FALSE(below.ok) << "case " << n;
  }
}

TEST(PhaseCheck, NothingPassesUnchecked) {
  // A PhaseCheck that check_phase() did not fill in does not say the phase passed.
  EXPECT_FALSE(PhaseCheck{}.ok);
}

TEST(PhaseCheck, AJointLeavingItsStopPasses) {
  // The spread rests on its lower stop (0) at home; a movement that opens it from there, and
  // one that keeps it there, pass; the same movement with the stop a little higher fails.
  Fixture f;
  Eigen::VectorXd target = f.robot.home;
  const int spread = f.robot.spread_index();
  ASSERT_EQ(f.robot.home[spread], f.robot.q_min[spread]);
  target[spread] += 0.3;
  target[0] += 0.2;
  const Phase p = Phase::direct(JointState::at_rest(f.robot.home), JointState::at_rest(target), 3.0);
  EXPECT_TRUE(check_phase(p, 10, 10, f.kin, f.none, f.robot.q_min, f.robot.q_max).ok);
  Eigen::VectorXd target_rest = target;
  target_rest[spread] = f.robot.home[spread];
  const Phase still =
      Phase::direct(JointState::at_rest(f.robot.home), JointState::at_rest(target_rest), 3.0);
  EXPECT_TRUE(check_phase(still, 10, 10, f.kin, f.none, f.robot.q_min, f.robot.q_max).ok);
  Eigen::VectorXd q_min = f.robot.q_min;
  q_min[spread] += 1e-4;
  EXPECT_FALSE(check_phase(p, 10, 10, f.kin, f.none, q_min, f.robot.q_max).ok);
}

// The pair screening never changes the verdict: on seeded random movements through the drink
// scene (bottles, cups, table, torso), with random activity windows and self pairs, the
// screened check returns exactly what evaluating every pair at every sample returns.
// HUMP_PROPERTY_CASES / _SEED override 300 / 57.
TEST(PhaseCheck, PairScreeningGivesTheExhaustiveResult) {
  const Problem problem = read_scenario_file(std::string(HUMP_SOURCE_DIR) +
                                             "/examples/scenarios/drink_serving.yaml");
  const Kinematics kin(problem.robot);
  const ClearanceSet all = make_target_clearances(problem.robot, problem.scene, {}, problem.settings);
  ASSERT_GT(all.size(), 100);
  std::mt19937 rng(test::property_seed(57));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int cases = test::property_cases(300);
  int collide = 0, clear = 0;
  for (int i = 0; i < cases; ++i) {
    ClearanceSet set = all;
    set.clear_pairs();
    for (ClearancePair p : all.pairs()) {
      if (unit(rng) < 0.2) p.active_until = unit(rng);
      if (unit(rng) < 0.02) p.other_sphere = (p.sphere + 7) % static_cast<int>(all.spheres().size());
      p.clearance = 0.05 * unit(rng);
      set.add_pair(p);
    }
    JointState start = JointState::at_rest(test::random_posture(problem.robot, rng));
    for (Eigen::Index j = 0; j < start.qd.size(); ++j) start.qd[j] = 0.4 * (unit(rng) - 0.5);
    const Phase phase = Phase::direct(
        start, JointState::at_rest(test::random_posture(problem.robot, rng)), 0.5 + 3.0 * unit(rng));
    const int steps = 5 + static_cast<int>(20 * unit(rng));
    const PhaseCheck fast = check_phase(phase, steps, 10, kin, set, problem.robot.q_min,
                                        problem.robot.q_max, 1e-9, true);
    const PhaseCheck slow = check_phase(phase, steps, 10, kin, set, problem.robot.q_min,
                                        problem.robot.q_max, 1e-9, false);
    ASSERT_EQ(fast.ok, slow.ok) << "case " << i;
    ASSERT_EQ(fast.min_clearance, slow.min_clearance) << "case " << i;
    ASSERT_EQ(fast.min_pair, slow.min_pair) << "case " << i;
    ASSERT_EQ(fast.min_time, slow.min_time) << "case " << i;
    ASSERT_EQ(fast.reason, slow.reason) << "case " << i;
    (slow.min_clearance < 0.0 ? collide : clear) += 1;
  }
  // Both verdicts occur, so the comparison covers failing and passing movements.
  EXPECT_GT(collide, cases / 10);
  EXPECT_GT(clear, 0);
  RecordProperty("collide", collide);
  RecordProperty("clear", clear);
}

// last_shortfall names the latest short sample: on the same seeded random movements, it exists
// exactly when check_phase (same sampling) finds a clearance short, no later sample has an
// active pair short (ClearanceSet::evaluate, every pair), and at its sample its pair is the
// shortest. HUMP_PROPERTY_CASES / _SEED override 200 / 58.
TEST(PhaseCheck, LastShortfallIsTheLatestShortSample) {
  const Problem problem =
      read_scenario_file(std::string(HUMP_SOURCE_DIR) + "/examples/scenarios/drink_serving.yaml");
  const Kinematics kin(problem.robot);
  const ClearanceSet all =
      make_target_clearances(problem.robot, problem.scene, {}, problem.settings);
  std::mt19937 rng(test::property_seed(58));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int cases = test::property_cases(200);
  int short_cases = 0, before_end = 0;
  KinematicsData data = kin.make_data();
  JointSample sample;
  for (int i = 0; i < cases; ++i) {
    ClearanceSet set = all;
    set.clear_pairs();
    for (ClearancePair p : all.pairs()) {
      if (unit(rng) < 0.3) p.active_until = unit(rng);
      p.clearance = 0.05 * unit(rng);
      set.add_pair(p);
    }
    const Phase phase =
        Phase::direct(JointState::at_rest(test::random_posture(problem.robot, rng)),
                      JointState::at_rest(test::random_posture(problem.robot, rng)), 2.0);
    const int steps = 5 + static_cast<int>(10 * unit(rng)), factor = 4;
    const std::optional<Shortfall> late = last_shortfall(phase, steps, factor, kin, set);
    const PhaseCheck check =
        check_phase(phase, steps, factor, kin, set, problem.robot.q_min, problem.robot.q_max);
    ASSERT_EQ(late.has_value(), check.min_clearance < 0.0) << "case " << i;
    if (!late) continue;
    ++short_cases;
    EXPECT_LT(late->clearance, 0.0);
    EXPECT_GE(late->tau, check.min_time / phase.duration() - 1e-12) << "case " << i;
    const int intervals = steps * factor;
    const int at = static_cast<int>(std::lround(late->tau * intervals));
    if (at < intervals) ++before_end;
    Eigen::VectorXd g(set.size());
    for (int k = at; k <= intervals; ++k) {
      const double tau = static_cast<double>(k) / intervals;
      phase.evaluate(tau * phase.duration(), sample);
      kin.forward(sample.q, data);
      set.evaluate(data, g);
      double shortest = 0.0;
      int which = -1;
      for (int p = 0; p < set.size(); ++p)
        if (tau <= set.pairs()[static_cast<size_t>(p)].active_until + 1e-12 && g[p] < shortest) {
          shortest = g[p];
          which = p;
        }
      if (k == at) {
        ASSERT_GE(which, 0) << "case " << i;
        EXPECT_EQ(late->pair, set.pair_name(which)) << "case " << i;
        EXPECT_NEAR(late->clearance, shortest, 1e-12) << "case " << i;
      } else {
        EXPECT_EQ(which, -1) << "case " << i << ": " << set.pair_name(which) << " short at tau "
                             << tau << ", after " << late->tau;
      }
    }
  }
  // Short movements occur, and some are clear again before their end.
  EXPECT_GT(short_cases, cases / 10);
  EXPECT_GT(before_end, 0);
  RecordProperty("short", short_cases);
  RecordProperty("clear_before_end", before_end);
}

}  // namespace
}  // namespace hump
