// The RGB-D path on a recorded stream (domain 217). The simulated recordings, thresholds and model
// are test/interop's (`afford simulate` of two activities x 4 subjects x 2 with images in the
// first 3 frames of each video, `afford segment / featurize / train` on subjects 3, 4 and 5; made
// once per build folder, shared by both packages). Two videos of test subject 1, the shorter of
// each activity:
//   1. live: `afford launch bringup/assist_rgbd_tracks.yaml` (RecordingSource -> segmentation ->
//      features -> labeling -> activity -> planner, the summary scored against the recordings'
//      truth, which ends the launch) at 12 x the recording's pace under /rs_rgbd_live, while
//      `afford bag record` records what the source publishes (skeleton, object tracks, video
//      ends, colour and depth images, camera info, stream_end) and the features stage's output;
//   2. the bag played into the stages alone (launch/rgbd_tracks_stages.yaml): with `afford bag
//      play` remapped to /rs_rgbd_play1 at rate 1, and with the same Player in this process
//      (afford_bag_transport; InProcessPlayer in recorded_streams_support.hpp says why) remapped to /rs_rgbd_play0 as fast as
//      it goes, both at once.
// Each replay's label updates, activity estimates and plans equal the live run's, message for
// message (all fields but the label updates' wall times); the bag holds every skeleton frame of
// the two videos, its images have the recording's pixels and arrive so at a replay's subscriber;
// its segment features are the ones published live, and each replay's equal them.
#include <afford_msgs/msg/SegmentFeatures.h>
#include <afford_msgs/msg/SegmentFeaturesPubSubTypes.h>
#include <afford_msgs/msg/Skeleton.h>
#include <afford_msgs/msg/SkeletonPubSubTypes.h>
#include <sensor_msgs/msg/CameraInfo.h>
#include <sensor_msgs/msg/Image.h>
#include <sensor_msgs/msg/ImagePubSubTypes.h>
#include <std_msgs/msg/Bool.h>

#include "afford_raw/recording_folders.hpp"
#include "recorded_images.hpp"
#include "recorded_streams_support.hpp"

using namespace afford;
using namespace afford::recorded_streams_testing;

namespace {

constexpr int kDomain = 217;
const fs::path kRepo = AFFORD_REPO_ROOT;
const std::string kLive = unique_ns("/rs_rgbd_live");
constexpr double kLiveRate = 12.0;  // x the recording's pace: the rate-1 replay lasts as long
// What RecordingSource publishes on the tracks path (without /clock, which is not namespaced),
// and what the features stage makes of it.
const std::vector<std::string> kInputs = {"skeleton", "object_tracks", "video_end", "stream_end",
                                          "camera/color/image_raw", "camera/depth/image_raw",
                                          "camera/color/camera_info"};
const std::vector<std::string> kReliableInputs = {"skeleton", "object_tracks", "video_end"};

struct Prepared {
  fs::path sim, stumps, model;
  std::vector<std::string> videos;  // subject 1's, the shorter of each activity
  std::string why_not;
};

// test/interop's fixture (pipeline_support.hpp's sim_rgbd_fixture, in the same folder: whichever
// test comes first makes it, the other reuses it).
Prepared prepare() {
  const auto f = sim_rgbd_fixture(AFFORD_SIM_FIXTURE_DIR);
  Prepared p{f.sim, f.stumps, f.model, {}, f.why_not};
  if (!p.why_not.empty()) return p;
  std::map<std::string, std::pair<int, std::string>> shortest;  // activity -> (frames, id)
  for (const auto& e : raw::find_recordings(p.sim)) {
    if (e.label.subject != 1 || e.intervals.empty()) continue;
    const int frames = e.intervals.back().end_frame;
    auto& s = shortest[e.label.activity];
    if (s.second.empty() || frames < s.first) s = {frames, e.label.id};
  }
  for (const auto& [activity, s] : shortest) p.videos.push_back(s.second);
  return p;
}

using Images = std::map<std::pair<int32_t, uint32_t>, sensor_msgs::msg::Image>;  // by stamp
using Stamp = std::pair<int32_t, uint32_t>;
template <class M>
Stamp stamp_of(const M& m) { return {m.header().stamp().sec(), m.header().stamp().nanosec()}; }

// The stages under `ns` (launched at construction), and the test's readers of their outputs, their
// segment features and of every input topic no stage reads (the images, the camera info and
// stream_end: the player waits for one reader of each topic before playing).
class RgbdReplay {
 public:
  RgbdReplay(runtime::Node& node, const Prepared& p, const std::string& ns)
      : ns_(ns), videos_(p.videos), outputs_(node, ns),
        stages_(std::string(AFFORD_RECORDED_LAUNCH_DIR) + "/rgbd_tracks_stages.yaml",
                {"stumps:=" + p.stumps.string(), "calibration:=" + p.sim.string(), "model:=" + p.model.string(),
                 "namespace:=" + ns, "config:=" + (kRepo / "config" / "assist_rgbd_tracks.yaml").string()},
                kDomain) {
    runtime::SubscriptionOptions so;
    so.on_listener_thread = true;
    const auto image_sub = [&](const std::string& topic, Images& into) {
      return node.create_subscription<sensor_msgs::msg::Image>(
          ns + "/" + topic, runtime::QoS::sensor_data(),
          std::function<void(const sensor_msgs::msg::Image&)>([this, &into](const auto& i) {
            std::lock_guard<std::mutex> lock(m_);
            into[stamp_of(i)] = i;
          }), so);
    };
    colors_sub_ = image_sub("camera/color/image_raw", colors_);
    depths_sub_ = image_sub("camera/depth/image_raw", depths_);
    info_sub_ = node.create_subscription<sensor_msgs::msg::CameraInfo>(
        ns + "/camera/color/camera_info", runtime::QoS::sensor_data(),
        std::function<void(const sensor_msgs::msg::CameraInfo&)>([](const auto&) {}), so);
    end_sub_ = node.create_subscription<std_msgs::msg::Bool>(
        ns + "/stream_end", runtime::QoS(1).reliable().transient_local(),
        std::function<void(const std_msgs::msg::Bool&)>([this](const auto& e) { ended_ = ended_ || e.data(); }), so);
    features_sub_ = node.create_subscription<afford_msgs::msg::SegmentFeatures>(
        ns + "/features", runtime::QoS().keep_all().reliable(),
        std::function<void(const afford_msgs::msg::SegmentFeatures&)>([this](const auto& f) {
          std::lock_guard<std::mutex> lock(m_);
          features_.push_back(f);
        }), so);
  }
  ~RgbdReplay() { stages_.interrupt(); }

