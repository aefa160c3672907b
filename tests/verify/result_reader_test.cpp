// Reading result documents: a planned pick-place-move task written by the result writer reads
// back into the same Plan (closed forms rebuilt, every written number recovered); unknown keys
// are ignored; malformed documents give InputErrors naming the file, line, column and key.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "hump/io/input_error.hpp"
#include "hump/io/result_json.hpp"
#include "hump/io/result_reader.hpp"
#include "hump/io/scenario_file.hpp"
#include "hump/plan/planner.hpp"

namespace hump {
namespace {

using nlohmann::json;

struct Fixture {
  Problem problem;
  Plan plan;
  std::string text;
};

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture x;
    x.problem = read_scenario_file(std::string(HUMP_SOURCE_DIR) +
                                   "/examples/scenarios/pick_place_move.yaml");
    x.plan = plan_task(x.problem);
    x.text = result_to_json(x.problem, x.plan);
    return x;
  }();
  return f;
}

bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

// 1-based line of a byte offset.
int line_of(const std::string& text, size_t offset) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(offset), '\n'));
}

// Reads `text`, expecting an InputError; returns it.
InputError read_error(const std::string& text) {
  try {
    read_result_string(text, "bad.json");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("", 0, 0, "", "");
}

TEST(ResultReader, ReadsBackThePlanItWasWrittenFrom) {
  const Fixture& f = fixture();
  ASSERT_TRUE(f.plan.ok());
  const ResultDocument doc = read_result_string(f.text, "pick_place_move.json");
  EXPECT_EQ(doc.schema, "hump.result/1");
  EXPECT_EQ(doc.robot, f.problem.robot.name);
  EXPECT_EQ(doc.dof, f.problem.robot.dof());
  EXPECT_EQ(doc.arm_dof, f.problem.robot.arm_dof());
  EXPECT_TRUE(doc.ok);
  EXPECT_EQ(doc.start_posture, f.problem.start_posture);
  EXPECT_EQ(doc.plan.solve_ms, f.plan.solve_ms);
  ASSERT_EQ(doc.plan.movements.size(), f.plan.movements.size());
  for (size_t m = 0; m < f.plan.movements.size(); ++m) {
    const MovementResult &a = f.plan.movements[m], &b = doc.plan.movements[m];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.type, b.type);
    EXPECT_EQ(a.ok(), b.ok());
    EXPECT_EQ(a.solve_ms, b.solve_ms);
    EXPECT_TRUE(same(a.measures.njs, b.measures.njs));
    EXPECT_EQ(a.measures.nmu, b.measures.nmu);
    EXPECT_TRUE(same(a.measures_all_phases.sparc, b.measures_all_phases.sparc));
    EXPECT_EQ(a.end_state.q, b.end_state.q);
    EXPECT_EQ(a.end_state.qdd, b.end_state.qdd);
    ASSERT_EQ(a.nlps.size(), b.nlps.size());
    for (size_t k = 0; k < a.nlps.size(); ++k) {
      EXPECT_EQ(a.nlps[k].name, b.nlps[k].name);
      EXPECT_EQ(a.nlps[k].status, b.nlps[k].status);
      EXPECT_EQ(a.nlps[k].iterations, b.nlps[k].iterations);
      EXPECT_TRUE(same(a.nlps[k].objective, b.nlps[k].objective));
    }
    ASSERT_EQ(a.phases.size(), b.phases.size());
    for (size_t j = 0; j < a.phases.size(); ++j) {
      const PhaseResult &x = a.phases[j], &y = b.phases[j];
      EXPECT_EQ(x.name, y.name);
      EXPECT_EQ(x.trajectory.kind(), y.trajectory.kind());
      EXPECT_EQ(x.trajectory.duration(), y.trajectory.duration());
      EXPECT_EQ(x.start_time, y.start_time);
      EXPECT_EQ(x.bounce_used, y.bounce_used);
      EXPECT_EQ(x.min_clearance, y.min_clearance);
      EXPECT_EQ(x.min_clearance_pair, y.min_clearance_pair);
      EXPECT_EQ(x.timing.steps, y.timing.steps);
      EXPECT_EQ(x.timing.time_step, y.timing.time_step);
      EXPECT_EQ(x.timing.peak_velocity, y.timing.peak_velocity);
      EXPECT_EQ(x.samples.t, y.samples.t);
      EXPECT_EQ(x.samples.q, y.samples.q);
      EXPECT_EQ(x.samples.qdd, y.samples.qdd);
      EXPECT_EQ(x.palm, y.palm);
      // The rebuilt closed form is the planner's, at any instant.
      const double T = x.trajectory.duration();
      for (double u : {0.0, 0.13, 0.5, 0.77, 1.0}) {
        const JointSample sx = x.trajectory.evaluate(u * T), sy = y.trajectory.evaluate(u * T);
        EXPECT_LT((sx.q - sy.q).cwiseAbs().maxCoeff(), 1e-12);
        EXPECT_LT((sx.qd - sy.qd).cwiseAbs().maxCoeff(), 1e-12);
        EXPECT_LT((sx.qdd - sy.qdd).cwiseAbs().maxCoeff(), 1e-11);
      }
      EXPECT_LT((x.samples.qddd - y.samples.qddd).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
}

// A via phase (docs/via-postures.md) and the movement's strategy survive the round trip: the
// transport of the first movement replaced by a movement through two via-postures.
TEST(ResultReader, ReadsBackAViaPhaseAndTheStrategy) {
  const Fixture& f = fixture();
  ASSERT_TRUE(f.plan.ok());
  for (const MovementResult& m : f.plan.movements) EXPECT_FALSE(m.strategy.empty()) << m.name;
  Plan plan = f.plan;
  PhaseResult& ph = plan.movements[0].phases[0];
  ASSERT_EQ(ph.name, "transport");
  const JointState a = ph.trajectory.start_state(), b = ph.trajectory.end_state();
  Eigen::MatrixXd vias(a.q.size(), 2);
  vias.col(0) = a.q + 0.3 * (b.q - a.q) + Eigen::VectorXd::Constant(a.q.size(), 0.05);
  vias.col(1) = a.q + 0.7 * (b.q - a.q) - Eigen::VectorXd::Constant(a.q.size(), 0.02);
  ph.trajectory = Phase::via(a, b, vias, Eigen::Vector2d(0.3, 0.7), ph.trajectory.duration());
  ph.samples = ph.trajectory.sample(ph.timing.steps);
  plan.movements[0].strategy = "via(2)";
  const ResultDocument doc = read_result_string(result_to_json(f.problem, plan), "via.json");
  const MovementResult& m = doc.plan.movements[0];
  EXPECT_EQ(m.strategy, "via(2)");
  EXPECT_EQ(doc.plan.movements[1].strategy, f.plan.movements[1].strategy);
  const Phase& y = m.phases[0].trajectory;
  ASSERT_EQ(y.kind(), PhaseKind::kVia);
  EXPECT_EQ(y.via_postures(), vias);
  EXPECT_EQ(y.via_times(), Eigen::Vector2d(0.3, 0.7));
  for (double u : {0.0, 0.2, 0.3, 0.45, 0.7, 0.9, 1.0}) {
    const JointSample sx = ph.trajectory.evaluate(u * y.duration()), sy = y.evaluate(u * y.duration());
    EXPECT_LT((sx.q - sy.q).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((sx.qdd - sy.qdd).cwiseAbs().maxCoeff(), 1e-10);
  }
  // A via phase without its via-postures is refused.
  json j = json::parse(result_to_json(f.problem, plan));
  j["movements"][0]["phases"][0]["via"] = nullptr;
  EXPECT_NE(std::string(read_error(j.dump()).what()).find("via"), std::string::npos);
}

// The result format keeps a failure's kind as its "nlp" text, and the reason for the kinds
// without one: every kind the planner gives reads back as itself.
TEST(ResultReader, EveryFailureKindReadsBackAsItself) {
  const std::vector<std::pair<FailureKind, std::string>> failures = {
      {FailureKind::kTaskInput, "no target named shelf"},
      {FailureKind::kHandPosture, "the object is wider than the hand opens"},
      {FailureKind::kTargetPosture, "target unreachable"},
      {FailureKind::kTiming, "timing law: no_steps"},
      {FailureKind::kHandOff, "hand-off: joint 3 starts at 0.2 rad/s"},
      {FailureKind::kCollision, "dense check: clearance f1#0 / table short by 1 mm"},
      {FailureKind::kCollision, "direct movement fails the check and obstacle avoidance is off: x"},
      {FailureKind::kBouncePosture, "no collision-free bounce posture (infeasible)"},
      {FailureKind::kViaPostures, "no guide path"},
      {FailureKind::kDeadline, "the deadline of 5 ms passed"}};
  for (const auto& [kind, reason] : failures) {
    Plan plan = fixture().plan;
    plan.movements.resize(1);
    MovementResult& m = plan.movements[0];
    m.failure = kind;
    m.failure_phase = kind == FailureKind::kDeadline ? "" : "transport";
    m.failure_reason = reason;
    m.phases.clear();
    const ResultDocument doc =
        read_result_string(result_to_json(fixture().problem, plan), "failed.json");
    ASSERT_EQ(doc.plan.movements.size(), 1u);
    const MovementResult& back = doc.plan.movements[0];
    EXPECT_EQ(back.failure, kind) << to_string(kind) << " read back as " << to_string(back.failure);
    EXPECT_EQ(back.failure_reason, reason);
    EXPECT_EQ(back.failure_nlp(), m.failure_nlp());
  }
}

TEST(ResultReader, AFailureNlpThatNamesNoKindIsNamedAtItsKey) {
  Plan plan = fixture().plan;
  plan.movements.resize(1);
  plan.movements[0].failure = FailureKind::kTargetPosture;
  plan.movements[0].failure_phase = "transport";
  plan.movements[0].phases.clear();
  json j = json::parse(result_to_json(fixture().problem, plan));
  j["movements"][0]["failure"]["nlp"] = "grasp posture";
  const InputError e = read_error(j.dump(1));
  EXPECT_EQ(e.field(), "movements[0].failure.nlp");
  EXPECT_NE(std::string(e.what()).find("\"target posture\""), std::string::npos) << e.what();
}

TEST(FailureKind, NamesAreSnakeCaseAndTheNlpFieldsTellTheKindsApart) {
  std::set<std::string> names, nlps;
  int with_nlp = 0;
  for (int k = 0; k <= static_cast<int>(FailureKind::kDeadline); ++k) {
    const auto kind = static_cast<FailureKind>(k);
    const std::string name(to_string(kind));
    EXPECT_EQ(name.find_first_not_of("abcdefghijklmnopqrstuvwxyz_"), std::string::npos) << name;
    names.insert(name);
    if (!failure_nlp_field(kind).empty()) {
      ++with_nlp;
      nlps.insert(std::string(failure_nlp_field(kind)));
    }
  }
  EXPECT_EQ(names.size(), static_cast<size_t>(FailureKind::kDeadline) + 1);
  EXPECT_EQ(nlps.size(), static_cast<size_t>(with_nlp));
  EXPECT_EQ(failure_nlp_field(FailureKind::kBouncePosture), "bounce posture");
}

TEST(ResultReader, IgnoresKeysItDoesNotKnow) {
  json j = json::parse(fixture().text);
  j["model"] = {{"links", json::array({1, 2, 3})}};
  j["scene"] = json::array({{{"name", "table"}}});
  j["movements"][0]["phases"][0]["annotation"] = "later addition";
  const ResultDocument doc = read_result_string(j.dump(1), "extra.json");
  EXPECT_EQ(doc.plan.movements.size(), fixture().plan.movements.size());
}

TEST(ResultReader, ATruncatedFileIsNotJsonWithItsLocation) {
  const std::string& text = fixture().text;
  // Cut inside a line (just after a key's colon), so the end of input is on that line; a cut
  // right after a newline would put it on the next one.
  const std::size_t cut = text.find(':', text.size() / 2) + 1;
  const InputError e = read_error(text.substr(0, cut));
  EXPECT_EQ(e.file(), "bad.json");
  EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos) << e.what();
  EXPECT_EQ(e.line(), line_of(text, cut - 1));
  EXPECT_GT(e.column(), 0);
  for (const std::string& garbage : {std::string(), std::string("\x7f" "ELF\x02\x01\x01\0\0", 9), std::string("{\"schema\": }")})
    EXPECT_NE(std::string(read_error(garbage).what()).find("not valid JSON"), std::string::npos);
}

TEST(ResultReader, AnotherSchemaIsNamedAtItsKey) {
  std::string text = fixture().text;
  const size_t at = text.find("hump.result/1");
  text.replace(at, 13, "hump.result/2");
  const InputError e = read_error(text);
  EXPECT_EQ(e.field(), "schema");
  EXPECT_EQ(e.line(), line_of(text, at));
  EXPECT_NE(std::string(e.what()).find("expected \"hump.result/1\""), std::string::npos) << e.what();
  EXPECT_EQ(read_error("[1, 2]").field(), "");
  EXPECT_NE(std::string(read_error("[1, 2]").what()).find("expected a JSON object"), std::string::npos);
}

TEST(ResultReader, AMissingKeyIsNamedWithTheObjectItIsMissingFrom) {
  json j = json::parse(fixture().text);
  j["movements"][1]["phases"][0].erase("duration");
  const std::string text = j.dump(2);
  const InputError e = read_error(text);
  EXPECT_EQ(e.field(), "movements[1].phases[0].duration");
  EXPECT_NE(std::string(e.what()).find("missing key"), std::string::npos) << e.what();
  // The line of that phase object's opening brace: movement 1's "phases": [ then {.
  size_t at = text.find("\"movements\"");
  for (int m = 0; m < 2; ++m) at = text.find("\"phases\": [", at + 1);
  at = text.find('{', at);
  EXPECT_EQ(e.line(), line_of(text, at)) << e.what();
}

TEST(ResultReader, AValueOfTheWrongTypeIsNamedAtItsLine) {
  json j = json::parse(fixture().text);
  j["movements"][0]["phases"][1]["duration"] = "long";
  const std::string text = j.dump(2);
  const InputError e = read_error(text);
  EXPECT_EQ(e.field(), "movements[0].phases[1].duration");
  EXPECT_NE(std::string(e.what()).find("found the string \"long\", expected a number"), std::string::npos)
      << e.what();
  EXPECT_EQ(e.line(), line_of(text, text.find("\"long\"")));

  json k = json::parse(fixture().text);
  k["movements"][0]["phases"][0]["start_state"]["q"].erase(0);
  const InputError s = read_error(k.dump(2));
  EXPECT_EQ(s.field(), "movements[0].phases[0].start_state.q");
  EXPECT_NE(std::string(s.what()).find("expected an array of 11 numbers"), std::string::npos) << s.what();

  json n = json::parse(fixture().text);
  n["movements"][2]["type"] = "jump";
  EXPECT_EQ(read_error(n.dump(2)).field(), "movements[2].type");
  EXPECT_NE(std::string(read_error(n.dump(2)).what()).find("one of move, pick, place"), std::string::npos);
}

TEST(ResultReader, StatesTheClosedFormCannotReproduceAreRejected) {
  json j = json::parse(fixture().text);
  ASSERT_EQ(j["movements"][0]["phases"][1]["kind"], "approach");
  j["movements"][0]["phases"][1]["start_state"]["qd"][0] = 0.5;
  const InputError e = read_error(j.dump(2));
  EXPECT_EQ(e.field(), "movements[0].phases[1].start_state.qd[0]");
  EXPECT_NE(std::string(e.what()).find("approach closed form"), std::string::npos) << e.what();

  json c = json::parse(fixture().text);
  bool changed = false;
  for (auto& m : c["movements"])
    for (auto& p : m["phases"])
      if (p["kind"] == "composite" && !changed) {
        p["bounce"] = nullptr;
        changed = true;
      }
  ASSERT_TRUE(changed);
  EXPECT_NE(std::string(read_error(c.dump(2)).what()).find("for a composite phase"), std::string::npos);
}

TEST(ResultReader, NonFiniteAndOutOfRangeNumbersAreRejected) {
  std::string text = fixture().text;
  const size_t at = text.find("\"duration\": ", text.find("\"phases\""));
  const size_t end = text.find_first_of(",\n", at + 12);
  text.replace(at + 12, end - at - 12, "1e999");
  const InputError e = read_error(text);
  EXPECT_EQ(e.file(), "bad.json");
  EXPECT_EQ(e.line(), line_of(text, at)) << e.what();

  json j = json::parse(fixture().text);
  j["dof"] = -3;
  EXPECT_EQ(read_error(j.dump(2)).field(), "dof");
}

TEST(ResultReader, AMissingFileIsAnInputErrorNamingIt) {
  const std::string path = (std::filesystem::temp_directory_path() / "hump_no_such_result.json").string();
  std::filesystem::remove(path);
  try {
    read_result_file(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

}  // namespace
}  // namespace hump
