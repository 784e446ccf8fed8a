// Features through real DDS (domains 156-157, 170): simulated recordings played by RecordingSource,
// segmented online by Segmentation and featurized online by Features with the thresholds
// `afford featurize --test-subject 1` wrote, give the very bits of that CAD120.mat (every block,
// the temporal links, the occlusion with the last segment), in SegmentFeatures that
// segment_messages.hpp's from_message (what Labeling reads) accepts; bad input is dropped and
// counted and the component stays Active; configure refuses missing or mismatched thresholds and
// thresholds of the other hand frame or body units.
#include <afford_msgs/msg/ObjectTrackArrayPubSubTypes.h>
#include <afford_msgs/msg/SegmentFeaturesPubSubTypes.h>
#include <afford_msgs/msg/SkeletonPubSubTypes.h>
#include <afford_msgs/msg/TemporalSegmentPubSubTypes.h>
#include <std_msgs/msg/BoolPubSubTypes.h>

#include <cmath>
#include <fstream>
#include <map>

#include "afford_components/features.hpp"
#include "afford_components/recording_messages.hpp"
#include "afford_components/recording_source.hpp"
#include "afford_components/segment_messages.hpp"
#include "afford_components/segmentation.hpp"
#include "afford_dataset/mat_file.hpp"
#include "afford_features/pipeline.hpp"
#include "afford_learning/model/model_folder.hpp"
#include "afford_mrf/feature_map.hpp"
#include "afford_segmentation/segment_recordings.hpp"
#include "rgbd_harness.hpp"

using namespace afford;
using namespace rgbd_test;

TEST(Features, StreamedBitsEqualAffordFeaturize) {
  const auto folder = simulate("features_bits", {0, 1, 2});
  segmentation::SegmentOptions so;
  so.method = segmentation::Method::Graph;
  so.graph.k = 500;
  segmentation::segment_recordings(folder, folder / "seg", so);
  features::FeaturizeOptions fo;
  fo.test_subject = 1;   // thresholds fitted on subjects 3 and 4, as `afford featurize --test-subject 1`
  features::featurize(folder, folder / "seg", folder / "feat", fo);
  const auto offline = dataset::read_features(folder / "feat");
  ASSERT_EQ(offline.videos.size(), 3u);
  std::size_t expected = 0;
  for (const auto& v : offline.videos) expected += v.segments.size();

  Bench b(156);
  auto source = b.add<afford_components::RecordingSource>(
      {{"recordings_folder", folder.string()}, {"rate", 0.0}, {"wait_for_subscribers", 2}});   // segmentation, features
  auto segmenter = b.add<afford_components::Segmentation>({{"method", "graph"}, {"k", 500.0}, {"max_lookahead", 0}});
  auto featurizer = b.add<afford_components::Features>(
      {{"stumps_folder", (folder / "feat").string()}, {"calibration_folder", folder.string()}});
  Inbox<afford_msgs::msg::SegmentFeatures> got;
  got.listen(*b.collector, "features", runtime::QoS().keep_all().reliable());
  b.spin();
  for (auto* n : std::vector<lifecycle::LifecycleNode*>{featurizer.get(), segmenter.get()}) {
    ASSERT_EQ(n->configure().id, lifecycle::state::kInactive);
    ASSERT_EQ(n->activate().id, lifecycle::state::kActive);
  }
  std::this_thread::sleep_for(1s);   // every reader matched before the first frame
  ASSERT_EQ(source->configure().id, lifecycle::state::kInactive);
  ASSERT_EQ(source->activate().id, lifecycle::state::kActive);
  ASSERT_TRUE(wait_for([&] { return got.size() == expected; }, 180s))
      << got.size() << " of " << expected << "; features counts: frames " << featurizer->counts().frames
      << " dropped " << featurizer->counts().dropped_total();
  std::this_thread::sleep_for(200ms);
  ASSERT_EQ(got.size(), expected);

  std::map<std::string, std::vector<afford_components::ReceivedSegment>> streamed;
  for (const auto& [m, at] : got.got) {
    EXPECT_EQ(m.segment().segmentation(), "m1_k500");
    streamed[m.segment().video_id()].push_back(afford_components::from_message(m));
  }
  for (const auto& v : offline.videos) {
    const auto& s = streamed[v.id];
    ASSERT_EQ(s.size(), v.segments.size()) << v.id;
    for (std::size_t k = 0; k < s.size(); ++k) {
      const std::string where = v.id + " segment " + std::to_string(k + 1);
      EXPECT_EQ(s[k].number, static_cast<int>(k) + 1) << where;
      EXPECT_EQ(s[k].num_objects, v.num_objects) << where;
      EXPECT_EQ(s[k].layout.sub_activity_node, offline.layout.sub_activity_node);
      const auto& a = s[k].segment;
      const auto& e = v.segments[k];
      EXPECT_EQ(a.object_node, e.object_node) << where;
      EXPECT_EQ(a.sub_activity_node, e.sub_activity_node) << where;
      EXPECT_EQ(a.object_object, e.object_object) << where;
      EXPECT_EQ(a.object_sub_activity, e.object_sub_activity) << where;
      EXPECT_EQ(a.sub_activity, dataset::kUnlabeled) << "a live stream has no labels";
      ASSERT_EQ(s[k].link.has_value(), k > 0) << where;
      if (k > 0) {
        EXPECT_EQ(*s[k].link, v.temporal[k - 1]) << where;
      }
      EXPECT_EQ(s[k].last, k + 1 == s.size()) << where;
    }
    // The occlusion features ride on the last segment.
    for (const auto& [m, at] : got.got) {
      if (m.segment().video_id() == v.id && m.segment().last_in_video()) {
        EXPECT_EQ(std::vector<double>(m.occlusion().begin(), m.occlusion().end()), v.occlusion) << v.id;
      }
    }
  }
  EXPECT_EQ(featurizer->counts().dropped_total(), 0u);
  EXPECT_EQ(featurizer->counts().videos_finished, 3u);
  fs::remove_all(folder);
}

