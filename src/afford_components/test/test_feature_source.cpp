// FeatureSource through real DDS (domain 113), on the real ground-truth features (skipped without
// them): chosen videos in the order given, at a rate of the recording's pace (never earlier than
// due), stamps spaced as the frames say, pause and resume without a gap or a repeat, stream_end
// to a subscriber that joins after the end; configure refuses what it cannot play.
#include <gtest/gtest.h>
#include <unistd.h>

#include <afford_msgs/msg/SegmentFeaturesPubSubTypes.h>
#include <std_msgs/msg/BoolPubSubTypes.h>

#include <mutex>
#include <thread>

#include "afford_components/feature_source.hpp"
#include "afford_components/segment_messages.hpp"
#include "afford_dataset/label_files.hpp"
#include "afford_dataset/mat_file.hpp"
#include "afford_runtime/executor.hpp"
#include "afford_test_support/cad120.hpp"

using namespace afford;
using namespace std::chrono_literals;

namespace {

std::shared_ptr<runtime::Context> context() {
  runtime::Context::Options o;
  o.domain_id = 113;
  return runtime::Context::create(o);
}

struct Received {
  afford_msgs::msg::SegmentFeatures message;
  std::chrono::steady_clock::time_point at;
};

double stamp_seconds(const builtin_interfaces::msg::Time& t) { return t.sec() + 1e-9 * t.nanosec(); }

}  // namespace

TEST(FeatureSource, PlaysChosenVideosAtTheRecordingsPaceAndPausesWithoutLoss) {
  AFFORD_REQUIRE_CAD120(mat, "features/groundtruth/CAD120.mat");
  AFFORD_REQUIRE_CAD120(folds, "folds");
  AFFORD_REQUIRE_CAD120(annotations, "annotations");
  const auto data = dataset::read_features(mat);
  const auto labels = dataset::read_label_files(annotations);
  const std::vector<std::string> ids = {"0510175431", "0126141638"};   // in this order, not file order
  const double rate = 20;

  auto ctx = context();
  const std::string ns = "/source_test_" + std::to_string(::getpid());
  runtime::NodeOptions so;
  so.name_space = ns;
  so.parameter_overrides = {{"features_folder", mat.parent_path().string()},
                            {"folds_folder", folds.string()},
                            {"annotations_folder", annotations.string()},
                            {"videos", ids},
                            {"rate", rate}};
  auto source = std::make_shared<afford_components::FeatureSource>(ctx, so);
  runtime::NodeOptions co;
  co.name_space = ns;
  auto collector = std::make_shared<runtime::Node>(ctx, "collector", co);
  std::mutex mutex;
  std::vector<Received> got;
  runtime::SubscriptionOptions listener;
  listener.on_listener_thread = true;
  auto sub = collector->create_subscription<afford_msgs::msg::SegmentFeatures>(
      "features", runtime::QoS().keep_all().reliable(),
      [&](const afford_msgs::msg::SegmentFeatures& m) {
        std::lock_guard<std::mutex> lock(mutex);
        got.push_back({m, std::chrono::steady_clock::now()});
      },
      listener);
  runtime::Executor executor(ctx, 1);
  executor.add_node(source);
  std::thread spinner([&] { executor.spin(); });
  ASSERT_EQ(source->configure().id, lifecycle::state::kInactive);
  const auto activated = std::chrono::steady_clock::now();
  ASSERT_EQ(source->activate().id, lifecycle::state::kActive);
  const auto count = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    return got.size();
  };
  std::size_t total = 0;
  for (const auto& id : ids) total += data.find(id)->segments.size();
  // Pause after a few segments; nothing comes while Inactive; resume.
  for (int i = 0; i < 1000 && count() < 3; ++i) std::this_thread::sleep_for(5ms);
  ASSERT_EQ(source->deactivate().id, lifecycle::state::kInactive);
  const auto paused_at = source->segments_published();
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(count(), paused_at);
  ASSERT_LT(paused_at, total);
  const auto resumed = std::chrono::steady_clock::now();
  ASSERT_EQ(source->activate().id, lifecycle::state::kActive);
  for (int i = 0; i < 3000 && !source->finished(); ++i) std::this_thread::sleep_for(10ms);
  ASSERT_TRUE(source->finished());
  for (int i = 0; i < 200 && count() < total; ++i) std::this_thread::sleep_for(10ms);

  // A subscriber that joins after the end still learns that the stream is over.
  bool ended = false;
  auto end = collector->create_subscription<std_msgs::msg::Bool>(
      "stream_end", runtime::QoS(1).reliable().transient_local(),
      [&](const std_msgs::msg::Bool& b) {
        std::lock_guard<std::mutex> lock(mutex);
        ended = b.data();
      },
      listener);
  for (int i = 0; i < 500; ++i) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (ended) break;
    }
    std::this_thread::sleep_for(10ms);
  }
  executor.cancel();
  spinner.join();

  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_TRUE(ended);
  ASSERT_EQ(got.size(), total);
  const auto& plan = *source->plan();
  const double first_due = plan.videos[0].segments[0].due_seconds;
  const std::size_t first_len = plan.videos[0].segments.size();
  const double paused_due = paused_at <= first_len ? plan.videos[0].segments[paused_at - 1].due_seconds
                                                   : plan.videos[1].segments[paused_at - 1 - first_len].due_seconds;
  std::size_t k = 0;
  for (const auto& id : ids) {
    const auto* v = data.find(id);
    const auto* l = labels.find(id);
    for (std::size_t s = 0; s < v->segments.size(); ++s, ++k) {
      const auto& m = got[k].message;
      EXPECT_EQ(m.segment().video_id(), id);
      EXPECT_EQ(m.segment().index(), s + 1);
      EXPECT_EQ(m.segment().segmentation(), "groundtruth");
      EXPECT_EQ(static_cast<int>(m.segment().end_frame()), l->segments[s].end_frame);
      EXPECT_EQ(m.segment().last_in_video(), s + 1 == v->segments.size());
      const auto r = afford_components::from_message(m);
      EXPECT_EQ(r.segment, v->segments[s]);   // features and ground truth as in the file
      // Stamps follow the recording (frames / 30 Hz) from the stream's start.
      const double due = plan.videos[k < first_len ? 0 : 1].segments[s].due_seconds;
      EXPECT_NEAR(stamp_seconds(m.header().stamp()) - stamp_seconds(got[0].message.header().stamp()),
                  due - first_due, 1e-6);
      // Never earlier than the pace allows (a lower bound only: a loaded machine may deliver
      // later, never sooner); the pause re-anchors the pace at the last segment played.
      const double since = k < paused_at ? std::chrono::duration<double>(got[k].at - activated).count()
                                         : std::chrono::duration<double>(got[k].at - resumed).count();
      const double earliest = k < paused_at ? due / rate : (due - paused_due) / rate;
      EXPECT_GE(since, earliest - 0.001) << "segment " << k;
    }
  }
  ctx->shutdown("test over");
}

