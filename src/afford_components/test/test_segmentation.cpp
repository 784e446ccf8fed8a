// Segmentation through real DDS (domains 152-154): simulated recordings played by RecordingSource
// as fast as taken, segmented online, give exactly the segments `afford segment`
// (segment_recordings) writes for the same recordings, for the graph method and uniform; bad
// frames (NaN joints, frame 0, repeats, out of order, after the end) are dropped and counted,
// a video_end that overtakes its frames still ends the video at its last frame, a video that never
// ends is finished after the look-ahead, and the component stays Active.
#include <afford_msgs/msg/SkeletonPubSubTypes.h>
#include <afford_msgs/msg/TemporalSegmentPubSubTypes.h>
#include <std_msgs/msg/BoolPubSubTypes.h>

#include <cmath>
#include <map>

#include "afford_components/recording_messages.hpp"
#include "afford_components/recording_source.hpp"
#include "afford_components/segmentation.hpp"
#include "afford_raw/recording_folders.hpp"
#include "afford_raw/segmentation_files.hpp"
#include "afford_segmentation/segment_recordings.hpp"
#include "rgbd_harness.hpp"

using namespace afford;
using namespace rgbd_test;

namespace {

struct Case {
  std::string name;
  int domain;
  runtime::ParameterOverrides params;
  segmentation::SegmentOptions offline;
  std::string expected_name;
};

void streamed_equals_offline(const Case& c) {
  const auto folder = simulate("segmentation_" + c.name, {0, 1, 2});
  const auto out = folder / "offline";
  segmentation::segment_recordings(folder, out, c.offline);
  std::map<std::string, std::vector<std::vector<int>>> sampled, raw;
  for (const auto& v : raw::read_segmentation(out / "Segmentation_sampled.txt")) sampled[v.id] = v.segments;
  for (const auto& v : raw::read_segmentation(out / "Segmentation.txt")) raw[v.id] = v.segments;
  ASSERT_EQ(sampled.size(), 3u);

  Bench b(c.domain);
  auto source = b.add<afford_components::RecordingSource>({{"recordings_folder", folder.string()}, {"rate", 0.0}});
  auto segmenter = b.add<afford_components::Segmentation>(c.params);
  Inbox<afford_msgs::msg::TemporalSegment> segments;
  Inbox<std_msgs::msg::Bool> end;
  segments.listen(*b.collector, "segments", runtime::QoS().keep_all().reliable());
  end.listen(*b.collector, "stream_end", runtime::QoS(1).reliable().transient_local());
  b.spin();
  ASSERT_EQ(segmenter->configure().id, lifecycle::state::kInactive);
  ASSERT_EQ(segmenter->activate().id, lifecycle::state::kActive);
  // The source waits for the segmenter's reader only: the test's volatile reader of `segments`
  // must have matched before the first segment goes out (a loaded machine discovers slowly).
  ASSERT_TRUE(wait_for([&] { return segments.sub->publisher_count() == 1; }, 10s));
  ASSERT_EQ(source->configure().id, lifecycle::state::kInactive);
  ASSERT_EQ(source->activate().id, lifecycle::state::kActive);
  ASSERT_TRUE(wait_for([&] { return end.size() == 1 && segmenter->counts().videos_finished == 3; }, 120s));
  std::size_t expected = 0;
  for (const auto& [id, s] : sampled) expected += s.size();
  ASSERT_TRUE(wait_for([&] { return segments.size() == expected; }, 10s)) << segments.size() << " of " << expected;
  std::this_thread::sleep_for(200ms);
  ASSERT_EQ(segments.size(), expected);

  std::map<std::string, std::vector<afford_msgs::msg::TemporalSegment>> got;
  for (const auto& [m, at] : segments.got) got[m.video_id()].push_back(m);
  ASSERT_EQ(got.size(), sampled.size());
  for (const auto& [id, offline] : sampled) {
    const auto& online = got[id];
    ASSERT_EQ(online.size(), offline.size()) << id;
    // The merged segments' frame ranges: merge_short_segments of the raw file (no segment of a
    // simulated video is unlabelled, so none was dropped offline).
    const auto merged = segmentation::merge_short_segments(raw[id], c.offline.merge.min_length);
    ASSERT_EQ(merged.size(), offline.size()) << id;
    for (std::size_t k = 0; k < offline.size(); ++k) {
      const auto& m = online[k];
      EXPECT_EQ(m.segmentation(), c.expected_name);
      EXPECT_EQ(m.index(), k + 1) << id;
      EXPECT_EQ(m.start_frame(), static_cast<uint32_t>(merged[k].front())) << id << " segment " << k + 1;
      EXPECT_EQ(m.end_frame(), static_cast<uint32_t>(merged[k].back())) << id << " segment " << k + 1;
      EXPECT_EQ(std::vector<int>(m.sampled_frames().begin(), m.sampled_frames().end()), offline[k])
          << id << " segment " << k + 1;
      EXPECT_EQ(m.last_in_video(), k + 1 == offline.size()) << id;
    }
  }
  const auto n = segmenter->counts();
  EXPECT_EQ(n.dropped_total(), 0u);
  EXPECT_EQ(n.forced_cuts, 0u);
  EXPECT_EQ(n.videos_without_end, 0u);
  fs::remove_all(folder);
}

}  // namespace

