// Two robots running the assistive pipeline together: `afford launch bringup/assist.yaml` on a
// few real CAD-120 videos of subject 1 (a small fold-1 model, subject 1 held out) runs in
// namespace afford_n1 with its own summary (`afford assist report`, on that host); a second
// `afford assist report` on afford_n2 subscribes `activity`, `assist` (and `labels`, `features`,
// `stream_end`) over UDP, both with FASTRTPS_DEFAULT_PROFILES_FILE=config/fastdds_network.xml and
// a /dev/shm of their own. Every video's row (true and estimated activity, final or not, the task
// planned and why, causal and final labeling accuracy) must reach the other host and equal the
// row of the pipeline's own host. Skips with a message without root/`ip` or without the data.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/file.h>

#include <map>

#include "afford_test_support/cad120.hpp"
#include "netns.hpp"

using namespace afford::network_test;
namespace fs = std::filesystem;

namespace {

const NamespacePair::Names kHosts{"afford_n1", "afford_n2", "afford_v1", "afford_v2", "10.213.77.1",
                                  "10.213.77.2"};
constexpr int kDomain = 220;
constexpr const char* kNamespace = "/robot1";
const std::vector<std::string> kVideos = {"0510175829", "0510181236", "0510175855"};

std::map<std::string, std::string> network_environment() {
  return {{"ROS_DOMAIN_ID", std::to_string(kDomain)},
          {"FASTRTPS_DEFAULT_PROFILES_FILE", "config/fastdds_network.xml"},
          {"ROS_LOCALHOST_ONLY", ""},
          {"ROS_AUTOMATIC_DISCOVERY_RANGE", ""},
          {"ROS_STATIC_PEERS", ""},
          {"SKIP_DEFAULT_XML_FILE", ""}};
}

// A small fold-1 model, trained once per build folder (a lock keeps two test processes from
// training it at once): 40 SSVM iterations, enough for labels and activities that vary.
fs::path small_model(std::string* why_not) {
  const fs::path model = fs::path(AFFORD_TEST_MODEL_DIR) / "two_hosts_fold1.model";
  const int fd = open((model.string() + ".lock").c_str(), O_CREAT | O_RDWR, 0644);
  flock(fd, LOCK_EX);
  if (!fs::exists(model)) {
    std::string out;
    const std::string features = fs::absolute(afford::testing::cad120_path("features/groundtruth")).string();
    const int rc = shell(std::string(AFFORD_BIN) + " train '" + features +
                             "' --fold 1 --activity-training cvfold --max-iterations 40 -q -o '" + model.string() +
                             ".part'",
                         &out);
    if (rc == 0) fs::rename(model.string() + ".part", model);
    else *why_not = "afford train failed (" + std::to_string(rc) + "):\n" + out;
  }
  flock(fd, LOCK_UN);
  close(fd);
  return model;
}

// The summary's row of each video: the line that starts with its id.
std::map<std::string, std::string> rows_of(const std::string& summary) {
  std::map<std::string, std::string> rows;
  std::istringstream lines(summary);
  for (std::string line; std::getline(lines, line);) {
    for (const auto& v : kVideos) {
      const size_t at = line.find(v + " ");
      if (at != std::string::npos && line.find_first_not_of(' ') == at) rows[v] = line.substr(at);
    }
  }
  return rows;
}

class TwoRobots : public ::testing::Test {
 protected:
  void TearDown() override {
    processes_.clear();  // stop every process before the namespaces go
    hosts_.reset();
  }
  NamespacedProcess& start(const std::string& ns, const std::vector<std::string>& argv) {
    processes_.push_back(
        std::make_unique<NamespacedProcess>(hosts_->ip(), ns, argv, network_environment(), AFFORD_REPO_ROOT));
    return *processes_.back();
  }
  std::unique_ptr<NamespacePair> hosts_;
  std::vector<std::unique_ptr<NamespacedProcess>> processes_;
};

}  // namespace

TEST_F(TwoRobots, ThePipelinesActivitiesAndTasksReachTheOtherHostAsTheyAreOnItsOwn) {
  AFFORD_REQUIRE_CAD120(mat, "features/groundtruth/CAD120.mat");
  hosts_ = std::make_unique<NamespacePair>(kHosts);
  if (!hosts_->ok()) GTEST_SKIP() << hosts_->skip_reason();
  std::string why_not;
  const fs::path model = small_model(&why_not);
  ASSERT_TRUE(why_not.empty()) << why_not;

  std::string videos = "[";
  for (const auto& v : kVideos) videos += (videos.size() > 1 ? ", '" : "'") + v + "'";
  videos += "]";
  // The other robot listens first; the feature source waits for its `features` reader (3 =
  // labeling, the local summary, this one), so it sees every segment from the first.
  auto& remote = start(kHosts.b, {AFFORD_BIN, "assist", "report", "--namespace", kNamespace, "--timeout", "90"});
  auto& launch = start(kHosts.a, {AFFORD_BIN, "launch", "bringup/assist.yaml", "model:=" + model.string(),
                                  "subject:=1", "videos:=" + videos, "namespace:=" + std::string(kNamespace),
                                  "timeout:=90", "features_readers:=3",
                                  "data:=" + fs::absolute(afford::testing::cad120_dir()).string()});
  ASSERT_EQ(launch.wait(120s), 0) << launch.report() << "\n" << remote.report();
  ASSERT_EQ(remote.wait(30s), 0) << remote.report() << "\n" << launch.report();

  const auto here = rows_of(launch.out() + "\n" + launch.err());
  const auto there = rows_of(remote.out());
  for (const auto& v : kVideos) {
    ASSERT_TRUE(here.count(v)) << v << " missing on the pipeline's host\n" << launch.report();
    ASSERT_TRUE(there.count(v)) << v << " missing on the other host\n" << remote.report();
    EXPECT_EQ(there.at(v), here.at(v)) << v;
    // A final estimate (no '*') and a final plan (no "[not final]") on the other host.
    EXPECT_EQ(there.at(v).find('*'), std::string::npos) << there.at(v);
    EXPECT_EQ(there.at(v).find("[not final]"), std::string::npos) << there.at(v);
    EXPECT_EQ(there.at(v).find("(no plan)"), std::string::npos) << there.at(v);
  }
  EXPECT_NE(remote.out().find("videos: 3 (stream ended)"), std::string::npos) << remote.report();
  // The samples crossed by UDP: the pipeline listens beyond loopback, on its veth address.
  const std::string log = launch.err();
  EXPECT_NE(log.find("profile 'afford_participant' from config/fastdds_network.xml"), std::string::npos) << log;
  EXPECT_NE(log.find(kHosts.a_ip), std::string::npos) << log;
}