TEST(FeatureSource, ConfigureRefusesWhatItCannotPlay) {
  AFFORD_REQUIRE_CAD120(mat, "features/groundtruth/CAD120.mat");
  AFFORD_REQUIRE_CAD120(folds, "folds");
  auto ctx = context();
  auto source = [&](runtime::ParameterOverrides p) {
    runtime::NodeOptions o;
    o.name_space = "/source_refusals_" + std::to_string(::getpid());
    p.emplace("folds_folder", folds.string());
    o.parameter_overrides = std::move(p);
    return std::make_shared<afford_components::FeatureSource>(ctx, o);
  };
  using lifecycle::state::kUnconfigured;
  EXPECT_EQ(source({{"features_folder", std::string("/nonexistent/features")}})->configure().id, kUnconfigured);
  EXPECT_EQ(source({{"features_folder", mat.parent_path().string()},
                    {"videos", std::vector<std::string>{"0000000001"}}})->configure().id, kUnconfigured);
  EXPECT_EQ(source({{"features_folder", mat.parent_path().string()}, {"subject", int64_t{2}}})->configure().id,
            kUnconfigured);
  EXPECT_EQ(source({{"features_folder", mat.parent_path().string()}, {"rate", -1.0}})->configure().id, kUnconfigured);
  EXPECT_EQ(source({{"features_folder", mat.parent_path().string()}, {"subscriber_grace", -0.5}})->configure().id,
            kUnconfigured);
  auto ok = source({{"features_folder", mat.parent_path().string()}, {"subject", int64_t{3}}});
  ASSERT_EQ(ok->configure().id, lifecycle::state::kInactive);
  EXPECT_EQ(ok->plan()->videos.size(), 31u);
  ctx->shutdown("test over");
}

// The sources' gate, on a clock of the test's own.
TEST(SubscriberGate, OpensOnceTheCountsHeldForTheGraceThenFollowsThemAlone) {
  using afford_components::SubscriberGate;
  const auto t0 = SubscriberGate::Clock::time_point{};
  const auto at = [&](double s) { return t0 + std::chrono::duration_cast<SubscriberGate::Clock::duration>(std::chrono::duration<double>(s)); };
  SubscriberGate gate(0.5);
  EXPECT_FALSE(gate.open(false, at(0)));
  EXPECT_FALSE(gate.open(true, at(1.0)));    // met now: the grace starts
  EXPECT_FALSE(gate.open(false, at(1.3)));   // lost within the grace: it starts again
  EXPECT_FALSE(gate.open(true, at(1.4)));
  EXPECT_FALSE(gate.open(true, at(1.8)));
  EXPECT_TRUE(gate.open(true, at(1.9)));     // held 0.5 s
  EXPECT_FALSE(gate.open(false, at(5.0)));   // a consumer left: held back, without a new grace
  EXPECT_TRUE(gate.open(true, at(5.0)));
  gate.reset(0);
  EXPECT_TRUE(gate.open(true, at(6.0)));     // no grace: open as soon as the counts are met
  gate.reset(0.5);
  EXPECT_FALSE(gate.open(true, at(7.0)));    // a new stream waits again
}