TEST(Segmentation, GraphStreamedEqualsAffordSegment) {
  // Unbounded look-ahead: exactly offline by construction (with the default bound of 300 frames
  // these recordings get 1 forced cut, the released code's m2 3, and still the same segments).
  Case c{"graph", 152, {{"method", "graph"}, {"k", 500.0}, {"max_lookahead", 0}}, {}, "m1_k500"};
  c.offline.method = segmentation::Method::Graph;
  c.offline.graph.k = 500;
  streamed_equals_offline(c);
}

TEST(Segmentation, ReleasedCodeRateOfChangeStreamedEqualsAffordSegment) {
  Case c{"graph2", 153,
         {{"method", "graph"}, {"graph_method", 2}, {"k", 1000.0}, {"filter", "sequential_minimum"},
          {"distance", "squared"}, {"drop_last_frame", true}, {"float_weights", true}, {"max_lookahead", 0}},
         {}, "m2_k1000"};
  c.offline.method = segmentation::Method::Graph;
  c.offline.graph = segmentation::GraphOptions::released_code(2, 1000);
  streamed_equals_offline(c);
}

TEST(Segmentation, UniformStreamedEqualsAffordSegment) {
  Case c{"uniform", 154, {{"method", "uniform"}, {"uniform_size", 20}, {"uniform_offset", 7}}, {}, "uniform_20_o7"};
  c.offline.method = segmentation::Method::Uniform;
  c.offline.uniform_size = 20;
  c.offline.uniform_offset = 7;
  streamed_equals_offline(c);
}

