// `afford bag play` and `afford bag record --snapshot-mode` driven through rosbag2's services
// from the command line, as a ROS 2 user drives `ros2 bag` with `ros2 service call`: every
// process is the `afford` binary (domain 214).
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <afford_bag/bag_reader.hpp>
#include <afford_bag/bag_writer.hpp>
#include <afford_test_support/mounts.hpp>
#include <afford_test_support/run_command.hpp>
#include <afford_test_support/temp_dir.hpp>
#include <afford_test_support/wait_until.hpp>

#include <chrono>
#include <filesystem>
#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace std::chrono_literals;
constexpr const char* kDomain = "214";

std::string env() { return std::string("ROS_DOMAIN_ID=") + kDomain + " AFFORD_IDL_PATH=" + AFFORD_INTERFACES_DIR + " "; }

afford::testing::CommandResult afford_cmd(const std::string& args) {
  return afford::testing::run_command(env() + AFFORD_BIN + " " + args);
}

std::string call(const std::string& service, const std::string& type, const std::string& yaml = "") {
  const auto r = afford_cmd("service call " + service + " " + type + (yaml.empty() ? "" : " '" + yaml + "'") + " --timeout 10");
  EXPECT_EQ(r.code, 0) << r.out;
  return r.out;
}

// `afford <args>` in the background, its output into `log`.
pid_t spawn(const std::vector<std::string>& args, const std::filesystem::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    setenv("ROS_DOMAIN_ID", kDomain, 1);
    setenv("AFFORD_IDL_PATH", AFFORD_INTERFACES_DIR, 1);
    if (!freopen(log.c_str(), "w", stdout) || !freopen(log.c_str(), "a", stderr)) _exit(126);
    std::vector<char*> argv{const_cast<char*>(AFFORD_BIN)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(AFFORD_BIN, argv.data());
    _exit(127);
  }
  return pid;
}

// The exit status, or -1 when it did not end within `timeout` (then it is killed).
int wait_exit(pid_t pid, std::chrono::seconds timeout) {
  int status = 0;
  const bool ended = afford::testing::wait_until([&] { return waitpid(pid, &status, WNOHANG) == pid; }, timeout);
  if (!ended) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::uint8_t> string_cdr(const std::string& s) {
  std::vector<std::uint8_t> d(8 + s.size() + 1, 0);  // encapsulation, length, text, NUL
  d[1] = 1;
  d[4] = static_cast<std::uint8_t>(s.size() + 1);
  std::copy(s.begin(), s.end(), d.begin() + 8);
  return d;
}

}  // namespace

TEST(BagVerbs, PlayIsControlledByRosbag2PlayerServices) {
  afford::testing::TempDir tmp;
  const std::string topic = "/bag_verbs_play_" + std::to_string(getpid());
  {
    afford::bag::BagWriter writer(tmp.path / "bag", afford::bag::StorageOptions{});
    writer.create_topic({topic, "std_msgs/msg/String", "cdr", "", ""});
    for (int i = 0; i < 3; ++i) {
      afford::bag::BagMessage m;
      m.topic = topic;
      m.recv_timestamp = m.send_timestamp = (i + 1) * 1'000'000'000LL;
      m.data = string_cdr("m" + std::to_string(i));
      writer.write(m);
    }
  }
  const auto log = tmp.path / "play.log";
  const pid_t player = spawn({"bag", "play", (tmp.path / "bag").string(), "--start-paused"}, log);
  const std::string p = "/rosbag2_player/";
  EXPECT_NE(call(p + "is_paused", "rosbag2_interfaces/srv/IsPaused").find("paused: true"), std::string::npos);
  EXPECT_NE(call(p + "play_next", "rosbag2_interfaces/srv/PlayNext").find("success: true"), std::string::npos);
  EXPECT_NE(call(p + "set_rate", "rosbag2_interfaces/srv/SetRate", "{rate: 0}").find("success: false"), std::string::npos);
  EXPECT_NE(call(p + "set_rate", "rosbag2_interfaces/srv/SetRate", "{rate: 20}").find("success: true"), std::string::npos);
  const std::string rate = call(p + "get_rate", "rosbag2_interfaces/srv/GetRate");
  EXPECT_NE(rate.find("rate: 20.0\n"), std::string::npos) << rate;  // as ros2 service call prints it
  call(p + "resume", "rosbag2_interfaces/srv/Resume");
  EXPECT_EQ(wait_exit(player, 20s), 0) << read(log);
  EXPECT_NE(read(log).find("played 3 messages"), std::string::npos) << read(log);
}

