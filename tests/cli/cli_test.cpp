// The `hump` binary end to end: the demo's outputs agree with the library, the robot
// summary, and bad arguments give exit code 2 without leaving files behind.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "../support/cli_run.hpp"
#include "hump/io/result_reader.hpp"
#include "hump/robot/aros.hpp"
#include "hump/robot/kinematics.hpp"
#include "hump/solve/backends.hpp"

namespace hump {
namespace {

using test::CliRun;
using test::run_cli;

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("hump_cli_test_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(CliDemo, WritesATrajectoryThatStartsAtHomeAndEndsAtTheTarget) {
  const auto dir = fresh_dir("demo");
  const CliRun r = run_cli("demo -o " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::ifstream in(dir / "result.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  // The result format of `hump plan` (docs/result-format.md), not a shape of its own.
  EXPECT_EQ(j["schema"], "hump.result/1");
  EXPECT_EQ(j["status"], "ok");
  ASSERT_EQ(j["movements"].size(), 1u);
  const auto& movement = j["movements"][0];
  EXPECT_EQ(movement["status"], "ok");
  EXPECT_EQ(movement["strategy"], "direct");
  const auto& phase = movement["phases"][0];
  EXPECT_EQ(phase["kind"], "direct");
  const auto& q = phase["samples"]["q"];
  const int steps = phase["timing"]["steps"];
  ASSERT_EQ(static_cast<int>(q.size()), steps + 1);
  const RobotModel aros = make_aros(ArmSide::kRight);
  for (int i = 0; i < aros.dof(); ++i) EXPECT_NEAR(q[0][i].get<double>(), aros.home[i], 1e-12);
  // The palm column agrees with forward kinematics of the joint column.
  const Kinematics kin(aros);
  KinematicsData d = kin.make_data();
  Eigen::VectorXd last(aros.dof());
  for (int i = 0; i < aros.dof(); ++i) last[i] = q[steps][i].get<double>();
  kin.forward(last, d);
  for (int a = 0; a < 3; ++a)
    EXPECT_NEAR(phase["palm"][steps][a].get<double>(), kin.point(d, kPalm)[a], 1e-12);
  // Rest to rest, within the speed limits, and a single bell-shaped unit.
  for (int i = 0; i < aros.dof(); ++i) {
    EXPECT_NEAR(phase["samples"]["qd"][0][i].get<double>(), 0.0, 1e-12);
    EXPECT_NEAR(phase["samples"]["qd"][steps][i].get<double>(), 0.0, 1e-12);
    EXPECT_LE(phase["timing"]["peak_velocity"][i].get<double>(), aros.omega_max[i]);
    EXPECT_LE(phase["timing"]["peak_acceleration"][i].get<double>(), aros.alpha_max[i]);
  }
  EXPECT_EQ(movement["measures"]["nmu"], 1);
  EXPECT_GT(movement["measures"]["njs"].get<double>(), 18.9);
  EXPECT_LT(movement["measures"]["njs"].get<double>(), 30.0);
  // The result reader of `hump view` and `hump verify` reads it back.
  const ResultDocument doc = read_result_file((dir / "result.json").string());
  EXPECT_TRUE(doc.ok);
  ASSERT_EQ(doc.plan.movements.size(), 1u);
  EXPECT_EQ(doc.plan.movements[0].phases.size(), 1u);

  // `hump metrics` on the written palm path reproduces the measures in the result.
  const CliRun m = run_cli("metrics " + (dir / "hand_path.csv").string());
  ASSERT_EQ(m.exit_code, 0) << m.out;
  const nlohmann::json mj = nlohmann::json::parse(m.out);
  EXPECT_NEAR(mj["njs"].get<double>(), movement["measures"]["njs"].get<double>(), 1e-9);
  EXPECT_EQ(mj["nmu"], movement["measures"]["nmu"]);
}

TEST(CliDemo, BadTargetIsInvalidInputAndWritesNothing) {
  const auto dir = fresh_dir("demo_bad");
  CliRun r = run_cli("demo -o " + dir.string() + " --to 1 2 3");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("expected 11"), std::string::npos) << r.out;
  r = run_cli("demo -o " + dir.string() + " --to 500 0 0 0 0 0 0 0 0 0 0");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("joint 1"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir));
  r = run_cli("demo --robot /no/such/robot.yaml -o " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir));
}

TEST(CliRobot, PrintsKeyPointsAndSpheres) {
  const CliRun r = run_cli("robot --spheres");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["key_points"]["palm"][0].get<double>(), -0.222, 1e-3);
  EXPECT_EQ(j["sphere_count"].get<int>(), static_cast<int>(j["spheres"].size()));
  EXPECT_GT(j["sphere_count"].get<int>(), 15);
  // The file and the built-in model print the same.
  const CliRun f = run_cli(std::string("robot --spheres --arm right --robot ") + HUMP_SOURCE_DIR + "/robots/aros.yaml");
  ASSERT_EQ(f.exit_code, 0) << f.out;
  const nlohmann::json jf = nlohmann::json::parse(f.out);
  EXPECT_EQ(jf["sphere_count"], j["sphere_count"]);
  EXPECT_NEAR(jf["key_points"]["palm"][1].get<double>(), j["key_points"]["palm"][1].get<double>(), 1e-12);
  // A file with several arms needs --arm: invalid input, with the choices in the message.
  const CliRun none = run_cli(std::string("robot --robot ") + HUMP_SOURCE_DIR + "/robots/aros.yaml");
  EXPECT_EQ(none.exit_code, 2) << none.out;
  EXPECT_NE(none.out.find("right"), std::string::npos) << none.out;
}

