// `hump`: the command-line front end. Argument handling and I/O only; the work is in the library.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <vector>

#include "commands.hpp"
#include "hump/io/input_error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"hump: human-like upper-limb motion planner"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "hump 0.1.0");
  std::vector<hump::cli::Command> commands = {
      hump::cli::add_metrics_command(app),
      hump::cli::add_demo_command(app),
      hump::cli::add_robot_command(app),
      hump::cli::add_plan_command(app),
      hump::cli::add_experiments_command(app),
      hump::cli::add_verify_command(app),
      hump::cli::add_random_command(app),
      hump::cli::add_view_command(app),
      hump::cli::add_bench_command(app),
      hump::cli::add_mbm_command(app),
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 prints help and usage errors itself; usage errors are invalid input.
    const int code = app.exit(e);
    return code == 0 ? hump::kExitOk : hump::kExitInvalidInput;
  }
  try {
    for (auto& c : commands)
      if (c.app->parsed()) return c.run();
  } catch (const hump::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return hump::kExitInvalidInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return hump::kExitFailure;
  }
  return hump::kExitFailure;
}