namespace {

// n objects in slots 1..n, boxes side by side.
std::vector<streaming::RecordedObject> objects(int n) {
  std::vector<streaming::RecordedObject> o(n);
  for (int k = 0; k < n; ++k) {
    o[k].slot = k + 1;
    o[k].box.box = {10.0 * k, 10, 10.0 * k + 5, 20};
    o[k].centroid.centroid = {100.0 * k, 50, 800};
    o[k].centroid.points = 100;
  }
  return o;
}

afford_msgs::msg::TemporalSegment segment(const std::string& video, uint32_t index, std::vector<uint32_t> sampled,
                                          bool last) {
  afford_msgs::msg::TemporalSegment m;
  m.video_id(video);
  m.segmentation("uniform_10");
  m.index(index);
  m.start_frame(sampled.empty() ? 1 : sampled.front());
  m.end_frame(sampled.empty() ? 1 : sampled.back());
  m.sampled_frames(sampled);
  m.last_in_video(last);
  return m;
}

// A Features stage Active with the thresholds of two simulated videos, the test publishing its
// four inputs and listening to its output.
struct FeaturesFed {
  fs::path folder = simulate("features_faults", {0, 1});
  Bench b{157};
  std::shared_ptr<afford_components::Features> featurizer;
  Inbox<afford_msgs::msg::SegmentFeatures> got;
  std::shared_ptr<runtime::Publisher<afford_msgs::msg::Skeleton>> skeletons;
  std::shared_ptr<runtime::Publisher<afford_msgs::msg::ObjectTrackArray>> tracks;
  std::shared_ptr<runtime::Publisher<afford_msgs::msg::TemporalSegment>> segments, ends;

