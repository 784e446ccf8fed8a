// afford_test_support::core. Folders a writer cannot write to, for the fault tests: a full disk
// (a tiny tmpfs) and a read-only folder (a read-only tmpfs). Tests run as root in CI, where
// chmod 0555 stops nobody, so these use mounts in a private mount namespace (`unshare -m`): the
// mount exists only for the wrapped command, and nothing outside sees it or has to clean it up.
#pragma once

#include <sched.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <string>

#include "afford_test_support/run_command.hpp"

namespace afford::testing {

// Empty when mounts can be made here (root, and unshare works); else why not, for GTEST_SKIP.
inline std::string why_no_private_mounts() {
  if (::geteuid() != 0) return "needs root for a private mount namespace (unshare -m)";
  const auto r = run_command("unshare -m true");
  if (r.code != 0) return "unshare -m fails here: " + r.out;
  return "";
}

// Runs `body` in a forked child with `folder` covered by a fresh tmpfs (mount `options`, e.g.
// "size=64k"; remounted read-only when `read_only`) in a private mount namespace, and returns
// the child's exit status (body's return value: 0 for success, a code of the test's own
// otherwise), 9x when the mount could not be made, -1 when the child died. For in-process
// tests of a writer; the test process itself never sees the mount.
inline int in_private_mount(const std::filesystem::path& folder, const std::string& options, bool read_only,
                            const std::function<int()>& body) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (unshare(CLONE_NEWNS) != 0) _exit(90);
    if (mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0) _exit(91);
    if (mount("tmpfs", folder.c_str(), "tmpfs", 0, options.c_str()) != 0) _exit(92);
    if (read_only && mount(nullptr, folder.c_str(), nullptr, MS_REMOUNT | MS_RDONLY, nullptr) != 0) _exit(93);
    int code = 95;
    try {
      code = body();
    } catch (...) {
      code = 94;  // an exception the body did not expect
    }
    _exit(code);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A shell command that runs `command` with `folder` (which must exist) covered by an empty
// tmpfs of `kib` KiB: writes beyond that fail with ENOSPC. `setup` runs first, on the new mount
// (e.g. to put input there).
inline std::string on_full_disk(const std::string& folder, int kib, const std::string& command,
                                const std::string& setup = "true") {
  const std::string inner = "mount -t tmpfs -o size=" + std::to_string(kib) + "k tmpfs '" +
                            folder + "' && { " + setup + "; } && { " + command + "; }";
  return "unshare -m --propagation private sh -c \"" + inner + "\"";
}

// The same with `folder` covered by a read-only tmpfs: every write fails with EROFS.
inline std::string on_read_only(const std::string& folder, const std::string& command,
                                const std::string& setup = "true") {
  const std::string inner = "mount -t tmpfs tmpfs '" + folder + "' && { " + setup +
                            "; } && mount -o remount,ro '" + folder + "' && { " + command + "; }";
  return "unshare -m --propagation private sh -c \"" + inner + "\"";
}

}  // namespace afford::testing
