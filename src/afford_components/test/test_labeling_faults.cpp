// Labeling under bad input, through real DDS (domain 112): duplicates, skipped segments, a layout
// that does not fit the model, malformed contents and a video that never ends are dropped, counted
// and logged, the node stays Active, and the good video in between is still labeled exactly as
// offline labeling labels it. And configure refuses a model that is missing, unreadable or wrong.
#include <gtest/gtest.h>
#include <unistd.h>

#include <afford_msgs/msg/SegmentFeaturesPubSubTypes.h>

#include <fstream>
#include <random>
#include <thread>

#include "afford_components/labeling.hpp"
#include "afford_components/segment_messages.hpp"
#include "afford_learning/model/model_training.hpp"
#include "afford_test_support/random_model.hpp"
#include "afford_test_support/synthetic_videos.hpp"
#include "afford_test_support/temp_dir.hpp"
#include "afford_mrf/feature_map.hpp"
#include "afford_runtime/executor.hpp"
#include "streamed_labeling_harness.hpp"

using namespace afford;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {

constexpr int kDomain = 112;

using afford::testing::TempDir;

dataset::Dataset synthetic() { return learning::synthetic::make_trimmed_dataset(12, 17); }

learning::MrfModel random_model(const dataset::FeatureLayout& layout) { return test_support::random_model(layout, 3); }

afford_msgs::msg::SegmentFeatures message(const dataset::Dataset& d, const dataset::Video& v, std::size_t s) {
  streaming::PlannedSegment p;
  p.index = static_cast<int>(s);
  p.start_frame = 1 + 30 * static_cast<int>(s);
  p.end_frame = 30 + 30 * static_cast<int>(s);
  p.last_in_video = s + 1 == v.segments.size();
  return afford_components::to_message(v, p, d.layout, {"synthetic", {}, {}});
}

std::shared_ptr<runtime::Context> context() {
  runtime::Context::Options o;
  o.domain_id = kDomain;
  return runtime::Context::create(o);
}

std::shared_ptr<afford_components::Labeling> labeling(const std::shared_ptr<runtime::Context>& ctx,
                                                      runtime::ParameterOverrides params) {
  runtime::NodeOptions o;
  o.name_space = "/faults_" + std::to_string(::getpid());
  o.parameter_overrides = std::move(params);
  return std::make_shared<afford_components::Labeling>(ctx, o);
}

}  // namespace

