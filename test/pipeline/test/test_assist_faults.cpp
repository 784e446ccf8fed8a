// Faults on the features path of the launched stages (labeling -> activity -> planner, afford
// launch, namespace /assist_faults, domain 122), the features published by this test from a real
// CAD-120 video: a malformed SegmentFeatures (bad CDR, from a plain Fast DDS writer), one whose
// block sizes do not fit the model, segments out of order, a video that never ends — each handled
// (dropped, counted, logged) while the stages stay Active (`afford lifecycle get`) and a good
// video sent afterwards still gets its labels, its final activity and its final plan.
#include <afford_msgs/msg/ActivityEstimate.h>
#include <afford_msgs/msg/ActivityEstimatePubSubTypes.h>
#include <afford_msgs/msg/AssistiveTask.h>
#include <afford_msgs/msg/AssistiveTaskPubSubTypes.h>
#include <afford_msgs/msg/SegmentFeatures.h>
#include <afford_msgs/msg/SegmentFeaturesPubSubTypes.h>

#include <mutex>

#include "afford_components/segment_messages.hpp"
#include "afford_dataset/mat_file.hpp"
#include "afford_runtime/node.hpp"
#include "pipeline_support.hpp"

using namespace afford;
using namespace afford::pipeline_testing;
using afford_msgs::msg::SegmentFeatures;

namespace {
constexpr int kDomain = 122;

// Segment k (0-based) of `v` as the feature source sends it, under another video id if given.
SegmentFeatures segment(const dataset::Video& v, const dataset::FeatureLayout& layout, int k,
                        const std::string& id = "") {
  streaming::PlannedSegment p;
  p.index = k;
  p.start_frame = 1 + 10 * k;
  p.end_frame = 10 + 10 * k;
  p.last_in_video = k + 1 == static_cast<int>(v.segments.size());
  afford_components::SegmentContext c;
  c.segmentation = "groundtruth";
  auto m = afford_components::to_message(v, p, layout, c);
  if (!id.empty()) m.segment().video_id(id);
  return m;
}
}  // namespace

TEST(AssistFaults, BadFeaturesAreHandledTheStagesStayActiveAndAGoodVideoStillGetsItsPlan) {
  AFFORD_REQUIRE_CAD120(mat, "features/groundtruth/CAD120.mat");
  const fs::path model = cheap_model();
  const auto data = dataset::read_features(mat);
  const dataset::Video* v = data.find("0510175829");  // subject 1: held out by the fold-1 model
  ASSERT_NE(v, nullptr);
  ASSERT_GE(v->segments.size(), 3u);

  LaunchRun launch(std::string(AFFORD_PIPELINE_LAUNCH_DIR) + "/assist_stages.yaml",
                   {"model:=" + model.string(), "namespace:=/assist_faults"}, kDomain);
  runtime::Context::Options co;
  co.domain_id = kDomain;
  auto ctx = runtime::Context::create(co);
  auto node = std::make_shared<runtime::Node>(ctx, "faults_observer");
  auto features = node->create_publisher<SegmentFeatures>("/assist_faults/features", runtime::QoS().keep_all());
  std::mutex m;
  std::vector<afford_msgs::msg::ActivityEstimate> estimates;
  std::vector<afford_msgs::msg::AssistiveTask> tasks;
  runtime::SubscriptionOptions so;
  so.on_listener_thread = true;
  auto est_sub = node->create_subscription<afford_msgs::msg::ActivityEstimate>(
      "/assist_faults/activity", runtime::QoS(1000),
      [&](const auto& e) {
        std::lock_guard<std::mutex> lock(m);
        estimates.push_back(e);
      }, so);
  auto task_sub = node->create_subscription<afford_msgs::msg::AssistiveTask>(
      "/assist_faults/assist", runtime::QoS(1000),
      [&](const auto& t) {
        std::lock_guard<std::mutex> lock(m);
        tasks.push_back(t);
      }, so);
  const std::vector<std::string> stages = {"/assist_faults/labeling", "/assist_faults/activity",
                                           "/assist_faults/planner"};
  auto all_active = [&] {
    for (const auto& s : stages)
      if (lifecycle_state(s, kDomain) != "active [3]") return false;
    return true;
  };
  ASSERT_TRUE(wait_until(all_active, 90s)) << launch.output();
  ASSERT_TRUE(wait_until([&] {
    return features->subscription_count() > 0 && est_sub->publisher_count() > 0 && task_sub->publisher_count() > 0;
  }, 20s));

  // 1. Malformed CDR claiming the SegmentFeatures type, from a plain Fast DDS writer.
  RawParticipant raw(kDomain);
  auto* writer = raw.writer("rt/assist_faults/features", fdds::TypeSupport(new RawBytesType()),
                            "afford_msgs::msg::dds_::SegmentFeatures_");
  ASSERT_TRUE(wait_until([&] { return writer_matched(writer); }, 20s));
  Bytes bad{0x00, 0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xff, 0xff, 0xff, 0x7f, 'x'};
  ASSERT_TRUE(writer->write(&bad));
  // 2. Wrong sizes: block sizes that are not the model's layout.
  auto wrong = segment(*v, data.layout, 0, "wrong_size");
  wrong.object_node_bits(wrong.object_node_bits() + 7);
  features->publish(wrong);
  // 3. Out of order: segment 3 of a video whose segment 1 was the last seen.
  features->publish(segment(*v, data.layout, 0, "out_of_order"));
  features->publish(segment(*v, data.layout, 2, "out_of_order"));
  // 4. A video that never ends: its first two segments only.
  features->publish(segment(*v, data.layout, 0, "never_ends"));
  features->publish(segment(*v, data.layout, 1, "never_ends"));
  // Then the real video, whole.
  for (int k = 0; k < static_cast<int>(v->segments.size()); ++k) features->publish(segment(*v, data.layout, k));

  auto has_final = [&](const auto& list) {
    std::lock_guard<std::mutex> lock(m);
    for (const auto& x : list)
      if (x.video_id() == v->id && x.is_final()) return true;
    return false;
  };
  EXPECT_TRUE(wait_until([&] { return has_final(estimates); }, 60s)) << launch.output();
  EXPECT_TRUE(wait_until([&] { return has_final(tasks); }, 20s)) << launch.output();
  // The never-ending video times out in the labeling stage (video_timeout 3 s).
  std::this_thread::sleep_for(4s);
  EXPECT_TRUE(all_active()) << launch.output();
  const std::string out = launch.output();
  EXPECT_NE(out.find("dropped a malformed sample"), std::string::npos) << out;
  EXPECT_NE(out.find("wrong_size"), std::string::npos) << out;
  EXPECT_NE(out.find("out_of_order"), std::string::npos) << out;
  EXPECT_NE(out.find("never_ends"), std::string::npos) << out;
  {
    std::lock_guard<std::mutex> lock(m);
    for (const auto& e : estimates) EXPECT_NE(e.video_id(), "wrong_size");
  }
}
