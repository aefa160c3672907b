// Seeded random scenarios for stress tests and `hump random`: a table with 1–6 boxes and
// cylinders of random sizes and poses, one of them picked with a side grasp that the arm can
// reach, placed on a free spot of the table, then the arm moves home. The result is a scenario
// file's text (docs/scenario-file.md) and the Problem read back from it, so that a file
// written by `hump random` and the Problem a test plans are the same thing.
// Sampling, screens and the numbers: docs/random-scenarios.md.
#pragma once

#include <cstdint>
#include <string>

#include "hump/plan/problem.hpp"
#include "hump/robot/aros.hpp"

namespace hump {

struct RandomScenarioOptions {
  ArmSide arm = ArmSide::kRight;  ///< which arm of ARoS works (robots/aros.yaml has both)
  /// robot.file as written into the scenario: relative to `base_dir`, or absolute. Must name
  /// robots/aros.yaml or a copy of it (the sampling regions are ARoS's).
  std::string robot_file;
  /// The folder the scenario is read from (where `hump random` writes it); "" = current.
  std::string base_dir;
  int min_objects = 1;  ///< objects on the table, the picked one included (1…6)
  int max_objects = 6;
  int max_attempts = 400;  ///< scenes drawn before giving up (std::runtime_error)
};

struct RandomScenario {
  std::string yaml;        ///< the scenario file's text
  Problem problem;         ///< `yaml` read back with read_scenario_string
  std::uint64_t seed = 0;  ///< the seed it was made from
  int attempts = 0;        ///< scenes drawn until one passed every screen (≥ 1)
  /// Why the rejected draws failed, counted: reach (no free spot, a palm pose beyond the
  /// arm's reach, or no reach certificate), pick and place (no certificate there that clears
  /// the planner's clearance pairs), start (the home posture overlaps an object).
  int rejected_reach = 0, rejected_pick = 0, rejected_place = 0, rejected_start = 0;
  double generate_ms = 0.0;  ///< wall clock of the draws and screens (ms)
};

/// The seed of scenario `index` of a run seeded `run_seed`: splitmix64 of both, so that runs
/// with neighbouring seeds share no scenario.
std::uint64_t scenario_seed(std::uint64_t run_seed, std::uint64_t index);

/// Draws scenes from std::mt19937_64(seed) until one passes the screens. Deterministic: the
/// same seed and options give the same text on every platform (uniform numbers by a fixed
/// formula from the engine's output, not std:: distributions). Throws InputError when the
/// robot file cannot be read, std::invalid_argument for bad options, std::runtime_error when
/// no scene passed within max_attempts.
RandomScenario make_random_scenario(std::uint64_t seed, const RandomScenarioOptions& options);

}  // namespace hump
