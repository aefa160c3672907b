#include "commands.hpp"

namespace hump::cli {

Command add_demo_command(CLI::App& root) {
  CLI::App* sub = root.add_subcommand("demo", "(not yet implemented)");
  return {sub, [] { return 1; }};
}

}  // namespace hump::cli
