// Writing plans: the result document of `hump plan -o RESULT.json` (schema "hump.result/1",
// every key in docs/result-format.md) and the per-movement CSV files of `--csv DIR`. Besides
// the plan, the document carries what a viewer needs to draw it (`model`: kinematic tree, link
// shapes, collision spheres; `scene`; `task`), all taken from the Problem.
// Deterministic: the same problem and plan give the same bytes, except the wall-clock
// `solve_ms` fields (which ResultOptions::wall_clock = false writes as 0).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hump/plan/plan_result.hpp"
#include "hump/plan/problem.hpp"

namespace hump {

/// The schema version written in the result's "schema" key.
inline constexpr const char* kResultSchema = "hump.result/1";

struct ResultOptions {
  /// Write the measured solve times (ms); false writes 0 instead, for byte-for-byte
  /// comparisons of runs.
  bool wall_clock = true;
};

/// The result document as JSON text (SI units: m, rad, s; times of solves in ms). Keys in a
/// fixed order, doubles in shortest round-trip form, NaN and infinities as null.
std::string result_to_json(const Problem& problem, const Plan& plan,
                           const ResultOptions& options = {});

/// Writes result_to_json() to `path` atomically (whole or not at all). Throws
/// std::runtime_error naming the path when it cannot be written.
void write_result_file(const std::string& path, const Problem& problem, const Plan& plan,
                       const ResultOptions& options = {});

struct CsvOptions {
  /// Sample each phase's closed form at this rate (Hz, see rate_instants() in
  /// trajectory_export.hpp) instead of writing the planner's samples.
  std::optional<double> rate_hz;
};

/// Writes, for every movement that has phases, `<dir>/<name>_joints.csv` (t, phase, then
/// q_<joint>, qd_<joint>, qdd_<joint> per joint name of the robot: every sample of every
/// phase, t from the start of the task) and `<dir>/<name>_palm.csv` (t, x, y, z: the palm
/// path, readable by `hump metrics`). The samples are the planner's, or the closed forms at
/// options.rate_hz. Creates `dir`; returns the paths written. Throws std::runtime_error when a
/// file cannot be written, hump::InputError for a bad rate. Written by src/io/result_csv.cpp.
std::vector<std::string> write_result_csv(const std::string& dir, const Problem& problem,
                                          const Plan& plan, const CsvOptions& options = {});

}  // namespace hump
