// The planner component over real Fast DDS (domain 130): a plain runtime node in its own
// participant publishes LabelUpdate and ActivityEstimate and reads AssistiveTask. Checks the
// decision sequence of a having-meal video (too few segments, waiting for the end, act), revised
// labels, affordances remembered across videos by object type, and bad input dropped (not
// applied, logged with a count) while the component stays Active.
#include <afford_msgs/msg/ActivityEstimate.h>
#include <afford_msgs/msg/ActivityEstimatePubSubTypes.h>
#include <afford_msgs/msg/AssistiveTask.h>
#include <afford_msgs/msg/AssistiveTaskPubSubTypes.h>
#include <afford_msgs/msg/LabelUpdate.h>
#include <afford_msgs/msg/LabelUpdatePubSubTypes.h>
#include <afford_msgs/msg/Labels.h>
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <mutex>
#include <thread>

#include "afford_composition/component.hpp"
#include "afford_dataset/labels.hpp"
#include "afford_lifecycle/lifecycle_node.hpp"
#include "afford_runtime/executor.hpp"
#include "afford_test_support/wait_until.hpp"

using namespace std::chrono_literals;
using namespace afford;
namespace msg = afford_msgs::msg;

namespace {

constexpr int kDomain = 130;

int aff(const char* n) { return *dataset::affordance_index(n); }
int act(const char* n) { return *dataset::activity_index(n); }

std::shared_ptr<runtime::Context> make_context() {
  runtime::Context::Options o;
  o.domain_id = kDomain;
  return runtime::Context::create(std::move(o));
}

using afford::testing::wait_until;

struct Obj {
  std::uint32_t track;
  std::string type;
  int affordance;  // -1: send an unknown id as given by `raw`
  unsigned raw = 0;
  std::size_t scores = 0;
};

msg::LabelUpdate labels(const std::string& video, std::uint32_t segment, std::vector<Obj> objects,
                        bool is_final = false) {
  msg::LabelUpdate m;
  m.video_id(video);
  m.segments_observed(segment);
  m.new_segment(segment);
  m.is_final(is_final);
  msg::SegmentLabels s;
  s.segment().video_id(video);
  s.segment().index(segment);
  s.sub_activity(0);
  for (const auto& o : objects) {
    msg::ObjectAffordance a;
    a.track_id(o.track);
    a.object_type(o.type);
    a.affordance(static_cast<std::uint8_t>(o.affordance >= 0 ? o.affordance : o.raw));
    a.scores(std::vector<double>(o.scores, 0.0));
    s.objects().push_back(a);
  }
  m.segments().push_back(s);
  return m;
}

msg::ActivityEstimate estimate(const std::string& video, int activity, std::uint32_t segments,
                               bool is_final, double margin = 2.0) {
  msg::ActivityEstimate m;
  m.video_id(video);
  std::vector<double> scores(dataset::kNumActivities, -1.0);
  scores[activity] = -1.0 + margin;
  m.scores(scores);
  m.activity(static_cast<std::uint8_t>(activity));
  m.segments_observed(segments);
  m.is_final(is_final);
  return m;
}

const msg::ObjectConstraint* find_object(const msg::AssistiveTask& t, std::uint32_t track) {
  for (const auto& o : t.objects())
    if (o.track_id() == track) return &o;
  return nullptr;
}

std::string token(const msg::AssistiveTask& t) { return t.reason().substr(0, t.reason().find(':')); }

// The planner in one participant with its executor, a driver node in another.
class PlannerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    library_ = dlopen(AFFORD_PLANNER_LIBRARY, RTLD_NOW | RTLD_LOCAL);
    ASSERT_NE(library_, nullptr) << dlerror();
    const auto factory = composition::ComponentRegistry::instance().find("afford_components::Planner");
    ASSERT_TRUE(factory) << "afford_components::Planner not registered by " << AFFORD_PLANNER_LIBRARY;
    runtime::NodeOptions options;
    options.parameter_overrides["min_segments"] = runtime::ParameterValue(int64_t{2});
    options.parameter_overrides["min_margin"] = runtime::ParameterValue(0.5);
    planner_ = std::dynamic_pointer_cast<lifecycle::LifecycleNode>(factory(planner_ctx_, options));
    ASSERT_TRUE(planner_);
    ASSERT_EQ(planner_->configure().id, lifecycle::state::kInactive);
    ASSERT_EQ(planner_->activate().id, lifecycle::state::kActive);
    planner_exec_.add_node(planner_);
    planner_spin_ = std::thread([this] { planner_exec_.spin(); });