TEST(Segmentation, DropsAndCountsBadFramesAndStaysActive) {
  Bench b(155);
  auto segmenter = b.add<afford_components::Segmentation>({{"method", "uniform"}, {"uniform_size", 10}, {"max_lookahead", 50}});
  Inbox<afford_msgs::msg::TemporalSegment> segments;
  segments.listen(*b.collector, "segments", runtime::QoS().keep_all().reliable());
  auto skeletons = b.collector->create_publisher<afford_msgs::msg::Skeleton>("skeleton", runtime::QoS().keep_all().reliable());
  auto ends = b.collector->create_publisher<afford_msgs::msg::TemporalSegment>("video_end", runtime::QoS().keep_all().reliable());
  b.spin();
  ASSERT_EQ(segmenter->configure().id, lifecycle::state::kInactive);
  ASSERT_EQ(segmenter->activate().id, lifecycle::state::kActive);
  ASSERT_TRUE(wait_for([&] { return skeletons->subscription_count() == 1 && ends->subscription_count() == 1 &&
                                    segments.sub->publisher_count() == 1; }, 10s));
  auto frame = [&](const std::string& id, uint32_t f) {
    raw::SkeletonFrame s;
    s.frame = static_cast<int>(f);
    for (int j = 0; j < raw::kNumJoints; ++j) s.joints[j].position = {1.0 * j, 2.0 * f, 3.0};
    auto m = afford_components::to_message(s, id);
    m.frame(f);
    return m;
  };
  // Video A ends at frame 40; its video_end overtakes its frames.
  afford_msgs::msg::TemporalSegment end_a;
  end_a.video_id("A");
  end_a.start_frame(1);
  end_a.end_frame(40);
  end_a.last_in_video(true);
  ends->publish(end_a);
  std::this_thread::sleep_for(200ms);
  for (uint32_t f = 1; f <= 40; ++f) {
    auto m = frame("A", f);
    if (f == 15) m.position()[raw::kLeftHand].x(std::nan(""));   // NaN joint: dropped
    skeletons->publish(m);
    if (f == 20) skeletons->publish(frame("A", 20));  // repeated
    if (f == 25) skeletons->publish(frame("A", 3));   // out of order
    if (f == 30) skeletons->publish(frame("A", 0));   // frame 0
  }
  skeletons->publish(frame("A", 41));                  // after A ended
  // Video B never ends; C plays on past the look-ahead, so B is finished as it stands.
  for (uint32_t f = 1; f <= 23; ++f) skeletons->publish(frame("B", f));
  for (uint32_t f = 1; f <= 60; ++f) skeletons->publish(frame("C", f));
  ASSERT_TRUE(wait_for([&] { return segmenter->counts().frames + segmenter->counts().dropped_total() == 39 + 5 + 23 + 60; }, 20s));
  const auto n = segmenter->counts();
  EXPECT_EQ(n.dropped.at("malformed"), 2u);      // NaN, frame 0
  EXPECT_EQ(n.dropped.at("out_of_order"), 2u);   // the repeat, the earlier frame
  EXPECT_EQ(n.dropped.at("after_end"), 1u);
  EXPECT_EQ(n.videos_finished, 2u);              // A at its frame 40, B forgotten
  EXPECT_EQ(n.videos_without_end, 1u);
  EXPECT_EQ(segmenter->get_current_state().id, lifecycle::state::kActive);
  ASSERT_TRUE(wait_for([&] { return segments.size() == 4 + 2 + 5; }, 10s)) << segments.size();
  std::map<std::string, std::vector<afford_msgs::msg::TemporalSegment>> got;
  for (const auto& [m, at] : segments.got) got[m.video_id()].push_back(m);
  // A: 39 frames (15 dropped) in uniform 10s: 1-10, 11-21 (no 15), 22-31, 32-40; the last marked.
  ASSERT_EQ(got["A"].size(), 4u);
  EXPECT_EQ(got["A"][1].start_frame(), 11u);
  EXPECT_EQ(got["A"][1].end_frame(), 21u);
  EXPECT_EQ(got["A"][3].end_frame(), 40u);
  EXPECT_TRUE(got["A"][3].last_in_video());
  // B: 23 frames: 1-10, 11-20, then 21-23 (short: merged into 11-20 at the forced finish).
  ASSERT_EQ(got["B"].size(), 2u);
  EXPECT_EQ(got["B"][1].end_frame(), 23u);
  EXPECT_TRUE(got["B"][1].last_in_video());
  // C: still open: its last 10 frames wait for the next segment or its end.
  ASSERT_EQ(got["C"].size(), 5u);
  for (const auto& m : got["C"]) EXPECT_FALSE(m.last_in_video());
}

TEST(Segmentation, ConfigureRefusesBadParameters) {
  Bench b(155);
  for (runtime::ParameterOverrides p : std::vector<runtime::ParameterOverrides>{
           {{"method", "spectral"}}, {{"graph_method", 3}}, {{"k", -1.0}}, {{"filter", "mean"}},
           {{"distance", "manhattan"}}, {{"method", "uniform"}, {"uniform_size", 0}}, {{"max_lookahead", -5}}}) {
    auto s = b.add<afford_components::Segmentation>(p);
    EXPECT_EQ(s->configure().id, lifecycle::state::kUnconfigured);
  }
}
