// The launcher with `on_exit: shutdown`: the process's exit ends supervise(), exit_code() is its
// status (exit code, or 128 + signal), and every other process is stopped; without it, a process
// that exits leaves the launch running.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <future>
#include <thread>

#include "afford_launch/launcher.hpp"
#include "afford_test_support/wait_until.hpp"

using namespace std::chrono_literals;
using afford::launch::LaunchDescription;
using afford::launch::Launcher;
using afford::launch::ProcessSpec;
using afford::testing::scaled;

namespace {
ProcessSpec process(std::string name, std::vector<std::string> cmd, bool shutdown) {
  ProcessSpec p;
  p.name = std::move(name);
  p.cmd = std::move(cmd);
  p.shutdown_on_exit = shutdown;
  return p;
}
// Runs supervise() on a thread; the future is ready once it returns.
std::future<void> supervise(Launcher& l) {
  return std::async(std::launch::async, [&l] { l.supervise(); });
}
}  // namespace

TEST(OnExit, ShutdownProcessEndsTheLaunchWithItsStatusAndStopsTheRest) {
  LaunchDescription d;
  d.processes.push_back(process("bystander", {"sleep", "60"}, false));
  d.processes.push_back(process("report", {"sh", "-c", "sleep 0.3; exit 3"}, true));
  Launcher l(d, [](const std::string&) {});
  l.start();
  const pid_t bystander = l.children().at(0).pid;
  ASSERT_GT(bystander, 0);
  auto done = supervise(l);
  ASSERT_EQ(done.wait_for(scaled(20s)), std::future_status::ready) << "supervise() did not return";
  EXPECT_EQ(l.exit_code(), 3);
  l.stop(2000ms);
  EXPECT_NE(kill(bystander, 0), 0) << "the other process is still running";
}

TEST(OnExit, KilledShutdownProcessGives128PlusSignal) {
  LaunchDescription d;
  d.processes.push_back(process("victim", {"sleep", "60"}, true));
  Launcher l(d, [](const std::string&) {});
  l.start();
  const pid_t victim = l.children().at(0).pid;  // before supervise() runs (it updates children())
  ASSERT_GT(victim, 0);
  auto done = supervise(l);
  std::this_thread::sleep_for(200ms);
  kill(victim, SIGKILL);
  ASSERT_EQ(done.wait_for(scaled(20s)), std::future_status::ready);
  EXPECT_EQ(l.exit_code(), 128 + SIGKILL);
  l.stop(2000ms);
}

TEST(OnExit, WithoutItAnExitingProcessLeavesTheLaunchRunning) {
  LaunchDescription d;
  d.processes.push_back(process("short", {"true"}, false));
  Launcher l(d, [](const std::string&) {});
  l.start();
  auto done = supervise(l);
  EXPECT_EQ(done.wait_for(scaled(1500ms)), std::future_status::timeout);
  l.request_stop();
  ASSERT_EQ(done.wait_for(scaled(5s)), std::future_status::ready);
  EXPECT_EQ(l.exit_code(), 0);
  l.stop(2000ms);
}