  FeaturesFed() {
    segmentation::SegmentOptions so;
    so.method = segmentation::Method::Uniform;
    segmentation::segment_recordings(folder, folder / "seg", so);
    features::FeaturizeOptions fo;
    fo.test_subject = 1;
    features::featurize(folder, folder / "seg", folder / "feat", fo);
    featurizer = b.add<afford_components::Features>({{"stumps_folder", (folder / "feat").string()}});
    const auto qos = runtime::QoS().keep_all().reliable();
    got.listen(*b.collector, "features", qos);
    skeletons = b.collector->create_publisher<afford_msgs::msg::Skeleton>("skeleton", qos);
    tracks = b.collector->create_publisher<afford_msgs::msg::ObjectTrackArray>("object_tracks", qos);
    segments = b.collector->create_publisher<afford_msgs::msg::TemporalSegment>("segments", qos);
    ends = b.collector->create_publisher<afford_msgs::msg::TemporalSegment>("video_end", qos);
    b.spin();
  }
  ~FeaturesFed() { fs::remove_all(folder); }

  ::testing::AssertionResult active_and_matched() {
    if (featurizer->configure().id != lifecycle::state::kInactive ||
        featurizer->activate().id != lifecycle::state::kActive)
      return ::testing::AssertionFailure() << "Features did not become Active";
    if (!wait_for([&] { return segments->subscription_count() == 1 && tracks->subscription_count() == 1 &&
                               skeletons->subscription_count() == 1 && ends->subscription_count() == 1 &&
                               got.sub->publisher_count() == 1; }, 10s))
      return ::testing::AssertionFailure() << "Features' readers did not match";
    return ::testing::AssertionSuccess();
  }
  void skeleton(const std::string& video, int f) {
    raw::SkeletonFrame s;
    s.frame = f;
    for (int j = 0; j < raw::kNumJoints; ++j) s.joints[j].position = {10.0 * j + f, 5.0 * j, 2000};
    skeletons->publish(afford_components::to_message(s, video));
  }
  void track(const std::string& video, int f, int n = 2) { tracks->publish(afford_components::to_message(objects(n), video, f, f)); }
};

}  // namespace

TEST(Features, DropsBadInputCountsItAndStaysActive) {
  FeaturesFed t;
  ASSERT_TRUE(t.active_and_matched());
  for (int f = 1; f <= 30; ++f) {
    raw::SkeletonFrame s;
    s.frame = f;
    for (int j = 0; j < raw::kNumJoints; ++j) s.joints[j].position = {10.0 * j + f, 5.0 * j, 2000};
    auto m = afford_components::to_message(s, "V");
    if (f == 7) m.position()[raw::kHead].z(std::nan(""));   // NaN: dropped, its tracks go unpaired
    t.skeletons->publish(m);
    t.track("V", f, f == 12 ? 3 : 2);   // frame 12: a third object
  }
  t.segments->publish(segment("V", 1, {1, 3, 5}, false));
  t.segments->publish(segment("V", 3, {20, 22}, false));           // out of order: dropped
  t.segments->publish(segment("V", 2, {6, 7, 8}, false));           // frame 7 never paired: dropped
  t.segments->publish(segment("V", 3, {13, 15}, false));
  t.segments->publish(segment("V", 4, {}, false));                  // no sampled frame: dropped
  t.segments->publish(segment("V", 4, {25, 30}, true));   // waits for the video's end (the occlusion)
  t.ends->publish(segment("V", 1, {1, 30}, true));
  ASSERT_TRUE(wait_for([&] { return t.featurizer->counts().videos_finished == 1; }, 20s))
      << t.featurizer->counts().dropped_total() << " dropped";
  const auto n = t.featurizer->counts();
  EXPECT_EQ(n.frames, 28u);                                   // 30 less the NaN one and the 3-object one
  EXPECT_EQ(n.dropped.at("malformed"), 3u);                   // NaN, 3 objects, no sampled frame
  EXPECT_EQ(n.dropped.at("unpaired"), 1u);                    // frame 7's tracks
  EXPECT_EQ(n.dropped.at("out_of_order"), 1u);
  EXPECT_EQ(n.dropped.at("frames_missing"), 1u);
  EXPECT_EQ(t.featurizer->get_current_state().id, lifecycle::state::kActive);
  ASSERT_TRUE(wait_for([&] { return t.got.size() == 3; }, 10s)) << t.got.size();
  EXPECT_EQ(t.got.got[0].first.segment().index(), 1u);
  // Segment 2 was dropped: the features stream stays gapless for Labeling, the segment of frames
  // 13-15 goes out as number 2, linked to segment 1.
  EXPECT_EQ(t.got.got[1].first.segment().index(), 2u);
  EXPECT_EQ(t.got.got[1].first.segment().start_frame(), 13u);
  EXPECT_EQ(t.got.got[1].first.temporal_object().size(), 2u);
  EXPECT_TRUE(t.got.got[2].first.segment().last_in_video());
  EXPECT_EQ(t.got.got[2].first.occlusion().size(), 10u);
}

