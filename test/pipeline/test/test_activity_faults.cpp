// The activity stage launched for real (afford launch, namespace /faults, domain 123) and fed by
// this test: malformed CDR on `labels` from a plain Fast DDS writer, updates out of order, labels
// out of range, videos that never end (more than max_videos of them) — each dropped, counted and
// logged while good videos still get their estimates and the node stays Active (`afford
// lifecycle get`); then the container is killed (SIGKILL) and the lifecycle manager's bond
// notices.
#include <afford_msgs/msg/ActivityEstimate.h>
#include <afford_msgs/msg/ActivityEstimatePubSubTypes.h>
#include <afford_msgs/msg/LabelUpdate.h>
#include <afford_msgs/msg/LabelUpdatePubSubTypes.h>

#include <atomic>
#include <mutex>
#include <random>

#include "afford_learning/model/model_file.hpp"
#include "afford_learning/model/model_training.hpp"
#include "afford_test_support/activity_model.hpp"
#include "afford_test_support/synthetic_videos.hpp"
#include "afford_mrf/feature_map.hpp"
#include "afford_runtime/node.hpp"
#include "pipeline_support.hpp"

using namespace afford;
using namespace afford::pipeline_testing;
using afford_msgs::msg::ActivityEstimate;
using afford_msgs::msg::LabelUpdate;

namespace {
constexpr int kDomain = 123;

// A saved model whose activity classifier was trained on synthetic videos' truth.
struct SyntheticModel {
  dataset::Dataset data = learning::synthetic::make_dataset(20, 13);
  learning::MrfModel model;
  fs::path file = fs::temp_directory_path() / ("afford_faults_model_" + std::to_string(getpid()));
  SyntheticModel() {
    model = test_support::activity_model(data);
    learning::save_model(model, file);
  }
  ~SyntheticModel() { fs::remove(file); }
};

LabelUpdate update(const std::string& id, int k, bool final, int sub = 0, int objects = 1) {
  LabelUpdate u;
  u.video_id(id);
  u.segments_observed(static_cast<uint32_t>(k));
  u.new_segment(static_cast<uint32_t>(k));
  u.is_final(final);
  afford_msgs::msg::SegmentLabels s;
  s.segment().index(static_cast<uint32_t>(k));
  s.sub_activity(static_cast<uint8_t>(sub));
  for (int o = 0; o < objects; ++o) {
    afford_msgs::msg::ObjectAffordance a;
    a.affordance(2);
    s.objects().push_back(a);
  }
  u.segments().push_back(s);
  return u;
}
}  // namespace

TEST(ActivityFaults, BadInputIsDroppedLoggedAndTheStageStaysActiveUntilKilled) {
  SyntheticModel model;
  const std::string file = std::string(AFFORD_PIPELINE_LAUNCH_DIR) + "/activity_stage.yaml";
  LaunchRun launch(file, {"model:=" + model.file.string(), "namespace:=/faults"}, kDomain);

  runtime::Context::Options co;
  co.domain_id = kDomain;
  auto ctx = runtime::Context::create(co);
  auto node = std::make_shared<runtime::Node>(ctx, "faults_observer");
  auto labels = node->create_publisher<LabelUpdate>("/faults/labels", runtime::QoS(100));
  std::mutex m;
  std::vector<ActivityEstimate> got;
  runtime::SubscriptionOptions so;
  so.on_listener_thread = true;
  auto sub = node->create_subscription<ActivityEstimate>(
      "/faults/activity", runtime::QoS(100),
      std::function<void(const ActivityEstimate&)>([&](const ActivityEstimate& e) {
        std::lock_guard<std::mutex> lock(m);
        got.push_back(e);
      }), so);
  auto count = [&] {
    std::lock_guard<std::mutex> lock(m);
    return got.size();
  };
  ASSERT_TRUE(wait_until([&] { return lifecycle_state("/faults/activity", kDomain) == "active [3]"; }, 60s))
      << launch.output();
  ASSERT_TRUE(wait_until([&] { return labels->subscription_count() > 0 && sub->publisher_count() > 0; }, 20s));

  // Malformed CDR from a plain Fast DDS writer claiming the LabelUpdate type.
  RawParticipant raw(kDomain);
  auto* writer = raw.writer("rt/faults/labels", fdds::TypeSupport(new RawBytesType()),
                            "afford_msgs::msg::dds_::LabelUpdate_");
  ASSERT_TRUE(wait_until([&] { return writer_matched(writer); }, 20s));
  Bytes truncated{0x00, 0x01, 0x00, 0x00, 0x40, 0x00, 0x00, 0x00, 'x'};  // a 64-byte header string, 1 byte sent
  std::mt19937 rng(9);
  Bytes garbage(300);
  for (auto& b : garbage) b = static_cast<uint8_t>(rng());
  garbage[0] = 0x00; garbage[1] = 0x01; garbage[2] = garbage[3] = 0;
  garbage[4] = 0xff; garbage[7] = 0x7f;
  ASSERT_TRUE(writer->write(&truncated));
  ASSERT_TRUE(writer->write(&garbage));

  // Out of order, out of range, wrong object count; then videos that never end.
  labels->publish(update("bad_order", 3, false));
  labels->publish(update("bad_label", 1, false, 77));
  for (int v = 0; v < 6; ++v) labels->publish(update("endless_" + std::to_string(v), 1, false));
  // A good video, with a wrong object count on the way; it goes on and ends.
  labels->publish(update("good", 1, false));
  labels->publish(update("good", 2, false, 0, 2));  // 2 objects after 1
  labels->publish(update("good", 2, false, 1));
  labels->publish(update("good", 3, true, 6));
  ASSERT_TRUE(wait_until([&] {
    std::lock_guard<std::mutex> lock(m);
    return !got.empty() && got.back().video_id() == "good" && got.back().is_final();
  }, 20s)) << count() << " estimates\n" << launch.output();
  EXPECT_EQ(count(), 3u + 6u) << "good: 3 estimates, each endless video 1";
  EXPECT_EQ(lifecycle_state("/faults/activity", kDomain), "active [3]");

  const std::string out = launch.output();
  EXPECT_NE(out.find("dropped a malformed sample"), std::string::npos) << out;
  EXPECT_NE(out.find("dropped labels of video 'bad_order'"), std::string::npos) << out;
  EXPECT_NE(out.find("dropped labels of video 'bad_label'"), std::string::npos) << out;
  EXPECT_NE(out.find("2 objects, the video has 1"), std::string::npos) << out;
  EXPECT_NE(out.find("3 dropped so far"), std::string::npos) << out;
  EXPECT_NE(out.find("forgetting video 'endless_"), std::string::npos) << out;
  EXPECT_NE(out.find("never ended"), std::string::npos) << out;

  // A killed container: the manager's bond notices (nav2's message).
  const pid_t container = launch.child_pid("stage_container");
  ASSERT_GT(container, 0) << out;
  ASSERT_EQ(kill(container, SIGKILL), 0);
  EXPECT_TRUE(launch.wait_for_output("SERVER activity IS DOWN", 15s)) << launch.output();
  EXPECT_TRUE(launch.wait_for_output("process stage_container", 5s)) << launch.output();
}
