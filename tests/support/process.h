// Running navtool and navd from a test, as a user runs them: the exit status
// and what they printed.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace navd::test {

struct CommandResult {
  int status = -1;
  std::string output;  // stdout (and whatever the command line redirects to it)
};

/// Runs `command` through the shell (popen).
inline CommandResult run_command(const std::string& command) {
  CommandResult r;
  FILE* p = popen(command.c_str(), "r");
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) r.output.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  return r;
}

/// `navtool ARGS`, stdout and stderr together.
inline CommandResult navtool(const std::string& args) {
  return run_command(std::string(NAVD_BINARY_DIR) + "/tools/navtool " + args + " 2>&1");
}

/// `navd ARGS`, stdout and stderr together.
inline CommandResult navd(const std::string& args) {
  return run_command(std::string(NAVD_BINARY_DIR) + "/daemon/navd " + args + " 2>&1");
}

}  // namespace navd::test
