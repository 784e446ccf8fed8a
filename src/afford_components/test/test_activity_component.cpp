// afford_components::Activity over real Fast DDS (domain 120): loaded from its component library,
// configured with a saved model and brought to Active; LabelUpdates published on `labels` (with a
// relabelled segment on the way) give one ActivityEstimate per update, the last is_final and
// equal to offline learning::classify_activity on the same labels; bad updates (out of order,
// labels out of range, a wrong object count, bad occlusion) are dropped and the node stays Active
// and keeps working; without a model it refuses to configure.
#include <afford_msgs/msg/ActivityEstimate.h>
#include <afford_msgs/msg/ActivityEstimatePubSubTypes.h>
#include <afford_msgs/msg/LabelUpdate.h>
#include <afford_msgs/msg/LabelUpdatePubSubTypes.h>
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <mutex>
#include <random>
#include <thread>

#include "afford_composition/component.hpp"
#include "afford_learning/model/model_file.hpp"
#include "afford_learning/model/model_training.hpp"
#include "afford_runtime/testing.hpp"
#include "afford_test_support/activity_model.hpp"
#include "afford_test_support/synthetic_videos.hpp"
#include "afford_test_support/wait_until.hpp"
#include "afford_lifecycle/lifecycle_node.hpp"
#include "afford_mrf/feature_map.hpp"
#include "afford_runtime/executor.hpp"

using namespace std::chrono_literals;
using namespace afford;
namespace fs = std::filesystem;
using afford_msgs::msg::ActivityEstimate;
using afford_msgs::msg::LabelUpdate;

namespace {
constexpr int kDomain = 120;

using afford::testing::wait_until;

// A synthetic dataset and a model whose activity classifier was trained on its truth.
struct Model {
  dataset::Dataset data = learning::synthetic::make_dataset(20, 11);
  learning::MrfModel model;
  fs::path file = fs::temp_directory_path() / ("afford_activity_component_" + std::to_string(getpid()));
  Model() {
    test_support::random_occlusion(data, 5);
    model = test_support::activity_model(data);
    learning::save_model(model, file);
  }
  ~Model() { fs::remove(file); }
};

afford_msgs::msg::SegmentLabels segment(int index, int sub, const std::vector<int>& aff, int objects) {
  afford_msgs::msg::SegmentLabels s;
  s.segment().index(static_cast<uint32_t>(index));
  s.sub_activity(static_cast<uint8_t>(sub));
  for (int o = 0; o < objects; ++o) {
    afford_msgs::msg::ObjectAffordance a;
    a.track_id(static_cast<uint32_t>(o));
    a.affordance(static_cast<uint8_t>(aff[static_cast<size_t>(o)]));
    s.objects().push_back(a);
  }
  return s;
}

// The labeling stage's updates for a video whose labels are `truth`: segment k first wrong, set
// right with segment k + 1.
std::vector<LabelUpdate> updates_of(const dataset::Video& v, const mrf::Labeling& truth) {
  std::vector<LabelUpdate> out;
  const int n = static_cast<int>(v.segments.size());
  for (int k = 1; k <= n; ++k) {
    LabelUpdate u;
    u.video_id(v.id);
    u.segments_observed(static_cast<uint32_t>(k));
    u.new_segment(static_cast<uint32_t>(k));
    u.is_final(k == n);
    if (k > 1) u.segments().push_back(segment(k - 1, truth.sub_activity[k - 2], truth.affordance[k - 2], v.num_objects));
    const int sub = k == n ? truth.sub_activity[k - 1] : (truth.sub_activity[k - 1] + 1) % 10;
    u.segments().push_back(segment(k, sub, truth.affordance[k - 1], v.num_objects));
    if (k == n) u.occlusion(v.occlusion);
    out.push_back(u);
  }
  return out;
}

struct Harness {
  std::shared_ptr<runtime::Context> ctx;
  std::shared_ptr<lifecycle::LifecycleNode> activity;
  std::shared_ptr<runtime::Node> peer;
  std::shared_ptr<runtime::Publisher<LabelUpdate>> labels;
  std::shared_ptr<runtime::Subscription<ActivityEstimate>> sub;
  std::mutex m;
  std::vector<ActivityEstimate> received;
  // Last, so that it stops first (Spinner::stop: a harness made and dropped at once used to hang
  // in its teardown, the executor's cancel() coming before its spin() had begun).
  std::unique_ptr<runtime::testing::Spinner> spinner;