TEST(BagVerbs, SnapshotServiceWritesTheRecorderCache) {
  afford::testing::TempDir tmp;
  const std::string topic = "/bag_verbs_snapshot_" + std::to_string(getpid());
  const auto bag = tmp.path / "snapshot";
  const auto log = tmp.path / "record.log";
  const pid_t recorder = spawn({"bag", "record", topic, "-o", bag.string(), "--snapshot-mode", "--max-cache-duration", "30",
                                "--polling-interval", "50"}, log);
  // The recorder subscribes once the publisher shows up; `topic pub` waits for a subscriber.
  const auto pub = afford_cmd("topic pub " + topic + " std_msgs/msg/String '{data: cached}' -t 40 -r 20");
  EXPECT_EQ(pub.code, 0) << pub.out;
  std::this_thread::sleep_for(500ms);
  EXPECT_NE(call("/rosbag2_recorder/snapshot", "rosbag2_interfaces/srv/Snapshot").find("success: true"), std::string::npos);
  kill(recorder, SIGINT);
  EXPECT_EQ(wait_exit(recorder, 20s), 0) << read(log);
  afford::bag::BagReader reader(bag);
  afford::bag::BagMessage m;
  int n = 0;
  const auto cached = string_cdr("cached");
  while (reader.read_next(m)) {
    // The stored CDR may carry padding up to a multiple of 4 after the string.
    ASSERT_GE(m.data.size(), cached.size());
    EXPECT_TRUE(std::equal(cached.begin(), cached.end(), m.data.begin()));
    ++n;
  }
  EXPECT_GE(n, 1) << read(log);
  EXPECT_LE(n, 40);
  EXPECT_NE(read(log).find("recorded " + std::to_string(n) + " messages"), std::string::npos) << read(log);
}

// `afford bag record` onto a full disk (a 256 KiB tmpfs in a private mount namespace; domain
// 83): 50 kB messages fill it within a second; the recorder stops by itself with status 1 and
// an error naming the bag file and "No space left on device"; what a reader then sees:
// `afford bag info` either reads the bag or refuses it with a clear message (never a crash),
// and no temporary metadata file is left as if it were the bag's; once there is room again,
// `afford bag reindex` rebuilds metadata.yaml from the messages that reached the disk.
TEST(BagVerbs, RecordingOntoAFullDiskFailsClearlyAndLeavesABagInfoReadsOrRefuses) {
  const auto why = afford::testing::why_no_private_mounts();
  if (!why.empty()) GTEST_SKIP() << why;
  afford::testing::TempDir tmp;
  const std::string topic = "/bag_full_disk_" + std::to_string(getpid());
  const std::string bag = (tmp.path / "bag").string();
  const std::string dom = "ROS_DOMAIN_ID=83 AFFORD_IDL_PATH=" + std::string(AFFORD_INTERFACES_DIR) + " ";
  const std::string a = std::string(AFFORD_BIN);
  // `timeout`: a recorder that does not stop by itself fails the test (status 124) instead of hanging it.
  // A 64 KiB filler shares the disk with the bag; freed after the recording, it leaves room for
  // `afford bag reindex` to rebuild metadata.yaml from what reached the disk.
  const std::string filler = (tmp.path / "filler").string();
  const std::string inside = "head -c 65536 /dev/zero > " + filler + "; " + dom + "timeout -s INT 30 " + a +
                             " bag record " + topic + " -o " + bag + " --polling-interval 50; echo record status \\$?; " +
                             dom + a + " bag info " + bag + "; echo info status \\$?; ls -a " + bag + "; rm " + filler +
                             "; " + a + " bag reindex " + bag + "; echo reindex status \\$?; " + a + " bag info " + bag +
                             "; echo reindexed info status \\$?";
  afford::testing::CommandResult recorded;
  std::thread recorder([&] { recorded = afford::testing::run_command(afford::testing::on_full_disk(tmp.path.string(), 256, inside)); });
  // Until the recorder ends (it stops by itself when the disk is full): `topic pub` waits for it.
  const auto pub = afford::testing::run_command(dom + a + " topic pub " + topic + " std_msgs/msg/String '{data: " +
                                                std::string(50000, 'x') + "}' -t 30 -r 20 2>&1 | tail -3");
  recorder.join();
  const std::string& out = recorded.out;
  EXPECT_NE(out.find("record status 1"), std::string::npos) << out << "\npublisher: " << pub.out;
  EXPECT_NE(out.find("No space left on device"), std::string::npos) << out;
  EXPECT_NE(out.find(bag), std::string::npos) << out;
  // bag info: read (status 0, the topic listed) or refused with a message naming the bag.
  const bool read = out.find("info status 0") != std::string::npos && out.find(topic) != std::string::npos;
  const bool refused = out.find("info status 1") != std::string::npos;
  EXPECT_TRUE(read || refused) << out;
  EXPECT_EQ(out.find(".tmp."), std::string::npos) << "a temporary file was left in the bag:\n" << out;
  // With room again, reindex recovers what reached the disk: a bag info reads.
  EXPECT_NE(out.find("reindex status 0"), std::string::npos) << out;
  EXPECT_NE(out.find("reindexed info status 0"), std::string::npos) << out;
  std::printf("[ what a reader sees ]\n%s\n", out.c_str());
}
