// Trajectories at a controller's rate: the sampling instants, the whole task as one joint
// trajectory checked against the closed forms and finite differences on a real plan, and the
// YAML and JSON files read back with yaml-cpp and nlohmann.
#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "hump/io/input_error.hpp"
#include "hump/io/scenario_file.hpp"
#include "hump/io/trajectory_export.hpp"
#include "hump/plan/planner.hpp"

namespace hump {
namespace {

namespace fs = std::filesystem;

// Three movements (pick, place, move home): phase boundaries inside and between movements,
// two grasps/releases where the approach's deceleration stops at once.
struct Planned {
  Problem problem;
  Plan plan;
};

const Planned& pick_place_move() {
  static const Planned p = [] {
    Planned out;
    out.problem = read_scenario_file(std::string(HUMP_SOURCE_DIR) +
                                     "/examples/scenarios/pick_place_move.yaml");
    out.plan = plan_task(out.problem);
    return out;
  }();
  return p;
}

double task_end(const Plan& plan) {
  double end = 0.0;
  for (const MovementResult& m : plan.movements)
    if (m.ok())
      for (const PhaseResult& p : m.phases) end = p.start_time + p.trajectory.duration();
  return end;
}

// Is t the end of one of the plan's phases (within rounding)?
bool is_boundary(const Plan& plan, double t) {
  for (const MovementResult& m : plan.movements)
    for (const PhaseResult& p : m.phases)
      if (std::abs(t - p.start_time) < 1e-9 ||
          std::abs(t - (p.start_time + p.trajectory.duration())) < 1e-9)
        return true;
  return false;
}

TEST(RateInstants, GridInstantsAndBoundariesWithBoundedSteps) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> start_of(0.0, 20.0), length_of(0.05, 8.0);
  for (const double rate : {1000.0, 100.0, 30.0, 7.5}) {
    const double period = 1.0 / rate;
    for (int trial = 0; trial < 200; ++trial) {
      const double start = start_of(rng), end = start + length_of(rng);
      const std::vector<double> t = rate_instants(start, end, rate, true);
      ASSERT_GE(t.size(), 2u);
      EXPECT_EQ(t.front(), start);
      EXPECT_EQ(t.back(), end);
      for (std::size_t i = 1; i + 1 < t.size(); ++i) {
        // Interior instants are on the task's grid k / rate, exactly.
        const double k = std::round(t[i] * rate);
        EXPECT_EQ(t[i], k / rate) << "rate " << rate << " i " << i;
        EXPECT_GE(t[i] - start, 0.5 * period - 1e-12);
        EXPECT_GE(end - t[i], 0.5 * period - 1e-12);
      }
      for (std::size_t i = 1; i < t.size(); ++i) {
        const double step = t[i] - t[i - 1];
        if (i == 1 || i + 1 == t.size()) {
          // Next to a boundary: half to one and a half periods (or the whole span if shorter).
          EXPECT_LE(step, 1.5 * period + 1e-12) << "rate " << rate;
          if (t.size() > 2) {
            EXPECT_GE(step, 0.5 * period - 1e-12) << "rate " << rate;
          }
        } else {
          EXPECT_NEAR(step, period, 1e-12) << "rate " << rate << " i " << i;
        }
      }
      // Without the start, the same instants after it.
      const std::vector<double> rest = rate_instants(start, end, rate, false);
      EXPECT_EQ(rest, std::vector<double>(t.begin() + 1, t.end()));
    }
  }
}

TEST(RateInstants, BadRateIsInvalidInput) {
  for (const double rate : {0.0, -100.0, std::numeric_limits<double>::quiet_NaN(),
                            std::numeric_limits<double>::infinity(), 2 * kMaxExportRate}) {
    try {
      rate_instants(0.0, 1.0, rate, true);
      FAIL() << "no error for rate " << rate;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "--rate");
      EXPECT_NE(std::string(e.what()).find("expected a sampling rate in Hz in (0, 10000]"),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_NO_THROW(check_export_rate(kMaxExportRate));
}

TEST(TaskTrajectory, FollowsTheClosedFormsAtTheRate) {
  const Planned& p = pick_place_move();
  ASSERT_TRUE(p.plan.ok());
  ASSERT_GE(p.plan.movements.size(), 3u);
  const RobotModel& robot = p.problem.robot;
  for (const double rate : {100.0, 1000.0}) {
    SCOPED_TRACE("rate " + std::to_string(rate));
    const double period = 1.0 / rate;
    const JointTrajectory tr = sample_task_trajectory(robot, p.plan, rate);
    ASSERT_EQ(tr.joint_names.size(), static_cast<std::size_t>(robot.dof()));
    for (int i = 0; i < robot.dof(); ++i) EXPECT_EQ(tr.joint_names[i], robot.joint_name(i));
    const Eigen::VectorXd& t = tr.time_from_start;
    ASSERT_GT(tr.points(), static_cast<Eigen::Index>(task_end(p.plan) * rate) - 2);
    EXPECT_EQ(t[0], 0.0);
    EXPECT_DOUBLE_EQ(t[tr.points() - 1], task_end(p.plan));
    // Strictly increasing, one period apart but next to a phase boundary.
    int boundaries = 0;
    for (Eigen::Index j = 1; j < tr.points(); ++j) {
      const double step = t[j] - t[j - 1];
      ASSERT_GT(step, 0.0) << "point " << j;
      if (is_boundary(p.plan, t[j]) || is_boundary(p.plan, t[j - 1])) {
        EXPECT_GE(step, 0.5 * period - 1e-12) << "point " << j;
        EXPECT_LE(step, 1.5 * period + 1e-12) << "point " << j;
      } else {
        EXPECT_NEAR(step, period, 1e-12) << "point " << j;
      }
      if (is_boundary(p.plan, t[j])) ++boundaries;
    }
    // Every phase end is a point.
    int phases = 0;
    for (const MovementResult& m : p.plan.movements) phases += static_cast<int>(m.phases.size());
    EXPECT_EQ(boundaries, phases);

    // Each point is its phase's closed form at that instant (a boundary: the earlier phase).
    Eigen::Index j = 0;
    for (const MovementResult& m : p.plan.movements)
      for (const PhaseResult& ph : m.phases) {
        const double end = ph.start_time + ph.trajectory.duration();
        for (; j < tr.points() && t[j] <= end + 1e-9; ++j) {
          const JointSample x = ph.trajectory.evaluate(
              std::clamp(t[j] - ph.start_time, 0.0, ph.trajectory.duration()));
          ASSERT_LE((tr.positions.col(j) - x.q).cwiseAbs().maxCoeff(), 1e-12) << "point " << j;
          ASSERT_LE((tr.velocities.col(j) - x.qd).cwiseAbs().maxCoeff(), 1e-12) << "point " << j;
          ASSERT_LE((tr.accelerations.col(j) - x.qdd).cwiseAbs().maxCoeff(), 1e-12)
              << "point " << j;
        }
      }
    EXPECT_EQ(j, tr.points());

    // Velocities and accelerations are the derivatives of what the points hold: second-order
    // differences on the (possibly uneven) neighbours, away from phase boundaries (where the
    // acceleration may jump: an approach stops its deceleration at the grasp).
    double worst_v = 0.0, worst_a = 0.0;
    for (Eigen::Index k = 1; k + 1 < tr.points(); ++k) {
      if (is_boundary(p.plan, t[k - 1]) || is_boundary(p.plan, t[k]) ||
          is_boundary(p.plan, t[k + 1]))
        continue;
      const double h0 = t[k] - t[k - 1], h1 = t[k + 1] - t[k];
      auto derivative = [&](const Eigen::MatrixXd& y) -> Eigen::VectorXd {
        return (-h1 / (h0 * (h0 + h1))) * y.col(k - 1) + ((h1 - h0) / (h0 * h1)) * y.col(k) +
               (h0 / (h1 * (h0 + h1))) * y.col(k + 1);
      };
      worst_v = std::max(worst_v,
                         (derivative(tr.positions) - tr.velocities.col(k)).cwiseAbs().maxCoeff());
      worst_a = std::max(
          worst_a, (derivative(tr.velocities) - tr.accelerations.col(k)).cwiseAbs().maxCoeff());
    }
    // The differences are second order: their error shrinks with the period squared (here
    // ≈ 0.1 h² rad/s and 0.2 h² rad/s² at 100 Hz and 1 kHz alike); a unit, offset or rate
    // mistake would not.
    EXPECT_LT(worst_v, 0.3 * period * period) << "rad/s";
    EXPECT_LT(worst_a, 0.6 * period * period) << "rad/s^2";
  }
}

TEST(TaskTrajectory, OnlyMovementsThatPlannedOk) {
  Plan plan = pick_place_move().plan;
  const RobotModel& robot = pick_place_move().problem.robot;
  const JointTrajectory whole = sample_task_trajectory(robot, plan, 100.0);
  // The place fails (its phases are kept): the trajectory ends with the pick.
  plan.movements[1].failure = FailureKind::kCollision;
  plan.movements.resize(2);
  const JointTrajectory pick = sample_task_trajectory(robot, plan, 100.0);
  const PhaseResult& last = plan.movements[0].phases.back();
  EXPECT_DOUBLE_EQ(pick.time_from_start[pick.points() - 1],
                   last.start_time + last.trajectory.duration());
  ASSERT_LT(pick.points(), whole.points());
  EXPECT_EQ(pick.positions, whole.positions.leftCols(pick.points()));
  // Nothing planned: no points, still the joint names.
  plan.movements[0].failure = FailureKind::kCollision;
  const JointTrajectory none = sample_task_trajectory(robot, plan, 100.0);
  EXPECT_EQ(none.points(), 0);
  EXPECT_EQ(none.joint_names.size(), static_cast<std::size_t>(robot.dof()));
}

class TrajectoryFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("hump_trajectory_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// Every value of the file is the double in memory, bit for bit.
void expect_same_point(const JointTrajectory& tr, Eigen::Index j, const std::vector<double>& q,
                       const std::vector<double>& qd, const std::vector<double>& qdd, double t) {
  ASSERT_EQ(q.size(), static_cast<std::size_t>(tr.positions.rows()));
  ASSERT_EQ(qd.size(), q.size());
  ASSERT_EQ(qdd.size(), q.size());
  for (std::size_t k = 0; k < q.size(); ++k) {
    const auto r = static_cast<Eigen::Index>(k);
    ASSERT_EQ(q[k], tr.positions(r, j)) << "point " << j << " joint " << k;
    ASSERT_EQ(qd[k], tr.velocities(r, j)) << "point " << j << " joint " << k;
    ASSERT_EQ(qdd[k], tr.accelerations(r, j)) << "point " << j << " joint " << k;
  }
  ASSERT_EQ(t, tr.time_from_start[j]) << "point " << j;
}

TEST_F(TrajectoryFiles, JsonAndYamlReadBackToTheSameDoubles) {
  const Planned& p = pick_place_move();
  const double rate = 250.0;
  const JointTrajectory tr = sample_task_trajectory(p.problem.robot, p.plan, rate);
  const fs::path json_file = dir_ / "task.json", yaml_file = dir_ / "task.YML";
  write_trajectory_file(json_file.string(), p.problem.robot, p.plan, rate);
  write_trajectory_file(yaml_file.string(), p.problem.robot, p.plan, rate);

  std::ifstream in(json_file);
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j.size(), 2u);  // joint_names and points: nothing a message reader would reject
  EXPECT_EQ(j["joint_names"].get<std::vector<std::string>>(), tr.joint_names);
  ASSERT_EQ(static_cast<Eigen::Index>(j["points"].size()), tr.points());
  for (Eigen::Index k = 0; k < tr.points(); ++k) {
    const auto& pt = j["points"][static_cast<std::size_t>(k)];
    expect_same_point(tr, k, pt["positions"].get<std::vector<double>>(),
                      pt["velocities"].get<std::vector<double>>(),
                      pt["accelerations"].get<std::vector<double>>(),
                      pt["time_from_start"].get<double>());
  }

  const YAML::Node y = YAML::LoadFile(yaml_file.string());
  ASSERT_EQ(y.size(), 2u);
  EXPECT_EQ(y["joint_names"].as<std::vector<std::string>>(), tr.joint_names);
  ASSERT_EQ(static_cast<Eigen::Index>(y["points"].size()), tr.points());
  for (Eigen::Index k = 0; k < tr.points(); ++k) {
    const YAML::Node pt = y["points"][static_cast<std::size_t>(k)];
    expect_same_point(tr, k, pt["positions"].as<std::vector<double>>(),
                      pt["velocities"].as<std::vector<double>>(),
                      pt["accelerations"].as<std::vector<double>>(),
                      pt["time_from_start"].as<double>());
  }
  // Every number has a decimal point: YAML 1.1 readers (PyYAML) take them for floats.
  std::ifstream yin(yaml_file);
  std::stringstream text;
  text << yin.rdbuf();
  EXPECT_NE(text.str().find("\"time_from_start\": 0.0}"), std::string::npos);
  EXPECT_EQ(text.str().find(", 0,"), std::string::npos);

  // Deterministic: the same plan and rate, the same bytes.
  EXPECT_EQ(trajectory_to_yaml(tr), text.str());
  EXPECT_EQ(trajectory_to_json(tr),
            trajectory_to_json(sample_task_trajectory(p.problem.robot, p.plan, rate)));
}

TEST_F(TrajectoryFiles, UnknownExtensionIsInvalidInputAndWritesNothing) {
  const Planned& p = pick_place_move();
  for (const std::string name : {"task.txt", "task", "task.json.bak", "yaml"}) {
    const fs::path file = dir_ / name;
    try {
      write_trajectory_file(file.string(), p.problem.robot, p.plan);
      FAIL() << "no error for " << name;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "--trajectory");
      EXPECT_NE(std::string(e.what()).find("expected a file name ending in .yaml, .yml or .json"),
                std::string::npos)
          << e.what();
    }
    EXPECT_FALSE(fs::exists(file)) << name;
  }
  EXPECT_EQ(trajectory_format_of("a/b.JSON"), TrajectoryFormat::kJson);
  EXPECT_EQ(trajectory_format_of("a.d/b.yaml"), TrajectoryFormat::kYaml);
  EXPECT_EQ(trajectory_format_of("a.json/b"), std::nullopt);
}

}  // namespace
}  // namespace hump