    driver_ = std::make_shared<runtime::Node>(driver_ctx_, "driver");
    labels_pub_ = driver_->create_publisher<msg::LabelUpdate>("labels", runtime::QoS(100));
    activity_pub_ = driver_->create_publisher<msg::ActivityEstimate>("activity", runtime::QoS(100));
    assist_sub_ = driver_->create_subscription<msg::AssistiveTask>(
        "assist", runtime::QoS(100),
        [this](const msg::AssistiveTask& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          received_.push_back(m);
        });
    driver_exec_.add_node(driver_);
    driver_spin_ = std::thread([this] { driver_exec_.spin(); });
    ASSERT_TRUE(wait_until([&] {
      return labels_pub_->subscription_count() > 0 && activity_pub_->subscription_count() > 0 &&
             assist_sub_->publisher_count() > 0;
    })) << "no DDS match between the driver and the planner";
  }
  void TearDown() override {
    planner_exec_.cancel();
    driver_exec_.cancel();
    if (planner_spin_.joinable()) planner_spin_.join();
    if (driver_spin_.joinable()) driver_spin_.join();
    planner_.reset();
    driver_.reset();
  }

  std::size_t received_count() {
    std::lock_guard<std::mutex> lock(mutex_);
    return received_.size();
  }
  // Publishes `e` and returns the planner's answer to it (the next AssistiveTask).
  msg::AssistiveTask ask(const msg::ActivityEstimate& e) {
    const std::size_t before = received_count();
    activity_pub_->publish(e);
    EXPECT_TRUE(wait_until([&] { return received_count() > before; }))
        << "no AssistiveTask for video " << e.video_id();
    std::lock_guard<std::mutex> lock(mutex_);
    return received_.empty() ? msg::AssistiveTask{} : received_.back();
  }
  // Labels and estimates travel on two topics, so the planner may see an estimate before labels
  // sent earlier: ask (not final) until the answer shows the labels arrived.
  msg::AssistiveTask ask_until(const msg::ActivityEstimate& e,
                               const std::function<bool(const msg::AssistiveTask&)>& arrived) {
    msg::AssistiveTask t;
    const auto until = std::chrono::steady_clock::now() + 10s;
    do {
      t = ask(e);
      if (arrived(t)) return t;
      std::this_thread::sleep_for(20ms);
    } while (std::chrono::steady_clock::now() < until);
    ADD_FAILURE() << "labels never reached the planner; last reason: " << t.reason();
    return t;
  }

  void* library_ = nullptr;
  std::shared_ptr<runtime::Context> planner_ctx_ = make_context(), driver_ctx_ = make_context();
  runtime::Executor planner_exec_{planner_ctx_, 2}, driver_exec_{driver_ctx_, 1};
  std::shared_ptr<lifecycle::LifecycleNode> planner_;
  std::shared_ptr<runtime::Node> driver_;
  std::shared_ptr<runtime::Publisher<msg::LabelUpdate>> labels_pub_;
  std::shared_ptr<runtime::Publisher<msg::ActivityEstimate>> activity_pub_;
  std::shared_ptr<runtime::Subscription<msg::AssistiveTask>> assist_sub_;
  std::thread planner_spin_, driver_spin_;
  std::mutex mutex_;
  std::vector<msg::AssistiveTask> received_;
};

}  // namespace

TEST_F(PlannerTest, HavingMealWaitsForTheEndThenClearsTheTable) {
  const int meal = act("having_meal");
  labels_pub_->publish(labels("v1", 1, {{0, "cup", aff("reachable")}, {1, "microwave", aff("openable")}}));
  auto t = ask_until(estimate("v1", meal, 1, false),
                     [](const msg::AssistiveTask& t) { return t.objects().size() == 2; });
  EXPECT_EQ(t.task(), msg::AssistiveTask_Constants::TASK_CLEAR_TABLE);
  EXPECT_EQ(t.activity(), meal);
  EXPECT_FALSE(t.act());
  EXPECT_EQ(token(t), "too_few_segments") << t.reason();  // min_segments = 2

  labels_pub_->publish(labels("v1", 2, {{0, "cup", aff("movable")}, {1, "microwave", aff("openable")}}));
  labels_pub_->publish(labels("v1", 3, {{0, "cup", aff("drinkable")}, {1, "microwave", aff("closeable")}}));
  t = ask_until(estimate("v1", meal, 3, false), [](const msg::AssistiveTask& t) {
    const auto* cup = find_object(t, 0);
    return cup && cup->keep_upright();
  });
  EXPECT_EQ(token(t), "waiting_for_end") << t.reason();
  EXPECT_FALSE(t.act());
  const auto* cup = find_object(t, 0);
  const auto* microwave = find_object(t, 1);
  ASSERT_TRUE(cup && microwave);
  EXPECT_TRUE(cup->movable());
  EXPECT_TRUE(cup->is_target());
  EXPECT_EQ(cup->object_type(), "cup");
  EXPECT_EQ(cup->affordances(), (std::vector<std::uint8_t>{std::uint8_t(aff("movable")),
                                                           std::uint8_t(aff("reachable")),
                                                           std::uint8_t(aff("drinkable"))}));
  EXPECT_FALSE(microwave->movable());
  EXPECT_FALSE(microwave->is_target());

  t = ask(estimate("v1", meal, 3, false, 0.2));  // margin below min_margin 0.5
  EXPECT_EQ(token(t), "not_confident") << t.reason();
  t = ask(estimate("v1", meal, 3, true));
  EXPECT_TRUE(t.act()) << t.reason();
  EXPECT_EQ(token(t), "act");
  EXPECT_TRUE(t.is_final());
  EXPECT_NE(t.reason().find("clear the table"), std::string::npos) << t.reason();
  EXPECT_EQ(t.description(), "clear the table");

  // Another video with a cup seen only reached: by type it is the cup seen moved and drunk from
  // (remember_across_videos); an object without a type keeps only its own labels.
  labels_pub_->publish(labels("v2", 1, {{0, "cup", aff("reachable")}, {1, "", aff("reachable")}}));
  t = ask_until(estimate("v2", act("stacking_objects"), 1, false),
                [](const msg::AssistiveTask& t) { return t.objects().size() == 2; });
  EXPECT_EQ(t.task(), msg::AssistiveTask_Constants::TASK_NONE);
  EXPECT_EQ(token(t), "no_response");
  EXPECT_TRUE(find_object(t, 0)->movable());
  EXPECT_TRUE(find_object(t, 0)->keep_upright());
  EXPECT_FALSE(find_object(t, 1)->movable());
}