// The tracker holds frames back (perception's bounded delay), so the next video's skeleton comes
// before a video's last tracks: a video whose end frame video_end gave waits for them; one
// without waits for nothing (the next skeleton ends it); the next video's tracks end either.
TEST(Features, AVideoWithAnEndFrameWaitsForItsLastTracksPastTheNextVideosSkeleton) {
  FeaturesFed t;
  ASSERT_TRUE(t.active_and_matched());
  for (int f = 1; f <= 10; ++f) t.skeleton("A", f);
  for (int f = 1; f <= 8; ++f) t.track("A", f);
  t.segments->publish(segment("A", 1, {1, 3, 5}, false));
  t.segments->publish(segment("A", 2, {6, 8, 10}, true));
  t.ends->publish(segment("A", 1, {1, 10}, true));
  std::this_thread::sleep_for(300ms);   // another topic: delivered before the next video's skeleton
  ASSERT_TRUE(wait_for([&] { return t.featurizer->counts().frames == 8; }, 10s));
  t.skeleton("B", 1);   // the next video starts while A's last two frames are being tracked
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(t.featurizer->counts().videos_finished, 0u) << "A ended before its last tracks";
  t.track("A", 9);
  t.track("A", 10);
  ASSERT_TRUE(wait_for([&] { return t.featurizer->counts().videos_finished == 1; }, 10s));
  EXPECT_EQ(t.featurizer->counts().frames, 10u);
  EXPECT_EQ(t.featurizer->counts().dropped_total(), 0u);
  ASSERT_TRUE(wait_for([&] { return t.got.size() == 2; }, 10s)) << t.got.size();
  EXPECT_TRUE(t.got.got[1].first.segment().last_in_video());

  // B's end frame is known but its last tracks never come: C's tracks end it.
  for (int f = 2; f <= 6; ++f) t.skeleton("B", f);
  for (int f = 1; f <= 4; ++f) t.track("B", f);
  t.segments->publish(segment("B", 1, {1, 2, 4}, true));
  t.ends->publish(segment("B", 1, {1, 6}, true));
  std::this_thread::sleep_for(300ms);
  t.skeleton("C", 1);
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(t.featurizer->counts().videos_finished, 1u);
  t.track("C", 1);
  ASSERT_TRUE(wait_for([&] { return t.featurizer->counts().videos_finished == 2; }, 10s));
  ASSERT_TRUE(wait_for([&] { return t.got.size() == 3; }, 10s)) << t.got.size();

  // C has no video_end: D's skeleton ends it, and C's tracks that come after are late: dropped, counted.
  t.skeleton("C", 2);
  t.track("C", 2);
  t.segments->publish(segment("C", 1, {1, 2}, true));
  ASSERT_TRUE(wait_for([&] { return t.featurizer->counts().frames == 16; }, 10s));   // A 10, B 4, C 2
  t.skeleton("D", 1);
  ASSERT_TRUE(wait_for([&] { return t.featurizer->counts().videos_finished == 3; }, 10s));
  t.track("C", 3);
  ASSERT_TRUE(wait_for([&] { return t.featurizer->counts().dropped_total() == 1; }, 10s));
  EXPECT_EQ(t.featurizer->counts().dropped.at("after_end"), 1u);
  EXPECT_EQ(t.got.size(), 4u);
  EXPECT_EQ(t.featurizer->get_current_state().id, lifecycle::state::kActive);
}