  // Matched, and Active (an inactive stage drops what it gets) before the first frame.
  bool ready() {
    if (wait_until([&] { return outputs_.matched() && features_sub_->publisher_count() > 0; }, 30s) &&
        stages_.wait_for_output("Managed nodes are active", 30s))
      return true;
    ADD_FAILURE() << ns_ << ": the stages' writers never matched or the stages did not become Active\n" << stages_.output();
    return false;
  }

  // The bag's source topics into these stages at `rate`, to the bag's end.
  void play(const fs::path& bag, const fs::path& overrides, const std::string& rate) {
    std::vector<std::string> topics;
    std::map<std::string, std::string> remap;
    for (const auto& t : kInputs) {
      topics.push_back(kLive + "/" + t);
      remap[kLive + "/" + t] = ns_ + "/" + t;
    }
    if (rate != "0") {
      // `afford bag play`, a process of its own.
      std::vector<std::string> args = {"--rate", rate, "--qos-profile-overrides-path", overrides.string(),
                                       "--wait-for-subscribers", "20", "--topics"};
      args.insert(args.end(), topics.begin(), topics.end());
      for (const auto& [from, to] : remap) {
        args.push_back("--remap");
        args.push_back(from + ":=" + to);
      }
      EXPECT_EQ(recorded_streams_testing::play(bag, args, kDomain, play_output), 0) << play_output;
      return;
    }
    // As fast as it goes: the same Player in this process (InProcessPlayer says why).
    bag_transport::PlayOptions o;
    o.rate = 0;
    o.topics = topics;
    o.remap = remap;
    o.qos_overrides = bag_transport::read_qos_overrides(overrides);
    o.wait_for_subscribers = 20s;
    // Segmentation and features both read skeleton and video_end.
    std::map<std::string, std::size_t> readers;
    for (const auto& t : kInputs) readers["rt" + ns_ + "/" + t] = (t == "skeleton" || t == "video_end") ? 2 : 1;
    player_ = std::make_unique<InProcessPlayer>(kDomain);
    const auto stats = player_->play(bag, o, readers);
    play_output = describe(stats);
    EXPECT_EQ(stats.refused, 0u) << play_output;
  }

  // Waits for every video's final outputs and stream_end.
  void finish() {
    EXPECT_TRUE(wait_until([&] { return outputs_.complete(videos_); }, 60s))
        << ns_ << ": " << outputs_.progress(videos_) << "\n" << play_output << "\n" << stages_.output();
    stream_end = wait_until([&] { return ended_.load(); }, 5s);
    videos = outputs_.videos();
    stages_output = stages_.output();
    std::lock_guard<std::mutex> lock(m_);
    features = features_;
    colors = colors_;
    depths = depths_;
  }

