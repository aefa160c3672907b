#include "commands.hpp"

namespace hump::cli {

Command add_metrics_command(CLI::App& root) {
  CLI::App* sub = root.add_subcommand("metrics", "(not yet implemented)");
  return {sub, [] { return 1; }};
}

}  // namespace hump::cli