TEST(CliPlan, PlansAScenarioAndWritesTheResult) {
  const auto dir = fresh_dir("plan");
  const std::string out = (dir / "result.json").string();
  const CliRun r = run_cli("plan " + std::string(HUMP_SOURCE_DIR) +
                           "/examples/scenarios/move_free.yaml -o " + out + " --csv " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::ifstream in(out);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["schema"], "hump.result/1");
  EXPECT_EQ(j["movements"][0]["status"], "ok");
  EXPECT_TRUE(std::filesystem::exists(dir / "reach_palm.csv"));
}

TEST(CliPlan, ManyScenariosOnTwoThreadsWriteOneResultEach) {
  const auto dir = fresh_dir("plan_batch");
  const std::string examples = std::string(HUMP_SOURCE_DIR) + "/examples/scenarios/";
  const CliRun r = run_cli("plan " + examples + "move_free.yaml " + examples + "drink_pick.yaml -j 2 -o " +
                           dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* stem : {"move_free", "drink_pick"}) {
    std::ifstream in(dir / (std::string(stem) + ".json"));
    ASSERT_TRUE(in) << stem;
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j["movements"][0]["status"], "ok") << stem;
  }
  // The summaries in the order given.
  EXPECT_LT(r.out.find("move_free.yaml: 1 of 1"), r.out.find("drink_pick.yaml: 1 of 1")) << r.out;
  // Options for one scenario, a zero thread count, two results of one name: invalid input.
  const CliRun csv = run_cli("plan " + examples + "move_free.yaml " + examples + "drink_pick.yaml --csv " +
                             dir.string());
  EXPECT_EQ(csv.exit_code, 2) << csv.out;
  EXPECT_NE(csv.out.find("--csv"), std::string::npos) << csv.out;
  const CliRun zero = run_cli("plan " + examples + "move_free.yaml " + examples + "drink_pick.yaml -j 0");
  EXPECT_EQ(zero.exit_code, 2) << zero.out;
  const CliRun twice = run_cli("plan " + examples + "move_free.yaml " + examples + "move_free.yaml -o " +
                               (dir / "twice").string());
  EXPECT_EQ(twice.exit_code, 2) << twice.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "twice"));
}

