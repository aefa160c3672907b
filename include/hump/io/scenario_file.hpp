// Reading scenario files (YAML; format in docs/scenario-file.md): the robot (a robot file or an
// inline robot), its start posture, the scene (objects, targets, grasps), the planner's
// settings and the task, a sequence of move / pick / place movements. Everything is validated
// before planning: every problem is an InputError (exit code 2) with file, line, column and
// field path. Whether a well-formed task can be planned (a target out of reach) is the
// planner's answer, not an input error.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "hump/plan/problem.hpp"

namespace hump {

/// The top-level fields of a scenario file (besides `units`).
inline const std::vector<std::string_view> kScenarioKeys = {
    "robot", "start_posture", "scene", "objects", "targets", "grasps", "settings", "task"};

/// Reads a scenario file. Relative file names inside it (`robot.file`, `scene`) are resolved
/// against the scenario file's folder. The result is in SI units (m, rad, s);
/// Problem::source is `path`.
Problem read_scenario_file(const std::string& path);

/// The same from text; `display_name` stands for the file name in messages and becomes
/// Problem::source; relative file names resolve against `base_dir` (empty: the current
/// folder).
Problem read_scenario_string(const std::string& text, const std::string& display_name,
                             const std::string& base_dir = "");

}  // namespace hump
