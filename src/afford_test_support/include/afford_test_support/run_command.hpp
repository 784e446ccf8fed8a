// afford_test_support::core. Runs a shell command as a user would and returns its exit code and its output (stdout and
// stderr together): for tests of the `afford` command and of the workspace scripts.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace afford::testing {

struct CommandResult {
  int code = -1;    // exit status; -1 when the command could not run or was killed by a signal
  std::string out;  // stdout and stderr, interleaved as written
};

inline CommandResult run_command(const std::string& command) {
  CommandResult r;
  // Braces: the stderr of every command of a compound one (a; b), not only of the last.
  FILE* p = popen(("{ " + command + "\n} 2>&1").c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace afford::testing
