// The real-features path on a recorded stream (domain 216). `afford launch bringup/assist.yaml`
// plays three real CAD-120 videos of subject 1 (the cheap fold-1 model of test/pipeline, subject 1
// held out) under /rs_live at 10 x the recording's pace while `afford bag record` (its own
// process) records the source's topics, `features` and `stream_end`; the bag holds every segment
// of the three videos in order, each the message published. The bag is then played with `afford
// bag play` into the stages alone (launch/assist_stages.yaml: labeling -> activity -> planner,
// the parameters of config/assist.yaml) remapped to /rs_play1 at rate 1, and with the same Player
// in this process (InProcessPlayer says why) to /rs_play0 as fast as it goes, both at once. Every label update, activity estimate and plan of each replay equals
// the live run's, message for message (all fields but the label updates' wall times); the final
// labels and activity equal offline labeling (learning::label_videos, classify_activity) of the
// same model on the same videos. A bag without `features` makes the pipeline's summary (`afford
// assist report`) fail with a message naming the writers it waited for, within its timeout,
// instead of waiting forever.
#include <std_msgs/msg/Bool.h>

#include "afford_dataset/mat_file.hpp"
#include "afford_learning/model/model_file.hpp"
#include "afford_learning/model/model_training.hpp"
#include "recorded_streams_support.hpp"

using namespace afford;
using namespace afford::recorded_streams_testing;