  std::map<std::string, PipelineOutputs::Video> videos;
  std::vector<afford_msgs::msg::SegmentFeatures> features;
  Images colors, depths;
  bool stream_end = false;
  std::string play_output, stages_output;

 private:
  std::string ns_;
  std::vector<std::string> videos_;
  PipelineOutputs outputs_;
  LaunchRun stages_;
  std::unique_ptr<InProcessPlayer> player_;  // rate 0: kept until the outputs are in
  std::mutex m_;
  std::vector<afford_msgs::msg::SegmentFeatures> features_;
  Images colors_, depths_;
  std::atomic<bool> ended_{false};
  std::shared_ptr<runtime::Subscription<sensor_msgs::msg::Image>> colors_sub_, depths_sub_;
  std::shared_ptr<runtime::Subscription<sensor_msgs::msg::CameraInfo>> info_sub_;
  std::shared_ptr<runtime::Subscription<std_msgs::msg::Bool>> end_sub_;
  std::shared_ptr<runtime::Subscription<afford_msgs::msg::SegmentFeatures>> features_sub_;
};

// Segment features, message for message: their stamps come from the skeleton frames, so every
// field must be the recorded one.
void expect_same_features(const std::vector<afford_msgs::msg::SegmentFeatures>& want,
                          const std::vector<afford_msgs::msg::SegmentFeatures>& got, const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what << ": segment features";
  for (std::size_t k = 0; k < want.size(); ++k)
    EXPECT_TRUE(got[k] == want[k]) << what << ": features message " << k + 1 << " (" << got[k].segment().video_id()
                                   << " segment " << got[k].segment().index() << ") differs from the recorded one";
}

}  // namespace