  explicit Harness(const std::string& model) {
    runtime::Context::Options o;
    o.domain_id = kDomain;
    ctx = runtime::Context::create(o);
    // As a container does: load the component library, whose registrar adds the class.
    EXPECT_NE(dlopen(AFFORD_ACTIVITY_LIBRARY, RTLD_NOW | RTLD_GLOBAL), nullptr) << dlerror();
    const auto factory = composition::ComponentRegistry::instance().find("afford_components::Activity");
    EXPECT_TRUE(static_cast<bool>(factory)) << "the component library did not register the class";
    runtime::NodeOptions no;
    no.parameter_overrides["model"] = runtime::ParameterValue(model);
    activity = std::dynamic_pointer_cast<lifecycle::LifecycleNode>(factory(ctx, no));
    peer = std::make_shared<runtime::Node>(ctx, "activity_test_peer");
    labels = peer->create_publisher<LabelUpdate>("/labels", runtime::QoS(100));
    sub = peer->create_subscription<ActivityEstimate>(
        "/activity", runtime::QoS(100), [this](const ActivityEstimate& e) {
          std::lock_guard<std::mutex> lock(m);
          received.push_back(e);
        });
    spinner = std::make_unique<runtime::testing::Spinner>(ctx);
    spinner->add(activity);
    spinner->add(peer);
    spinner->start();
  }
  size_t count() {
    std::lock_guard<std::mutex> lock(m);
    return received.size();
  }
  bool matched() {
    return wait_until([&] { return labels->subscription_count() > 0 && sub->publisher_count() > 0; });
  }
};

}  // namespace

TEST(ActivityComponent, EstimatesEveryUpdateAndTheFinalOneIsTheOfflineActivity) {
  Model model;
  Harness h(model.file.string());
  ASSERT_EQ(h.activity->configure().id, lifecycle::state::kInactive);
  ASSERT_EQ(h.activity->activate().id, lifecycle::state::kActive);
  ASSERT_TRUE(h.matched());
  size_t expected = 0;
  for (const auto& v : model.data.videos) {
    const auto truth = mrf::truth_of(v);
    for (const auto& u : updates_of(v, truth)) h.labels->publish(u);
    expected += v.segments.size();
    ASSERT_TRUE(wait_until([&] { return h.count() == expected; })) << h.count() << " of " << expected;
    std::lock_guard<std::mutex> lock(h.m);
    const auto& last = h.received.back();
    EXPECT_EQ(last.video_id(), v.id);
    EXPECT_TRUE(last.is_final());
    EXPECT_EQ(last.segments_observed(), v.segments.size());
    EXPECT_EQ(last.activity(), learning::classify_activity(model.model, v, truth)) << v.id;
    EXPECT_EQ(last.scores().size(), 10u);
    EXPECT_FALSE(h.received[expected - v.segments.size()].is_final());
  }
}

TEST(ActivityComponent, BadUpdatesAreDroppedAndTheNodeStaysActive) {
  Model model;
  Harness h(model.file.string());
  ASSERT_EQ(h.activity->configure().id, lifecycle::state::kInactive);
  ASSERT_EQ(h.activity->activate().id, lifecycle::state::kActive);
  ASSERT_TRUE(h.matched());
  const auto& v = model.data.videos[0];
  const auto truth = mrf::truth_of(v);
  const auto good = updates_of(v, truth);
  ASSERT_GE(good.size(), 2u);
  h.labels->publish(good[0]);
  ASSERT_TRUE(wait_until([&] { return h.count() == 1; }));

  auto out_of_order = good[1];
  out_of_order.segments_observed(5);
  out_of_order.new_segment(5);
  auto bad_label = good[1];
  bad_label.segments().back().sub_activity(42);
  auto bad_objects = good[1];
  bad_objects.segments().back().objects().emplace_back();
  auto bad_occlusion = good[1];
  bad_occlusion.occlusion({0.5, 0.5, 0.5});
  for (const auto& bad : {out_of_order, bad_label, bad_objects, bad_occlusion}) h.labels->publish(bad);
  // Then the real second segment: it is still the next one, so the video goes on.
  for (size_t k = 1; k < good.size(); ++k) h.labels->publish(good[k]);
  ASSERT_TRUE(wait_until([&] { return h.count() == good.size(); })) << h.count();
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(h.count(), good.size()) << "a bad update was published on";
  EXPECT_EQ(h.activity->get_current_state().id, lifecycle::state::kActive);
  std::lock_guard<std::mutex> lock(h.m);
  EXPECT_TRUE(h.received.back().is_final());
  EXPECT_EQ(h.received.back().activity(), learning::classify_activity(model.model, v, truth));
}

TEST(ActivityComponent, RefusesToConfigureWithoutAUsableModel) {
  Harness none("");
  EXPECT_EQ(none.activity->configure().id, lifecycle::state::kUnconfigured);
  Harness missing("/nonexistent/model.model");
  EXPECT_EQ(missing.activity->configure().id, lifecycle::state::kUnconfigured);
}