TEST(LabelingFaults, ConfigureRefusesAMissingUnreadableOrWrongModel) {
  TempDir tmp;
  auto ctx = context();
  const auto d = synthetic();
  const auto good = tmp.path / "good.model";
  learning::save_model(random_model(d.layout), good);
  const auto corrupt = tmp.path / "corrupt.model";
  std::ofstream(corrupt) << "this is not a model\n";
  const auto truncated = tmp.path / "truncated.model";
  {
    std::ifstream in(good);
    std::string all((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(truncated) << all.substr(0, all.size() / 2);
  }
  using afford::lifecycle::state::kInactive;
  using afford::lifecycle::state::kUnconfigured;
  EXPECT_EQ(labeling(ctx, {{"model", std::string()}})->configure().id, kUnconfigured);
  EXPECT_EQ(labeling(ctx, {{"model", (tmp.path / "missing.model").string()}})->configure().id, kUnconfigured);
  EXPECT_EQ(labeling(ctx, {{"model", corrupt.string()}})->configure().id, kUnconfigured);
  EXPECT_EQ(labeling(ctx, {{"model", truncated.string()}})->configure().id, kUnconfigured);
  EXPECT_EQ(labeling(ctx, {{"model", good.string()}, {"engine", std::string("nope")}})->configure().id, kUnconfigured);
  EXPECT_EQ(labeling(ctx, {{"model", good.string()}, {"window", int64_t{-2}}})->configure().id, kUnconfigured);
  EXPECT_EQ(labeling(ctx, {{"model", good.string()}})->configure().id, kInactive);
  try {
    afford_components::load_labeling_model(tmp.path / "missing.model");
    ADD_FAILURE();
  } catch (const learning::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.model: no such model folder or file"), std::string::npos) << e.what();
  }
  ctx->shutdown("test over");
}

TEST(LabelingFaults, BadSegmentsAreDroppedCountedAndTheGoodVideoIsStillExact) {
  TempDir tmp;
  const auto d = synthetic();
  const auto model_file = tmp.path / "model.model";
  const auto model = random_model(d.layout);
  learning::save_model(model, model_file);
  const dataset::Video* a = nullptr;
  for (const auto& v : d.videos)
    if (v.segments.size() >= 3 && v.num_objects >= 2) a = &v;
  ASSERT_NE(a, nullptr);
  const auto& b = a == &d.videos[0] ? d.videos[1] : d.videos[0];

  auto ctx = context();
  auto node = labeling(ctx, {{"model", model_file.string()}, {"video_timeout", 1.0}});
  runtime::NodeOptions po;
  po.name_space = node->get_namespace();
  auto sender = std::make_shared<runtime::Node>(ctx, "sender", po);
  auto pub = sender->create_publisher<afford_msgs::msg::SegmentFeatures>("features", runtime::QoS().keep_all().reliable());
  std::mutex mutex;
  std::vector<afford_msgs::msg::LabelUpdate> updates;
  runtime::SubscriptionOptions listener;
  listener.on_listener_thread = true;
  auto sub = sender->create_subscription<afford_msgs::msg::LabelUpdate>(
      "labels", runtime::QoS().keep_all().reliable(),
      [&](const afford_msgs::msg::LabelUpdate& u) {
        std::lock_guard<std::mutex> lock(mutex);
        updates.push_back(u);
      },
      listener);
  runtime::Executor executor(ctx, 2);
  executor.add_node(node);
  std::thread spinner([&] { executor.spin(); });
  ASSERT_EQ(node->configure().id, lifecycle::state::kInactive);
  ASSERT_EQ(node->activate().id, lifecycle::state::kActive);
  for (int i = 0; i < 500 && (pub->subscription_count() == 0 || sub->publisher_count() == 0); ++i)
    std::this_thread::sleep_for(10ms);

  auto layout_off = message(d, *a, 1);
  layout_off.object_node_bits(layout_off.object_node_bits() + 1);
  auto missing_pair = message(d, *a, 1);
  missing_pair.object_object().pop_back();
  auto bit_out = message(d, *a, 1);
  bit_out.sub_activity_node().bits().push_back(static_cast<uint16_t>(d.layout.sub_activity_node + 3));
  const std::vector<afford_msgs::msg::SegmentFeatures> sequence = {
      message(d, *a, 0), message(d, *a, 0) /* duplicate */, message(d, *a, 2) /* skips 2 */,
      layout_off, missing_pair, bit_out, message(d, b, 0) /* never ends */};
  for (const auto& m : sequence) ASSERT_TRUE(pub->publish(m));
  for (std::size_t s = 1; s < a->segments.size(); ++s) ASSERT_TRUE(pub->publish(message(d, *a, s)));

  const auto until = std::chrono::steady_clock::now() + 20s;
  while (std::chrono::steady_clock::now() < until &&
         (node->counts().videos_abandoned == 0 || node->counts().videos_finished == 0))
    std::this_thread::sleep_for(20ms);
  const auto counts = node->counts();
  EXPECT_EQ(node->get_current_state().id, lifecycle::state::kActive);
  EXPECT_EQ(counts.dropped.at("duplicate"), 1u);
  EXPECT_EQ(counts.dropped.at("out of order"), 1u);
  EXPECT_EQ(counts.dropped.at("layout mismatch"), 1u);
  EXPECT_EQ(counts.dropped.at("malformed"), 2u);
  EXPECT_EQ(counts.dropped_total(), 5u);
  EXPECT_EQ(counts.videos_abandoned, 1u);
  EXPECT_EQ(counts.videos_finished, 1u);
  EXPECT_EQ(counts.segments_labeled, a->segments.size() + 1);
  executor.cancel();
  spinner.join();
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_EQ(updates.size(), a->segments.size() + 1);
  const auto held = afford_components::test::held_labels(updates, a->id);
  const auto offline = learning::label_videos(model, {a}, "exact", 1)[0];
  EXPECT_EQ(held.sub_activity, offline.sub_activity);
  EXPECT_EQ(held.affordance, offline.affordance);
  ctx->shutdown("test over");
}
