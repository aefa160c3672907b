// Reading a result document (`hump plan -o RESULT.json`, schema "hump.result/1",
// docs/result-format.md) back into a Plan: every movement with its NLP records and measures, and
// every phase with its closed form rebuilt from the written parameters (kind, duration, start
// and target states, bounce), its timing, samples and palm path. Keys the reader does not know
// are ignored (the format's rule for additions). Every problem is an InputError (exit code 2)
// naming the file, the line and column, and the key path, e.g.
// `out.json:120:18: movements[0].phases[1].duration: found a string, expected a number`.
#pragma once

#include <Eigen/Core>
#include <string>

#include "hump/plan/plan_result.hpp"

namespace hump {

/// A result document as read.
struct ResultDocument {
  std::string schema;    ///< "hump.result/1"
  std::string robot;     ///< the robot's name
  std::string scenario;  ///< the scenario file it was planned from
  int dof = 0;
  int arm_dof = 0;
  bool ok = false;                ///< its top-level status is "ok"
  Eigen::VectorXd start_posture;  ///< rad, size dof
  Plan plan;                      ///< plan.solve_ms is the document's solve_ms
};

/// Reads a result file. Throws InputError (file, line, column, key path) when it is not JSON,
/// not schema hump.result/1, lacks a key, has a value of the wrong type or size, or holds a
/// phase whose closed form cannot be rebuilt or does not reproduce its written boundary states
/// (within 1e-6 absolute + 1e-6 relative).
ResultDocument read_result_file(const std::string& path);

/// The same from text; `display_name` stands for the file in messages.
ResultDocument read_result_string(const std::string& text, const std::string& display_name);

}  // namespace hump