namespace {

constexpr int kDomain = 216;
const fs::path kRepo = AFFORD_REPO_ROOT;
// Short videos (159, 165 and 411 frames; 4, 3 and 10 segments); the last, taking_medicine, is one
// the planner acts on (bring water).
const std::vector<std::string> kVideos = {"0510175829", "0510175855", "1204144120"};
const std::string kLive = unique_ns("/rs_live");
constexpr double kLiveRate = 10.0;  // the bag then lasts 735 frames / 30 Hz / 10 = about 2.5 s

// A scratch folder for the bags, removed at the end.
struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("afford_recorded_features_" + std::to_string(getpid()));
  Scratch() {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

// The stages under `ns` (launched at construction) and the test's readers of their outputs and of
// `stream_end` (the player waits for one reader of each topic before playing).
class ReplayStages {
 public:
  ReplayStages(runtime::Node& node, const fs::path& model, const std::string& ns)
      : ns_(ns), outputs_(node, ns),
        stages_(std::string(AFFORD_RECORDED_LAUNCH_DIR) + "/assist_stages.yaml",
                {"model:=" + model.string(), "namespace:=" + ns, "config:=" + (kRepo / "config" / "assist.yaml").string()},
                kDomain) {
    runtime::SubscriptionOptions so;
    so.on_listener_thread = true;
    end_ = node.create_subscription<std_msgs::msg::Bool>(
        ns + "/stream_end", runtime::QoS(1).reliable().transient_local(),
        std::function<void(const std_msgs::msg::Bool&)>([this](const auto& m) { ended_ = ended_ || m.data(); }), so);
  }
  // Matched, and Active (an inactive stage drops what it gets) before the first segment.
  bool ready() {
    if (wait_until([&] { return outputs_.matched(); }, 30s) && stages_.wait_for_output("Managed nodes are active", 30s))
      return true;
    ADD_FAILURE() << ns_ << ": the stages' writers never matched or the stages did not become Active\n" << stages_.output();
    return false;
  }
  // The live bag into these stages at `rate`, to its end: `afford bag play` at rate 1, the same
  // Player in this process as fast as it goes (InProcessPlayer says why).
  void play(const fs::path& bag, const fs::path& overrides, const std::string& rate) {
    const auto t0 = Clock::now();
    if (rate != "0") {
      const std::vector<std::string> args = {"--remap", kLive + "/features:=" + ns_ + "/features", "--remap",
                                             kLive + "/stream_end:=" + ns_ + "/stream_end", "--qos-profile-overrides-path",
                                             overrides.string(), "--wait-for-subscribers", "20", "--rate", rate};
      const int rc = recorded_streams_testing::play(bag, args, kDomain, play_output);
      EXPECT_EQ(rc, 0) << play_output;
    } else {
      bag_transport::PlayOptions o;
      o.rate = 0;
      o.remap = {{kLive + "/features", ns_ + "/features"}, {kLive + "/stream_end", ns_ + "/stream_end"}};
      o.qos_overrides = bag_transport::read_qos_overrides(overrides);
      o.wait_for_subscribers = 20s;
      player_ = std::make_unique<InProcessPlayer>(kDomain);
      const auto stats = player_->play(bag, o, {{"rt" + ns_ + "/features", 1}, {"rt" + ns_ + "/stream_end", 1}});
      play_output = describe(stats);
      EXPECT_EQ(stats.refused, 0u) << play_output;
    }
    play_seconds = seconds_since(t0);
  }
  // Waits for every video's final outputs; false when they did not all come.
  bool finish() {
    const bool complete = wait_until([&] { return outputs_.complete(kVideos); }, 60s);
    EXPECT_TRUE(complete) << ns_ << ": " << outputs_.progress(kVideos) << "\n" << play_output << "\n" << stages_.output();
    stream_end = wait_until([&] { return ended_.load(); }, 5s);
    videos = outputs_.videos();
    return complete;
  }
  PipelineOutputs& outputs() { return outputs_; }
  const std::string& ns() const { return ns_; }
  LaunchRun& launch() { return stages_; }

  std::map<std::string, PipelineOutputs::Video> videos;
  std::string play_output;
  double play_seconds = 0;
  bool stream_end = false;

 private:
  std::string ns_;
  PipelineOutputs outputs_;
  LaunchRun stages_;
  std::unique_ptr<InProcessPlayer> player_;  // rate 0: kept until the outputs are in
  std::atomic<bool> ended_{false};
  std::shared_ptr<runtime::Subscription<std_msgs::msg::Bool>> end_;
};

}  // namespace

TEST(RecordedFeatures, ABagOfTheLiveInputsReplayedAt1xAndFullSpeedGivesTheLiveOutputs) {
  AFFORD_REQUIRE_CAD120(mat, "features/groundtruth/CAD120.mat");
  ASSERT_EQ(chdir(kRepo.c_str()), 0);  // the launch files name config/ relative to the repository root
  fs::create_directories(AFFORD_TEST_MODEL_DIR);
  const fs::path model = cheap_model();
  ASSERT_TRUE(fs::exists(model));
  const Scratch scratch;
  const fs::path bag = scratch.dir / "live";

  runtime::Context::Options co;
  co.domain_id = kDomain;
  auto ctx = runtime::Context::create(co);
  auto node = std::make_shared<runtime::Node>(ctx, "recorded_features_observer");

  // 1. Live: the whole launch file, its inputs recorded by another process.
  PipelineOutputs live(*node, kLive);
  FeaturesCollector live_features(*node, kLive + "/features");
  const auto live_start = Clock::now();
  auto recorder = start_recorder(bag, {kLive + "/features", kLive + "/stream_end"}, kDomain);
  ASSERT_TRUE(recorder->wait_for_output("recording into", 20s)) << recorder->output();
  {
    // features_readers: labeling, the summary, the recorder and this test, before the first
    // segment (this test's readers of the outputs were made before its features reader).
    LaunchRun launch((kRepo / "bringup" / "assist.yaml").string(),
                     {"model:=" + model.string(), "subject:=1", "videos:=" + video_list(kVideos), "namespace:=" + kLive,
                      "rate:=" + std::to_string(kLiveRate), "timeout:=120", "features_readers:=4",
                      "data:=" + fs::absolute(afford::testing::cad120_dir()).string()},
                     kDomain);
    ASSERT_TRUE(launch.wait(150s)) << "the live launch did not end by itself\n" << launch.output();
    EXPECT_EQ(launch.status(), 0) << launch.output();
    EXPECT_NE(launch.output().find("videos: 3 (stream ended)"), std::string::npos) << launch.output();
    ASSERT_TRUE(wait_until([&] { return live.complete(kVideos); }, 10s)) << live.progress(kVideos);
  }
  EXPECT_EQ(recorder->stop(20s), 0) << recorder->output();
  EXPECT_NE(recorder->output().find("recorded "), std::string::npos) << recorder->output();
  const double live_seconds = seconds_since(live_start);

  // The bag: every segment of the three videos, in video order, and the end of the stream.
  const auto data = dataset::read_features(mat);
  std::vector<const dataset::Video*> videos;
  std::size_t segments = 0;
  for (const auto& id : kVideos) {
    videos.push_back(data.find(id));
    ASSERT_NE(videos.back(), nullptr) << id;
    segments += videos.back()->segments.size();
  }
  std::vector<std::string> problems;
  const auto recorded = bag_messages(bag, &problems);
  EXPECT_TRUE(problems.empty()) << problems.front();
  ASSERT_TRUE(recorded.count(kLive + "/features")) << recorder->output();
  const auto& features = recorded.at(kLive + "/features");
  ASSERT_EQ(features.size(), segments);
  const auto published = live_features.got();
  ASSERT_EQ(published.size(), segments);
  std::size_t k = 0;
  for (const auto* v : videos)
    for (std::size_t s = 0; s < v->segments.size(); ++s, ++k) {
      afford_msgs::msg::SegmentFeatures f;
      ASSERT_TRUE((decode<afford_msgs::msg::SegmentFeaturesPubSubType>(features[k], f))) << "message " << k + 1;
      EXPECT_EQ(f.segment().video_id(), v->id) << "message " << k + 1;
      EXPECT_EQ(f.segment().index(), s + 1) << "message " << k + 1;
      EXPECT_EQ(f.segment().last_in_video(), s + 1 == v->segments.size()) << "message " << k + 1;
      EXPECT_TRUE(f == published[k]) << "recorded message " << k + 1 << " is not the one published";
    }
  ASSERT_TRUE(recorded.count(kLive + "/stream_end"));
  EXPECT_EQ(recorded.at(kLive + "/stream_end").size(), 1u);
  const auto bag_seconds = [&] {
    afford::bag::BagReader reader(bag);
    return static_cast<double>(reader.metadata().duration) * 1e-9;
  }();

  // 2. Replays into the stages alone, at the recorded pace and as fast as it goes, both at once
  // (their own stages and namespaces; CI's time), and the stages of step 4 start meanwhile.
  const fs::path overrides = keep_all_overrides(scratch.dir / "qos.yaml", {kLive + "/features"});
  const auto replays_start = Clock::now();
  ReplayStages at_1x(*node, model, unique_ns("/rs_play1")), at_full(*node, model, unique_ns("/rs_play0")),
      bad(*node, model, unique_ns("/rs_bad"));
  ASSERT_TRUE(at_1x.ready() && at_full.ready());
  std::thread slow([&] { at_1x.play(bag, overrides, "1"); });
  at_full.play(bag, overrides, "0");
  slow.join();
  at_1x.finish();
  at_full.finish();
  at_1x.launch().interrupt();  // both end meanwhile
  at_full.launch().interrupt();
  expect_same_outputs(live.videos(), at_1x.videos, kVideos, "rate 1");
  expect_same_outputs(live.videos(), at_full.videos, kVideos, "rate 0");
  for (const auto* r : {&at_1x, &at_full}) {
    EXPECT_TRUE(r->stream_end) << "stream_end did not come";
    EXPECT_EQ(played_line(r->play_output), "played " + std::to_string(segments + 1) + " messages") << r->play_output;
  }
  // At the recorded pace the last message is due the bag's duration after the first.
  EXPECT_GE(at_1x.play_seconds, 0.9 * bag_seconds) << "played a " << bag_seconds << " s bag in " << at_1x.play_seconds << " s";
  std::cout << "[ recorded ] " << segments << " segments, bag of " << bag_seconds << " s; live run and recording "
            << live_seconds << " s; both replays " << seconds_since(replays_start) << " s (played at rate 1 in "
            << at_1x.play_seconds << " s, at rate 0 in " << at_full.play_seconds << " s)\n";

  // 3. Offline: the same model labels the same videos; the streamed final labels and activity are
  // theirs (so all three runs are).
  const auto m = learning::load_model(model);
  const auto offline = learning::label_videos(m, videos);
  const auto got = live.videos();
  for (std::size_t i = 0; i < videos.size(); ++i) {
    const auto& v = got.at(kVideos[i]);
    const auto held = held_labels(v);
    EXPECT_EQ(held.sub_activity, offline[i].sub_activity) << kVideos[i];
    EXPECT_EQ(held.affordance, offline[i].affordance) << kVideos[i];
    EXPECT_EQ(static_cast<int>(v.activity.back().activity()), learning::classify_activity(m, *videos[i], offline[i]))
        << kVideos[i];
    EXPECT_EQ(v.activity.back().segments_observed(), videos[i]->segments.size()) << kVideos[i];
  }

  // 4. Bad input: the bag without `features` (`afford bag convert --topics`, into sqlite3). The
  // stages get nothing; the summary, which waits for the pipeline's writers, gives up after its
  // timeout with a message naming them (exit status 1) instead of waiting forever; the player
  // plays what there is and ends; labeling stays Active.
  const auto bad_start = Clock::now();
  const fs::path partial = scratch.dir / "no_features";
  {
    const fs::path log = scratch.dir / "convert.log";
    ASSERT_EQ(run({AFFORD_BIN, "bag", "convert", bag.string(), "-o", partial.string(), "-s", "sqlite3", "--topics",
                   kLive + "/stream_end"}, log), 0) << slurp(log);
    const auto left = bag_messages(partial);
    ASSERT_EQ(left.size(), 1u);
    ASSERT_EQ(left.count(kLive + "/features"), 0u);
  }
  ASSERT_TRUE(bad.ready());
  const fs::path report_log = scratch.dir / "report.log";
  int report_rc = -1;
  const auto t0 = Clock::now();
  std::thread report([&] {
    report_rc = run({AFFORD_BIN, "assist", "report", "--namespace", bad.ns(), "--timeout", "3", "--domain",
                     std::to_string(kDomain)}, report_log);
  });
  std::string play_output;
  const int play_rc = play(partial, {"--remap", kLive + "/stream_end:=" + bad.ns() + "/stream_end", "--rate", "0"}, kDomain,
                           play_output);
  report.join();
  const double took = std::chrono::duration<double>(Clock::now() - t0).count();
  const std::string out = slurp(report_log);
  EXPECT_EQ(play_rc, 0) << play_output;
  EXPECT_NE(play_output.find("played 1 messages"), std::string::npos) << play_output;
  EXPECT_EQ(report_rc, 1) << out;
  EXPECT_NE(out.find("(labels, activity, assist, stream_end, features) did not all appear"), std::string::npos) << out;
  EXPECT_LT(took, 60.0) << out;
  EXPECT_TRUE(bad.outputs().videos().empty());
  EXPECT_EQ(lifecycle_state(bad.ns() + "/labeling", kDomain), "active [3]");
  std::cout << "[ recorded ] bag without features: " << seconds_since(bad_start) << " s\n";
}
