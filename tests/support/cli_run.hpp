// Runs the `hump` CLI built with the tests (HUMP_CLI_PATH), capturing stdout with stderr merged
// and the exit code. Shared by the CLI-level tests (cli, verify, stress, viewer).
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace hump::test {

struct CliRun {
  int exit_code = -1;  ///< −1 when the process did not exit normally
  std::string out;     ///< stdout and stderr
};

/// `env` is prepended to the command line (e.g. "VAR=value").
inline CliRun run_cli(const std::string& args, const std::string& env = "") {
  const std::string cmd =
      (env.empty() ? "" : env + " ") + std::string(HUMP_CLI_PATH) + " " + args + " 2>&1";
  CliRun r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), static_cast<int>(buf.size()), pipe)) r.out += buf.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace hump::test
