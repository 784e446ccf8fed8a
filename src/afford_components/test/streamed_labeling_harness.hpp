// Runs the real-features path through real DDS in this process: FeatureSource and Labeling on a
// multi-threaded executor, a third node collecting every LabelUpdate and stream_end, until the
// stream is over and every video's final update has arrived.
#pragma once

#include <afford_msgs/msg/LabelUpdatePubSubTypes.h>
#include <std_msgs/msg/BoolPubSubTypes.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <mutex>
#include <set>
#include <thread>

#include "afford_components/feature_source.hpp"
#include "afford_components/labeling.hpp"
#include "afford_components/segment_messages.hpp"
#include "afford_runtime/executor.hpp"

namespace afford_components::test {

struct StreamRun {
  std::vector<afford_msgs::msg::LabelUpdate> updates;   // in arrival order
  std::set<std::string> finished;                       // videos whose final update arrived
  bool stream_end = false;
  LabelingCounts counts;
  std::size_t published = 0;                            // segments the source published
};

struct StreamSetup {
  int domain = 110;
  std::filesystem::path model, features, folds, annotations;
  int subject = 0;
  double rate = 0;
  int window = 0;
  std::size_t expected_videos = 31;
  std::chrono::seconds timeout{300};
};

inline StreamRun run_stream(const StreamSetup& s) {
  using namespace std::chrono_literals;
  afford::runtime::Context::Options co;
  co.domain_id = s.domain;
  auto ctx = afford::runtime::Context::create(co);
  const std::string ns = "/stream_test_" + std::to_string(::getpid());

  afford::runtime::NodeOptions lo;
  lo.name_space = ns;
  lo.parameter_overrides = {{"model", s.model.string()}, {"window", int64_t{s.window}}};
  auto labeling = std::make_shared<Labeling>(ctx, lo);
  afford::runtime::NodeOptions so;
  so.name_space = ns;
  so.parameter_overrides = {{"features_folder", s.features.string()},
                            {"folds_folder", s.folds.string()},
                            {"annotations_folder", s.annotations.string()},
                            {"subject", int64_t{s.subject}},
                            {"rate", s.rate}};
  auto source = std::make_shared<FeatureSource>(ctx, so);

  StreamRun run;
  std::mutex mutex;
  afford::runtime::NodeOptions co_options;
  co_options.name_space = ns;
  auto collector = std::make_shared<afford::runtime::Node>(ctx, "collector", co_options);
  afford::runtime::SubscriptionOptions listener;
  listener.on_listener_thread = true;
  auto labels = collector->create_subscription<afford_msgs::msg::LabelUpdate>(
      "labels", afford::runtime::QoS().keep_all().reliable(),
      [&](const afford_msgs::msg::LabelUpdate& u) {
        std::lock_guard<std::mutex> lock(mutex);
        run.updates.push_back(u);
        if (u.is_final()) run.finished.insert(u.video_id());
      },
      listener);
  auto end = collector->create_subscription<std_msgs::msg::Bool>(
      "stream_end", afford::runtime::QoS(1).reliable().transient_local(),
      [&](const std_msgs::msg::Bool& b) {
        std::lock_guard<std::mutex> lock(mutex);
        run.stream_end = run.stream_end || b.data();
      },
      listener);

  afford::runtime::Executor executor(ctx, 2);
  executor.add_node(labeling);
  executor.add_node(source);
  std::thread spinner([&] { executor.spin(); });
  const bool up = labeling->configure().id == afford::lifecycle::state::kInactive &&
                  labeling->activate().id == afford::lifecycle::state::kActive &&
                  source->configure().id == afford::lifecycle::state::kInactive &&
                  source->activate().id == afford::lifecycle::state::kActive;
  const auto until = std::chrono::steady_clock::now() + s.timeout;
  while (up && std::chrono::steady_clock::now() < until) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (run.stream_end && run.finished.size() >= s.expected_videos) break;
    }
    std::this_thread::sleep_for(20ms);
  }
  executor.cancel();
  spinner.join();
  std::lock_guard<std::mutex> lock(mutex);
  run.counts = labeling->counts();
  run.published = source->segments_published();
  ctx->shutdown("test over");
  return run;
}

// The labels a subscriber holds after applying the updates of `video` in order ([segment]).
struct HeldLabels {
  std::vector<int> sub_activity;
  std::vector<std::vector<int>> affordance;
};
inline HeldLabels held_labels(const std::vector<afford_msgs::msg::LabelUpdate>& updates, const std::string& video) {
  HeldLabels h;
  for (const auto& u : updates) {
    if (u.video_id() != video) continue;
    h.sub_activity.resize(u.segments_observed(), -2);
    h.affordance.resize(u.segments_observed());
    for (const auto& s : u.segments()) {
      const auto k = s.segment().index() - 1;
      h.sub_activity.at(k) = label_from_wire(s.sub_activity());
      h.affordance.at(k).clear();
      for (const auto& o : s.objects()) h.affordance.at(k).push_back(label_from_wire(o.affordance()));
    }
  }
  return h;
}

inline double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const auto k = static_cast<std::size_t>(p * (v.size() - 1) + 0.5);
  return v[std::min(k, v.size() - 1)];
}

}  // namespace afford_components::test