TEST(RecordedRgbd, ABagOfTheCameraAndSkeletonReplayedAt1xAndFullSpeedGivesTheLiveOutputs) {
  ASSERT_EQ(chdir(kRepo.c_str()), 0);  // the launch files name config/ relative to the repository root
  const Prepared p = prepare();
  ASSERT_TRUE(p.why_not.empty()) << p.why_not;
  ASSERT_EQ(p.videos.size(), 2u);
  const fs::path scratch = fs::temp_directory_path() / ("afford_recorded_rgbd_" + std::to_string(getpid()));
  fs::remove_all(scratch);
  fs::create_directories(scratch);
  const fs::path bag = scratch / "live";

  runtime::Context::Options co;
  co.domain_id = kDomain;
  auto ctx = runtime::Context::create(co);
  auto node = std::make_shared<runtime::Node>(ctx, "recorded_rgbd_observer");

  // 1. Live, recorded by another process. The source starts once `features` has its readers:
  // labeling, the summary, the recorder (which by then has subscribed the source's topics too:
  // it looks for new topics every 50 ms, and the frames wait for every stage to be activated)
  // and this test (whose readers of the outputs were made before).
  PipelineOutputs live(*node, kLive);
  FeaturesCollector published(*node, kLive + "/features");
  std::vector<std::string> topics;
  for (const auto& t : kInputs) topics.push_back(kLive + "/" + t);
  topics.push_back(kLive + "/features");
  const auto live_start = Clock::now();
  auto recorder = start_recorder(bag, topics, kDomain);
  ASSERT_TRUE(recorder->wait_for_output("recording into", 20s)) << recorder->output();
  {
    LaunchRun launch((kRepo / "bringup" / "assist_rgbd_tracks.yaml").string(),
                     {"recordings:=" + p.sim.string(), "stumps:=" + p.stumps.string(), "model:=" + p.model.string(),
                      "videos:=" + video_list(p.videos), "rate:=" + std::to_string(kLiveRate), "namespace:=" + kLive, "timeout:=120",
                      "features_readers:=4"},
                     kDomain);
    ASSERT_TRUE(launch.wait(150s)) << "the live launch did not end by itself\n" << launch.output();
    EXPECT_EQ(launch.status(), 0) << launch.output();
    EXPECT_NE(launch.output().find("videos: 2 (stream ended)"), std::string::npos) << launch.output();
    ASSERT_TRUE(wait_until([&] { return live.complete(p.videos); }, 10s)) << live.progress(p.videos);
  }
  EXPECT_EQ(recorder->stop(20s), 0) << recorder->output();
  std::cout << "[ recorded ] live run and recording " << seconds_since(live_start) << " s\n";

  // The bag: every skeleton frame of the two videos, one video end each, the end of the stream;
  // its images (best effort: at least one of each kind) have the recording's pixels.
  const RecordedImages recording = recorded_images(p.sim, p.videos);
  const auto& expected = recording.by_frame;
  const std::size_t frames = recording.frames;
  std::vector<std::string> problems;
  const auto recorded = bag_messages(bag, &problems);
  EXPECT_TRUE(problems.empty()) << problems.front();
  for (const auto& t : kInputs) ASSERT_TRUE(recorded.count(kLive + "/" + t)) << t << " not recorded\n" << recorder->output();
  EXPECT_EQ(recorded.at(kLive + "/skeleton").size(), frames);
  EXPECT_EQ(recorded.at(kLive + "/object_tracks").size(), frames);
  EXPECT_EQ(recorded.at(kLive + "/video_end").size(), p.videos.size());
  EXPECT_EQ(recorded.at(kLive + "/stream_end").size(), 1u);
  std::map<Stamp, std::pair<std::string, uint32_t>> frame_at;
  for (const auto& cdr : recorded.at(kLive + "/skeleton")) {
    afford_msgs::msg::Skeleton s;
    ASSERT_TRUE(decode<afford_msgs::msg::SkeletonPubSubType>(cdr, s));
    frame_at[stamp_of(s)] = {s.video_id(), s.frame()};
  }
  Images bag_colors, bag_depths;
  for (auto* images : {&bag_colors, &bag_depths}) {
    const bool color = images == &bag_colors;
    for (const auto& cdr : recorded.at(kLive + (color ? "/camera/color/image_raw" : "/camera/depth/image_raw"))) {
      sensor_msgs::msg::Image i;
      ASSERT_TRUE(decode<sensor_msgs::msg::ImagePubSubType>(cdr, i));
      const auto at = frame_at.find(stamp_of(i));
      ASSERT_NE(at, frame_at.end()) << "a recorded image whose stamp no recorded skeleton has";
      const auto e = expected.find(at->second);
      ASSERT_NE(e, expected.end()) << at->second.first << " frame " << at->second.second << " has no images";
      EXPECT_EQ(image_differs(i, e->second, color), "") << at->second.first << " frame " << at->second.second;
      (*images)[stamp_of(i)] = i;
    }
    EXPECT_FALSE(images->empty()) << (color ? "colour" : "depth") << " images recorded";
  }
  std::vector<afford_msgs::msg::SegmentFeatures> live_features;
  for (const auto& cdr : recorded.at(kLive + "/features")) {
    live_features.emplace_back();
    ASSERT_TRUE(decode<afford_msgs::msg::SegmentFeaturesPubSubType>(cdr, live_features.back()));
  }
  expect_same_features(published.got(), live_features, "the bag");

  // 2. Replays into the stages alone.
  std::vector<std::string> reliable;
  for (const auto& t : kReliableInputs) reliable.push_back(kLive + "/" + t);
  const fs::path overrides = keep_all_overrides(scratch / "qos.yaml", reliable);
  // Both at once (their own stages and namespaces; CI's time).
  const auto replays_start = Clock::now();
  RgbdReplay at_1x(*node, p, unique_ns("/rs_rgbd_play1")), at_full(*node, p, unique_ns("/rs_rgbd_play0"));
  ASSERT_TRUE(at_1x.ready() && at_full.ready());
  std::thread slow([&] { at_1x.play(bag, overrides, "1"); });
  at_full.play(bag, overrides, "0");
  slow.join();
  at_1x.finish();
  at_full.finish();
  std::cout << "[ recorded ] " << frames << " frames, " << live_features.size() << " segments; both replays "
            << seconds_since(replays_start) << " s (rate 1: " << played_line(at_1x.play_output) << "; rate 0: "
            << at_full.play_output << ")\n";
  for (const auto* r : {&at_1x, &at_full}) {
    const std::string what = r == &at_1x ? "rate 1" : "rate 0";
    expect_same_outputs(live.videos(), r->videos, p.videos, what);
    expect_same_features(live_features, r->features, what);
    EXPECT_TRUE(r->stream_end) << what << ": stream_end did not come";
    // Best effort: every image that came is the recorded one of its stamp.
    for (const auto& [got, want] : {std::pair{&r->colors, &bag_colors}, std::pair{&r->depths, &bag_depths}})
      for (const auto& [stamp, image] : *got) {
        ASSERT_TRUE(want->count(stamp)) << what << ": an image the bag does not have";
        EXPECT_TRUE(image == want->at(stamp)) << what << ": an image differs from the recorded one";
      }
    EXPECT_FALSE(r->colors.empty() && r->depths.empty()) << what << ": no image came";
    if (HasFailure()) std::cout << what << ": the stages' log\n" << r->stages_output << "\n";
  }
  std::error_code ec;
  fs::remove_all(scratch, ec);
}