TEST(CliPlan, UnreachableTargetExitsWithThreeAndSaysWhere) {
  const auto dir = fresh_dir("plan_unreachable");
  std::filesystem::create_directories(dir);
  const auto scenario = dir / "far.yaml";
  std::ofstream(scenario) << "robot: {file: " << HUMP_SOURCE_DIR << "/robots/aros.yaml, arm: right}\n"
                          << "targets:\n  - {name: far, position: [-2.5, 0.4, 1.0], quaternion: [1, 0, 0, 0]}\n"
                          << "task:\n  - {name: reach, type: move, target: far}\n";
  const CliRun r = run_cli("plan " + scenario.string() + " -o " + (dir / "r.json").string());
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_NE(r.out.find("reach"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("transport"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("unreachable"), std::string::npos) << r.out;
  // A malformed scenario is invalid input and leaves no result behind.
  std::ofstream(dir / "bad.yaml") << "task: [\n";
  const CliRun bad = run_cli("plan " + (dir / "bad.yaml").string() + " -o " + (dir / "bad.json").string());
  EXPECT_EQ(bad.exit_code, 2) << bad.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.json"));
}

// --solver picks the backend of every NLP, and the result says which one answered.
TEST(CliPlan, SolverOptionSetsTheBackendOfEveryNlp) {
  const auto dir = fresh_dir("plan_solver");
  const std::string scenario = std::string(HUMP_SOURCE_DIR) + "/examples/scenarios/drink_pick.yaml";
  for (const std::string backend : {"ipopt", "dense"}) {
    const std::string out = (dir / (backend + ".json")).string();
    const CliRun r = run_cli("plan " + scenario + " --solver " + backend + " -q -o " + out);
    if (backend == "ipopt" && !ipopt_available()) {  // a build without IPOPT refuses it
      EXPECT_EQ(r.exit_code, 2) << r.out;
      EXPECT_NE(r.out.find("HUMP_WITH_IPOPT=OFF"), std::string::npos) << r.out;
      EXPECT_FALSE(std::filesystem::exists(out));
      continue;
    }
    ASSERT_EQ(r.exit_code, 0) << r.out;
    std::ifstream in(out);
    const nlohmann::json j = nlohmann::json::parse(in);
    int nlps = 0;
    for (const auto& m : j["movements"])
      for (const auto& n : m["nlps"]) {
        ++nlps;
        // A dense solve may hand over to IPOPT (its fallback), never the other way.
        if (n["fallbacks"] == 0) EXPECT_EQ(n["backend"], backend) << n.dump();
      }
    EXPECT_GE(nlps, 3);
  }
  const CliRun bad = run_cli("plan " + scenario + " --solver mumps -o " + (dir / "x.json").string());
  EXPECT_EQ(bad.exit_code, 2) << bad.out;
  EXPECT_NE(bad.out.find("mumps"), std::string::npos) << bad.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.json"));
}

// One rule for the streams: summaries to stdout; errors and the reasons of a failure
// (exit 2 input, exit 3 no solution) to stderr, also with --quiet.
TEST(CliPlan, SummaryOnStdoutReasonsOnStderr) {
  const auto dir = fresh_dir("plan_streams");
  std::filesystem::create_directories(dir);
  const auto scenario = dir / "far.yaml";
  std::ofstream(scenario) << "robot: {file: " << HUMP_SOURCE_DIR << "/robots/aros.yaml, arm: right}\n"
                          << "targets:\n  - {name: far, position: [-2.5, 0.4, 1.0], quaternion: [1, 0, 0, 0]}\n"
                          << "task:\n  - {name: reach, type: move, target: far}\n";
  test::CliStreams r = test::run_cli_streams("plan " + scenario.string());
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.out.find("reach (move): FAILED in transport"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("total "), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("unreachable"), std::string::npos) << r.out;
  EXPECT_TRUE(r.err.starts_with("error: reach: no solution in transport")) << r.err;
  EXPECT_NE(r.err.find("unreachable"), std::string::npos) << r.err;
  r = test::run_cli_streams("plan -q " + scenario.string());
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("unreachable"), std::string::npos) << r.err;

  // A planned task: the summary only, its figures rounded for people.
  r = test::run_cli_streams("plan " + std::string(HUMP_SOURCE_DIR) + "/examples/scenarios/move_free.yaml");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.err, "");
  const std::size_t at = r.out.find(", duration ");
  ASSERT_NE(at, std::string::npos) << r.out;
  const std::string duration = r.out.substr(at + 11, r.out.find(' ', at + 11) - at - 11);
  ASSERT_NE(duration.find('.'), std::string::npos) << r.out;
  EXPECT_EQ(duration.size() - duration.find('.'), 3u) << "0.01 s: " << r.out;
  // The solve time: 3 significant digits (or whole ms), not the double's 6 or 17.
  const std::size_t ok = r.out.find(": ok, ");
  ASSERT_NE(ok, std::string::npos) << r.out;
  const std::string ms = r.out.substr(ok + 6, r.out.find(" ms", ok) - ok - 6);
  const std::string digits = ms.substr(ms.find_first_not_of("0."));
  EXPECT_LE(std::count_if(digits.begin(), digits.end(), ::isdigit),
            ms.find('.') == std::string::npos ? 9 : 3)
      << r.out;

  // Invalid input: nothing on stdout, the located message on stderr.
  std::ofstream(dir / "bad.yaml") << "task: [\n";
  r = test::run_cli_streams("plan " + (dir / "bad.yaml").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(r.err.starts_with("error: " + (dir / "bad.yaml").string())) << r.err;
}

TEST(Cli, UnknownSubcommandAndOptionsAreInvalidInput) {
  EXPECT_EQ(run_cli("frobnicate").exit_code, 2);
  EXPECT_EQ(run_cli("demo --no-such-option").exit_code, 2);
  EXPECT_EQ(run_cli("robot --arm middle").exit_code, 2);
  EXPECT_EQ(run_cli("--help").exit_code, 0);
}

}  // namespace
}  // namespace hump
