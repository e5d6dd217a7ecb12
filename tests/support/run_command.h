#pragma once
// Running a shell command or the prisme binary from a test: exit code and the combined
// standard output and error.
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace prisme::testing {

struct CommandResult {
  int exitCode;
  std::string output;  // stdout and stderr
};

inline CommandResult runShell(const std::string& cmd) {
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  std::string out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  int status = pclose(p);
  return {WEXITSTATUS(status), out};
}

// `args` after the prisme binary the build made (PRISME_BINARY).
inline CommandResult runPrisme(const std::string& args) {
  return runShell(std::string(PRISME_BINARY) + " " + args);
}

}  // namespace prisme::testing