TEST(Features, ConfigureRefusesMissingOrMismatchedThresholds) {
  const auto dir = fs::temp_directory_path() / ("features_refusals_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  Bench b(157);
  EXPECT_EQ(b.add<afford_components::Features>({})->configure().id, lifecycle::state::kUnconfigured);
  EXPECT_EQ(b.add<afford_components::Features>({{"stumps_folder", dir.string()}})->configure().id,
            lifecycle::state::kUnconfigured);
  fs::remove_all(dir);
}

// Thresholds recorded with the other hand frame (a features folder's hand_frame.txt, a model
// folder's manifest) are refused: the bits would fit the layout and mean something else.
TEST(Features, ConfigureRefusesThresholdsOfTheOtherHandFrame) {
  const auto folder = simulate("features_hand_frame", {0, 2});  // subject 4 is the left-handed style
  segmentation::segment_recordings(folder, folder / "seg", {});
  features::FeaturizeOptions fo;
  fo.fit = features::StumpFit::AllVideos;
  features::featurize(folder, folder / "seg", folder / "feat", fo);  // canonical hand (the default)
  afford::learning::MrfModel m;
  m.w.assign(afford::mrf::FeatureMap(m.layout, m.options).dimension(), 0.0);
  m.features_source = (folder / "feat" / "CAD120.mat").string();
  m.segmentation = "gt";
  m.training_videos = {"1100000001"};
  const afford::learning::TrainingRecord record;
  afford::learning::save_model_folder(folder / "model", m, record);
  Bench b(170);
  const auto state = [&](const fs::path& stumps, bool canonical) {
    return b.add<afford_components::Features>({{"stumps_folder", stumps.string()}, {"canonical_hand", canonical}})
        ->configure()
        .id;
  };
  for (const auto& stumps : {folder / "feat", folder / "model"}) {
    EXPECT_EQ(state(stumps, true), lifecycle::state::kInactive) << stumps;
    EXPECT_EQ(state(stumps, false), lifecycle::state::kUnconfigured) << stumps;
  }
  EXPECT_EQ(b.add<afford_components::Features>({{"stumps_folder", (folder / "model").string()}})->configure().id,
            lifecycle::state::kInactive);  // the parameter's default is featurize's
  features::featurize(folder, folder / "seg", folder / "recorded", [] {
    features::FeaturizeOptions o;
    o.fit = features::StumpFit::AllVideos;
    o.features.canonical_hand = false;
    return o;
  }());
  EXPECT_EQ(state(folder / "recorded", false), lifecycle::state::kInactive);
  EXPECT_EQ(state(folder / "recorded", true), lifecycle::state::kUnconfigured);
  // The body units likewise (afford_features/body_units.hpp): thresholds in body units are refused
  // by a component computing in millimetres (the default, as featurize's), and taken with
  // canonical_body true.
  features::featurize(folder, folder / "seg", folder / "body_units", [] {
    features::FeaturizeOptions o;
    o.fit = features::StumpFit::AllVideos;
    o.features.canonical_body = true;
    return o;
  }());
  const auto body_state = [&](const fs::path& stumps, bool canonical) {
    return b.add<afford_components::Features>({{"stumps_folder", stumps.string()}, {"canonical_body", canonical}})
        ->configure()
        .id;
  };
  EXPECT_EQ(body_state(folder / "body_units", true), lifecycle::state::kInactive);
  EXPECT_EQ(body_state(folder / "body_units", false), lifecycle::state::kUnconfigured);
  EXPECT_EQ(body_state(folder / "model", false), lifecycle::state::kInactive);  // the model's manifest: no
  EXPECT_EQ(body_state(folder / "model", true), lifecycle::state::kUnconfigured);
  fs::remove_all(folder);
}
