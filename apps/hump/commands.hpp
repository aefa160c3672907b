// Subcommands of the `hump` CLI. Each lives in its own cmd_<name>.cpp and registers itself
// here: it adds its CLI11 subcommand and returns the function that runs it (returning an
// ExitCode). Errors in user input are thrown as hump::InputError; main() maps them to exit 2.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace hump::cli {

using Runner = std::function<int()>;

struct Command {
  CLI::App* app = nullptr;
  Runner run;
};

Command add_metrics_command(CLI::App& root);
Command add_demo_command(CLI::App& root);
Command add_robot_command(CLI::App& root);
Command add_plan_command(CLI::App& root);
Command add_experiments_command(CLI::App& root);
Command add_verify_command(CLI::App& root);
Command add_random_command(CLI::App& root);
Command add_view_command(CLI::App& root);
Command add_bench_command(CLI::App& root);
Command add_mbm_command(CLI::App& root);

}  // namespace hump::cli
