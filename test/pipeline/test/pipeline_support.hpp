// What the pipeline tests share: the real `afford` binary and launch files, a cheap model trained
// once per build folder (fold 1: subject 1 held out), a launch run as a child process with its
// output captured, `afford lifecycle get`, and a plain Fast DDS participant (no afford runtime)
// that reads or writes a topic under its ROS 2 DDS names.
#pragma once

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "afford_runtime/raw_bytes_type.hpp"
#include "afford_test_support/cad120.hpp"
#include "afford_test_support/wait_until.hpp"

namespace afford::pipeline_testing {

namespace fs = std::filesystem;
namespace fdds = eprosima::fastdds::dds;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

using afford::testing::wait_until;

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs argv with stdout and stderr to `log`; returns the exit status (-1 when it could not run).
inline int run(const std::vector<std::string>& argv, const fs::path& log) {
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    std::vector<char*> a;
    for (const auto& s : argv) a.push_back(const_cast<char*>(s.c_str()));
    a.push_back(nullptr);
    execv(a[0], a.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// The groundtruth features folder, or "" when the real data is absent.
inline fs::path features_folder() { return afford::testing::cad120_path("features/groundtruth"); }

// A cheap fold-1 model (a minute of training), trained once per build folder and shared by
// every test (a lock file keeps parallel test processes from training it twice).
inline fs::path cheap_model() {
  const fs::path model = fs::path(AFFORD_TEST_MODEL_DIR) / "assist_fold1_cheap.model";
  const fs::path lock = model.string() + ".lock";
  const int fd = open(lock.c_str(), O_CREAT | O_RDWR, 0644);
  flock(fd, LOCK_EX);
  if (!fs::exists(model)) {
    const fs::path log = model.string() + ".train.log";
    const int rc = run({AFFORD_BIN, "train", features_folder().string(), "--fold", "1", "--activity-training",
                        "cvfold", "--max-iterations", "300", "-q", "-o", model.string() + ".part"},
                       log);
    if (rc == 0) fs::rename(model.string() + ".part", model);
    else ADD_FAILURE() << "training the test model failed (" << rc << "):\n" << slurp(log);
  }
  flock(fd, LOCK_UN);
  close(fd);
  return model;
}

// The simulated RGB-D fixture test/interop and test/recorded_streams share (one folder, made by
// whichever test comes first; a lock keeps parallel test processes apart): `afford simulate` of
// two activities x 4 subjects x 2 videos with images in the first 3 frames of each, m1
// segmentation, features with subject 1 held out, and a 30-iteration model of fold 1.
struct SimRgbdFixture {
  fs::path sim, stumps, model;
  std::string why_not;   // why it could not be made; "" when it is there
};

inline SimRgbdFixture sim_rgbd_fixture(const fs::path& dir) {
  SimRgbdFixture p{dir / "sim", dir / "sim_feat", dir / "sim_feat" / "fold1.model", ""};
  fs::create_directories(dir.parent_path());
  const int fd = open((dir.string() + ".lock").c_str(), O_CREAT | O_RDWR, 0644);
  flock(fd, LOCK_EX);
  if (!fs::exists(p.model)) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string afford = AFFORD_BIN;
    const std::vector<std::vector<std::string>> steps = {
        {afford, "simulate", p.sim.string(), "--activities", "cereal,microwaving_food", "--videos-per-pair", "2",
         "--rgbd", "png", "--rgbd-frames", "3", "-q"},
        {afford, "segment", p.sim.string(), "-o", (dir / "sim_seg").string(), "--method", "m1", "--k", "500"},
        {afford, "featurize", p.sim.string(), (dir / "sim_seg").string(), "-o", p.stumps.string(), "--test-subject", "1"},
        {afford, "train", p.stumps.string(), "--fold", "1", "--folds", (p.sim / "folds").string(), "--max-iterations",
         "30", "-q", "-o", p.model.string() + ".part"}};
    for (const auto& s : steps) {
      const fs::path log = dir / "prepare.log";
      if (const int rc = run(s, log); rc != 0) {
        p.why_not = s[1] + " failed (" + std::to_string(rc) + "):\n" + slurp(log);
        break;
      }
    }
    if (p.why_not.empty()) fs::rename(p.model.string() + ".part", p.model);
  }
  flock(fd, LOCK_UN);
  close(fd);
  return p;
}

// A child process (argv[0] a full path) in its own process group, its stdout and stderr to a log
// file named for this test process and `tag`; on stop() or destruction SIGINT and a wait, then
// SIGKILL of the whole group if it has not ended.
class ChildProcess {
 public:
  ChildProcess(std::vector<std::string> argv, const std::string& tag)
      : log_(fs::temp_directory_path() / ("afford_test_" + std::to_string(getpid()) + "_" + tag + ".log")) {
    pid_ = fork();
    if (pid_ == 0) {
      setpgid(0, 0);
      const int fd = open(log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(fd, 1);
      dup2(fd, 2);
      std::vector<char*> a;
      for (auto& s : argv) a.push_back(s.data());
      a.push_back(nullptr);
      execv(a[0], a.data());
      _exit(127);
    }
    setpgid(pid_, pid_);
  }
  ~ChildProcess() {
    stop(20s);
    std::error_code ec;
    fs::remove(log_, ec);
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Waits for the process to end by itself; false on timeout.
  bool wait(std::chrono::milliseconds t) {
    if (exited_) return true;
    return wait_until([&] {
      int st = 0;
      if (waitpid(pid_, &st, WNOHANG) != pid_) return false;
      exited_ = true;
      status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
      return true;
    }, t);
  }
  // SIGINT, then waits up to `t` (SIGKILL of the group after that); the exit status.
  int stop(std::chrono::milliseconds t) {
    if (pid_ <= 0 || exited_) return status_;
    kill(pid_, SIGINT);
    if (!wait(t)) {
      kill(-pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
      exited_ = true;
      status_ = 128 + SIGKILL;
    }
    return status_;
  }
  void interrupt() { kill(pid_, SIGINT); }
  int status() const { return status_; }
  std::string output() const { return slurp(log_); }
  // True once the output contains `text`.
  bool wait_for_output(const std::string& text, std::chrono::milliseconds t) const {
    return wait_until([&] { return output().find(text) != std::string::npos; }, t);
  }

 private:
  fs::path log_;
  pid_t pid_ = -1;
  bool exited_ = false;
  int status_ = -1;
};

// `afford launch FILE args... --domain D` as a ChildProcess.
class LaunchRun : public ChildProcess {
 public:
  LaunchRun(const std::string& file, std::vector<std::string> args, int domain)
      : ChildProcess(argv(file, std::move(args), domain), "launch_" + std::to_string(domain)) {}
  // The pid the launcher reported for `child` ("started <child> [pid N]"), or -1.
  pid_t child_pid(const std::string& child) const {
    const std::string out = output();
    const std::string key = "started " + child + " [pid ";
    const size_t at = out.find(key);
    if (at == std::string::npos) return -1;
    return static_cast<pid_t>(std::stol(out.substr(at + key.size())));
  }

 private:
  static std::vector<std::string> argv(const std::string& file, std::vector<std::string> args, int domain) {
    std::vector<std::string> a{AFFORD_BIN, "launch", file};
    a.insert(a.end(), args.begin(), args.end());
    a.insert(a.end(), {"--domain", std::to_string(domain)});
    return a;
  }
};

// `afford lifecycle get NODE` in `domain`: e.g. "active [3]". A call whose reply did not come
// ("no reply from ... within 10 s": on CI's loaded 2-core machine a new participant's reply reader
// was once not matched by the server in time) is asked again, twice at most: a lost reply says
// nothing about the node's state (a node that is gone gives "Node not found", not this).
inline std::string lifecycle_state(const std::string& node, int domain) {
  const fs::path log = fs::temp_directory_path() / ("afford_pipeline_state_" + std::to_string(getpid()));
  setenv("ROS_DOMAIN_ID", std::to_string(domain).c_str(), 1);
  std::string out;
  for (int attempt = 0; attempt < 3; ++attempt) {
    run({AFFORD_BIN, "lifecycle", "get", node}, log);
    out = slurp(log);
    if (out.find("no reply from") == std::string::npos) break;
  }
  fs::remove(log);
  // The answer is the last line that is not a log line ("[INFO] ... participant ..." goes to
  // stderr, which this log shares).
  std::string state;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) {
    while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) line.pop_back();
    if (!line.empty() && line.front() != '[') state = line;
  }
  return state;
}

// A plain Fast DDS participant (its own, default QoS: UDP and shared memory, as any DDS program).
class RawParticipant {
 public:
  explicit RawParticipant(int domain) {
    participant_ = fdds::DomainParticipantFactory::get_instance()->create_participant(
        domain, fdds::PARTICIPANT_QOS_DEFAULT);
  }
  ~RawParticipant() {
    if (!participant_) return;
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  fdds::DomainParticipant* get() const { return participant_; }
  // A reliable reader of `topic` (the DDS name, e.g. "rt/activity") with the given type support
  // registered under `type_name` (e.g. "afford_msgs::msg::dds_::ActivityEstimate_").
  fdds::DataReader* reader(const std::string& topic, fdds::TypeSupport type, const std::string& type_name) {
    type.register_type(participant_, type_name);
    auto* t = participant_->create_topic(topic, type_name, fdds::TOPIC_QOS_DEFAULT);
    auto* sub = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    fdds::DataReaderQos q = fdds::DATAREADER_QOS_DEFAULT;
    q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    q.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
    return sub->create_datareader(t, q);
  }
  fdds::DataWriter* writer(const std::string& topic, fdds::TypeSupport type, const std::string& type_name) {
    type.register_type(participant_, type_name);
    auto* t = participant_->create_topic(topic, type_name, fdds::TOPIC_QOS_DEFAULT);
    auto* pub = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    fdds::DataWriterQos q = fdds::DATAWRITER_QOS_DEFAULT;
    q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    q.history().depth = 50;
    q.endpoint().history_memory_policy = eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
    return pub->create_datawriter(t, q);
  }

 private:
  fdds::DomainParticipant* participant_ = nullptr;
};

// Malformed CDR for the fault tests: bytes under another type's DDS name.
using afford::runtime::testing::Bytes;
using afford::runtime::testing::RawBytesType;

inline bool writer_matched(fdds::DataWriter* w) {
  fdds::PublicationMatchedStatus st;
  w->get_publication_matched_status(st);
  return st.current_count > 0;
}
inline bool reader_matched(fdds::DataReader* r) {
  fdds::SubscriptionMatchedStatus st;
  r->get_subscription_matched_status(st);
  return st.current_count > 0;
}

}  // namespace afford::pipeline_testing
