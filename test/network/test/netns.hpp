// Two "hosts" on one machine for the network tests: network namespaces joined by a veth pair,
// multicast routed on it, and processes run inside them with a /dev/shm per host (processes of one
// host share it, as on a robot; Fast DDS's shared-memory transport cannot carry samples between
// the hosts, so they cross UDP).
// Everything is undone by destructors, also when a test fails half way.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace afford::network_test {

using namespace std::chrono_literals;

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs a shell command, returns its exit status; `output` gets stdout and stderr together.
inline int shell(const std::string& command, std::string* output = nullptr) {
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return -1;
  std::string out;
  char buf[512];
  while (size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = pclose(p);
  if (output) *output = out;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The `ip` tool, or "" when there is none.
inline std::string ip_tool() {
  for (const char* p : {"/usr/sbin/ip", "/sbin/ip", "/usr/bin/ip", "/bin/ip"}) {
    if (access(p, X_OK) == 0) return p;
  }
  return "";
}

// Two namespaces `a` and `b`, veth ends `a_if` (address a_ip/24) and `b_if` (b_ip/24), loopback
// up in both, 224.0.0.0/4 routed onto the veth, and a folder per namespace that its processes see
// as /dev/shm (shm_dir()). A file lock serialises users of the same names
// (ctest may run two such tests at once). ok() false: skip_reason() says why (not root, no `ip`,
// namespaces not allowed here).
class NamespacePair {
 public:
  struct Names {
    std::string a, b, a_if, b_if, a_ip, b_ip;
  };

  explicit NamespacePair(Names n) : n_(std::move(n)) {
    if (geteuid() != 0) {
      skip_ = "creating network namespaces needs root (this test runs as root in CI)";
      return;
    }
    ip_ = ip_tool();
    if (ip_.empty()) {
      skip_ = "no `ip` tool (iproute2) to create network namespaces";
      return;
    }
    lock_fd_ = open(("/tmp/" + n_.a + "_" + n_.b + ".lock").c_str(), O_RDWR | O_CREAT, 0644);
    const auto until = std::chrono::steady_clock::now() + 120s;
    while (lock_fd_ >= 0 && flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
      if (std::chrono::steady_clock::now() > until) {
        throw std::runtime_error("namespaces " + n_.a + "/" + n_.b + " stayed in use for 120 s");
      }
      std::this_thread::sleep_for(200ms);
    }
    remove_namespaces();  // leftovers of a run that was killed before its destructor ran
    std::string out;
    if (run("netns add " + n_.a, &out) != 0) {
      skip_ = "cannot create a network namespace here (`ip netns add` said: " + out + ")";
      return;
    }
    created_ = true;
    for (const auto& ns : {n_.a, n_.b}) std::filesystem::create_directories(shm_dir(ns));
    const std::vector<std::string> steps = {
        "netns add " + n_.b,
        // Made inside the namespaces: the veth never appears on this machine's own network.
        "link add " + n_.a_if + " netns " + n_.a + " type veth peer name " + n_.b_if + " netns " + n_.b,
        "-n " + n_.a + " addr add " + n_.a_ip + "/24 dev " + n_.a_if,
        "-n " + n_.b + " addr add " + n_.b_ip + "/24 dev " + n_.b_if,
        "-n " + n_.a + " link set lo up",
        "-n " + n_.b + " link set lo up",
        "-n " + n_.a + " link set " + n_.a_if + " up",
        "-n " + n_.b + " link set " + n_.b_if + " up",
        "-n " + n_.a + " route add 224.0.0.0/4 dev " + n_.a_if,
        "-n " + n_.b + " route add 224.0.0.0/4 dev " + n_.b_if,
    };
    for (const auto& s : steps) {
      if (run(s, &out) != 0) {
        // No destructor runs for a half-made object: undo here.
        remove_namespaces();
        if (lock_fd_ >= 0) close(lock_fd_);
        throw std::runtime_error("ip " + s + " failed: " + out);
      }
    }
  }
  ~NamespacePair() {
    if (created_) remove_namespaces();
    if (lock_fd_ >= 0) close(lock_fd_);  // releases the lock
  }
  NamespacePair(const NamespacePair&) = delete;
  NamespacePair& operator=(const NamespacePair&) = delete;

  bool ok() const { return skip_.empty(); }
  const std::string& skip_reason() const { return skip_; }
  const Names& names() const { return n_; }
  const std::string& ip() const { return ip_; }
  static std::string shm_dir(const std::string& ns) { return "/tmp/" + ns + "_dev_shm"; }

 private:
  int run(const std::string& args, std::string* out) { return shell(ip_ + " " + args, out); }
  // Kills whatever still runs inside (a namespace lives on while a process is in it), then
  // deletes both; deleting a namespace deletes its veth end, and with it the pair.
  void remove_namespaces() {
    for (const auto& ns : {n_.a, n_.b}) {
      std::string pids;
      if (run("netns pids " + ns, &pids) == 0) {
        std::stringstream ss(pids);
        for (pid_t pid; ss >> pid;) kill(pid, SIGKILL);
      }
      run("netns del " + ns, nullptr);
      std::error_code ec;
      std::filesystem::remove_all(shm_dir(ns), ec);
    }
  }

  Names n_;
  std::string ip_;
  std::string skip_;
  bool created_ = false;
  int lock_fd_ = -1;
};

// A command run in namespace `ns` (`ip netns exec`, which gives it a mount namespace of its own,
// where NamespacePair::shm_dir(ns) is bound onto /dev/shm), in its own process group, with `env` added (an empty
// value unsets) and `cwd` as its working folder. stdout and stderr go to files read by out() and
// err(). The destructor stops it: SIGINT to the command, then SIGKILL to its whole group.
class NamespacedProcess {
 public:
  NamespacedProcess(const std::string& ip, const std::string& ns, const std::vector<std::string>& argv,
                    const std::map<std::string, std::string>& env, const std::string& cwd) {
    static int serial = 0;
    const std::string base = (std::filesystem::temp_directory_path() /
                              ("afford_netns_" + std::to_string(getpid()) + "_" + std::to_string(++serial)))
                                 .string();
    out_path_ = base + ".out";
    err_path_ = base + ".err";
    for (const auto& a : argv) description_ += (description_.empty() ? "" : " ") + a;
    description_ = "[" + ns + "] " + description_;
    pid_ = fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      setpgid(0, 0);
      // Should the test itself be killed, the command is told to stop (a launcher then stops
      // its children); the next run's NamespacePair removes whatever is left.
      prctl(PR_SET_PDEATHSIG, SIGTERM);
      const int out = open(out_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err = open(err_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(out, STDOUT_FILENO);
      dup2(err, STDERR_FILENO);
      if (chdir(cwd.c_str()) != 0) _exit(126);
      for (const auto& [k, v] : env) {
        if (v.empty()) unsetenv(k.c_str()); else setenv(k.c_str(), v.c_str(), 1);
      }
      std::vector<std::string> args = {ip, "netns", "exec", ns, "sh", "-c",
                                       "mount --bind \"$0\" /dev/shm && exec \"$@\"",
                                       NamespacePair::shm_dir(ns)};
      args.insert(args.end(), argv.begin(), argv.end());
      std::vector<char*> cargs;
      for (auto& a : args) cargs.push_back(a.data());
      cargs.push_back(nullptr);
      execv(ip.c_str(), cargs.data());
      _exit(127);
    }
    setpgid(pid_, pid_);  // also here, so that it holds before the child gets to it
  }
  ~NamespacedProcess() {
    stop();
    std::remove(out_path_.c_str());
    std::remove(err_path_.c_str());
  }
  NamespacedProcess(const NamespacedProcess&) = delete;
  NamespacedProcess& operator=(const NamespacedProcess&) = delete;

  // Waits up to `timeout` for the command to end; its exit status, or -1 if it still runs.
  int wait(std::chrono::milliseconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (!exited_) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        exited_ = true;
        exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        break;
      }
      if (std::chrono::steady_clock::now() > until) return -1;
      std::this_thread::sleep_for(20ms);
    }
    return exit_code_;
  }
  // SIGINT, up to 15 s to end (a launcher stops its children in that time), then SIGKILL to
  // everything left in the process group. Returns the exit status.
  int stop() {
    if (!exited_) {
      kill(pid_, SIGINT);
      if (wait(15s) < 0) {
        kill(-pid_, SIGKILL);
        wait(5s);
      }
    }
    kill(-pid_, SIGKILL);  // children that outlived their parent
    return exit_code_;
  }
  std::string out() const { return slurp(out_path_); }
  std::string err() const { return slurp(err_path_); }
  // What ran and what it said, for failure messages.
  std::string report() const {
    return description_ + " (exit " + (exited_ ? std::to_string(exit_code_) : std::string("-: running")) +
           ")\n--- stdout:\n" + out() + "--- stderr:\n" + err();
  }

 private:
  pid_t pid_ = -1;
  bool exited_ = false;
  int exit_code_ = -1;
  std::string out_path_, err_path_, description_;
};

}  // namespace afford::network_test
