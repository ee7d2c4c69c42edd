// Runs the built `robocop` executable for end-to-end tests: its exit code and
// everything it printed (stdout and stderr together).
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace robocop::testing {

struct CliRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

// `exe` and `args` go through the shell: quote paths in `args` as needed.
inline CliRun run_cli(const std::string& exe, const std::string& args) {
  const std::string cmd = "'" + exe + "' " + args + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  CliRun r;
  if (!p) return r;
  char buf[4096];
  size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int status = ::pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace robocop::testing