TEST_F(PlannerTest, RevisedSegmentReplacesItsLabel) {
  labels_pub_->publish(labels("v3", 1, {{0, "bowl", aff("movable")}}));
  labels_pub_->publish(labels("v3", 1, {{0, "bowl", aff("reachable")}}));  // labeling revised it
  labels_pub_->publish(labels("v3", 2, {{0, "bowl", aff("pourto")}}));
  const auto t = ask_until(estimate("v3", act("having_meal"), 2, true), [](const msg::AssistiveTask& t) {
    const auto* bowl = find_object(t, 0);
    return bowl && bowl->keep_upright();
  });
  EXPECT_FALSE(find_object(t, 0)->movable());
  EXPECT_FALSE(t.act());
  EXPECT_EQ(token(t), "no_target") << t.reason();
}

TEST_F(PlannerTest, BadInputIsDroppedCountedAndLoggedAndTheComponentStaysActive) {
  ::testing::internal::CaptureStderr();
  labels_pub_->publish(labels("v4", 1, {{0, "plate", aff("reachable")}}));
  // Would make the plate movable, but its second object has no such affordance id: all dropped.
  labels_pub_->publish(labels("v4", 2, {{0, "plate", aff("movable")}, {1, "box", -1, 40}}));
  labels_pub_->publish(labels("v4", 3, {{0, "plate", aff("movable"), 0, 5}}));  // 5 scores, not 12
  labels_pub_->publish(labels("v4", 4, {{0, "plate", aff("pourto")}}));
  auto bad_scores = estimate("bad", act("having_meal"), 4, true);
  bad_scores.scores(std::vector<double>(3, 0.0));
  activity_pub_->publish(bad_scores);
  auto not_argmax = estimate("bad", act("having_meal"), 4, true);
  not_argmax.activity(static_cast<std::uint8_t>(act("making_cereal")));
  activity_pub_->publish(not_argmax);
  auto bad_id = estimate("bad", act("having_meal"), 4, true);
  bad_id.activity(77);
  activity_pub_->publish(bad_id);

  const auto t = ask_until(estimate("v4", act("having_meal"), 4, true), [](const msg::AssistiveTask& t) {
    const auto* plate = find_object(t, 0);
    return plate && plate->keep_upright();
  });
  const std::string log = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(t.objects().size(), 1u);  // the box came only in the dropped message
  EXPECT_FALSE(find_object(t, 0)->movable());
  EXPECT_EQ(token(t), "no_target") << t.reason();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& m : received_) EXPECT_NE(m.video_id(), "bad") << m.reason();
  }
  EXPECT_NE(log.find("affordance id 40 is not an affordance"), std::string::npos) << log;
  EXPECT_NE(log.find("5 affordance scores, expected 12"), std::string::npos) << log;
  EXPECT_NE(log.find("3 activity scores, expected 10"), std::string::npos) << log;
  EXPECT_NE(log.find("is not the argmax of its scores"), std::string::npos) << log;
  EXPECT_NE(log.find("activity id 77 is not an activity"), std::string::npos) << log;
  EXPECT_NE(log.find("(5 dropped so far)"), std::string::npos) << log;
  EXPECT_EQ(planner_->get_current_state().id, lifecycle::state::kActive);
}

TEST(PlannerParameters, BadParametersFailConfigure) {
  void* library = dlopen(AFFORD_PLANNER_LIBRARY, RTLD_NOW | RTLD_LOCAL);
  ASSERT_NE(library, nullptr) << dlerror();
  const auto factory = composition::ComponentRegistry::instance().find("afford_components::Planner");
  ASSERT_TRUE(factory);
  runtime::NodeOptions options;
  options.parameter_overrides["min_segments"] = runtime::ParameterValue(int64_t{-1});
  auto node = std::dynamic_pointer_cast<lifecycle::LifecycleNode>(factory(make_context(), options));
  ASSERT_TRUE(node);
  EXPECT_EQ(node->configure().id, lifecycle::state::kUnconfigured);
}
