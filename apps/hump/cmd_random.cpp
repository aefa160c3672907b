// `hump random --seed S --count N --out DIR [--arm right|left|both] [--robot FILE]`: write N
// seeded random pick-place-home scenarios (docs/random-scenarios.md) as scenario files
// DIR/random_<S>_<i>.yaml that `hump plan` reads. Exit 0, or 2 for invalid arguments.
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "human_format.hpp"
#include "hump/gen/random_scenario.hpp"
#include "hump/io/atomic_file.hpp"
#include "hump/io/data_paths.hpp"
#include "hump/io/input_error.hpp"

namespace hump::cli {

namespace {

namespace fs = std::filesystem;

struct RandomArgs {
  std::uint64_t seed = 0;
  int count = 1;
  std::string out;
  std::string arm = "right";
  std::string robot;  ///< empty: robots/aros.yaml of the data folder (io/data_paths.hpp)
  bool quiet = false;
};

int run_random(const RandomArgs& args) {
  std::error_code ec;
  const std::string robot = args.robot.empty() ? data_path("robots/aros.yaml") : args.robot;
  if (!fs::is_regular_file(robot, ec))
    throw InputError("--robot", 0, 0, "",
                     "found no robot file \"" + robot + "\", expected the path of an ARoS robot file" +
                         (args.robot.empty() ? " (the data folder lacks robots/aros.yaml)"
                                             : " (relative paths start at the current folder)"));
  fs::create_directories(args.out, ec);
  if (ec)
    throw InputError("--out", 0, 0, "",
                     "cannot create the folder \"" + args.out + "\" (" + ec.message() +
                         "), expected a folder for the scenario files");
  // The scenarios name the robot file relative to their own folder.
  const fs::path out_dir = fs::absolute(args.out).lexically_normal();
  RandomScenarioOptions options;
  options.base_dir = out_dir.string();
  options.robot_file =
      fs::absolute(robot).lexically_normal().lexically_relative(out_dir).string();

  for (int i = 0; i < args.count; ++i) {
    const bool left = args.arm == "left" || (args.arm == "both" && i % 2 == 1);
    options.arm = left ? ArmSide::kLeft : ArmSide::kRight;
    const std::uint64_t seed = scenario_seed(args.seed, static_cast<std::uint64_t>(i));
    const RandomScenario s = make_random_scenario(seed, options);
    const fs::path file =
        out_dir / ("random_" + std::to_string(args.seed) + "_" + std::to_string(i) + ".yaml");
    write_file_atomically(file.string(), s.yaml);
    if (!args.quiet)
      std::cout << file.string() << ": " << (left ? "left" : "right") << " arm, "
                << s.problem.scene.objects.size() - 1 << " objects on the table, " << s.attempts
                << " draws (rejected: " << s.rejected_reach << " reach, " << s.rejected_start
                << " start, " << s.rejected_pick << " pick, " << s.rejected_place << " place), "
                << ms_text(s.generate_ms) << "\n";
  }
  return kExitOk;
}

}  // namespace

Command add_random_command(CLI::App& root) {
  auto args = std::make_shared<RandomArgs>();
  CLI::App* sub = root.add_subcommand(
      "random", "Write seeded random pick-place-home scenarios (docs/random-scenarios.md)");
  sub->add_option("--seed", args->seed, "Run seed (scenario i uses scenario_seed(S, i))")
      ->required();
  sub->add_option("--count", args->count, "Number of scenarios")->check(CLI::Range(1, 1000000));
  sub->add_option("--out", args->out, "Folder for the scenario files")->required();
  sub->add_option("--arm", args->arm, "Arm: right, left, or both (alternating, even i right)")
      ->check(CLI::IsMember({"right", "left", "both"}));
  sub->add_option("--robot", args->robot,
                  "ARoS robot file (default: robots/aros.yaml of the data folder, HUMP_DATA_DIR or "
                  "found from the executable)");
  sub->add_flag("-q,--quiet", args->quiet, "Print nothing but errors");
  return {sub, [args] { return run_random(*args); }};
}

}  // namespace hump::cli
