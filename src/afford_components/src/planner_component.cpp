// afford_components::Planner: the assistive planning stage as a lifecycle component. It keeps the
// affordance labels of every object from `labels` (afford_msgs/LabelUpdate: new and revised
// segments) and, after every `activity` estimate (afford_msgs/ActivityEstimate), publishes on
// `assist` (afford_msgs/AssistiveTask) the task the activity calls for, each object's
// manipulation constraint and whether to act now and why. The decision is afford_planning's
// plan(); this file only adapts topics, parameters and the lifecycle.
//
// Parameters (read on configure):
//   min_margin (double)  act only when the top activity score beats the runner-up by this much
//   min_segments (int)   act only after this many labeled segments
//   remember_across_videos (bool, default true)  an object's affordances aggregate over every
//       video with an object of its type (the paper's "multiple observations": the same objects
//       used in several activities); false: over its own video only
//   max_videos (int)     videos whose per-object state is kept; the oldest finished ones go first
// AssistiveTask.reason is "<reason>: <sentence>", <reason> one of afford_planning's reason_name()
// tokens (act, activity_unknown, no_response, not_confident, too_few_segments, waiting_for_end,
// no_target), so a caller can branch on the token and a person can read the rest.
// Bad input (unknown label ids, score vectors of the wrong length, an activity that is not the
// argmax of its scores, an empty video id) is dropped whole, counted and logged; the component
// stays Active.
#include <afford_msgs/msg/ActivityEstimate.h>
#include <afford_msgs/msg/ActivityEstimatePubSubTypes.h>
#include <afford_msgs/msg/AssistiveTask.h>
#include <afford_msgs/msg/AssistiveTaskPubSubTypes.h>
#include <afford_msgs/msg/LabelUpdate.h>
#include <afford_msgs/msg/LabelUpdatePubSubTypes.h>
#include <afford_msgs/msg/Labels.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>

#include "afford_composition/component.hpp"
#include "afford_dataset/labels.hpp"
#include "afford_components/pipeline_component.hpp"
#include "afford_planning/affordance_memory.hpp"
#include "afford_planning/planner.hpp"

namespace afford_components {

namespace planning = afford::planning;
namespace msg = afford_msgs::msg;

namespace {

constexpr std::uint8_t kUnknown = msg::Labels_Constants::UNKNOWN;

bool valid_label(unsigned id, int count) {
  return id == kUnknown || static_cast<int>(id) < count;
}

bool finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

// Why a LabelUpdate cannot be used, or nullopt.
std::optional<std::string> label_problem(const msg::LabelUpdate& m) {
  using afford::dataset::kNumAffordances;
  using afford::dataset::kNumSubActivities;
  if (m.video_id().empty()) return "empty video_id";
  for (const auto& s : m.segments()) {
    const std::string where = "segment " + std::to_string(s.segment().index());
    if (s.segment().index() == 0) return "segment index 0 (indices are 1-based)";
    if (!valid_label(s.sub_activity(), kNumSubActivities))
      return where + ": sub-activity id " + std::to_string(s.sub_activity()) +
             " is not a sub-activity (0.." + std::to_string(kNumSubActivities - 1) +
             " or 255 unknown)";
    if (!s.sub_activity_scores().empty() &&
        s.sub_activity_scores().size() != static_cast<std::size_t>(kNumSubActivities))
      return where + ": " + std::to_string(s.sub_activity_scores().size()) +
             " sub-activity scores, expected " + std::to_string(kNumSubActivities);
    for (const auto& o : s.objects()) {
      const std::string object = where + " object " + std::to_string(o.track_id());
      if (!valid_label(o.affordance(), kNumAffordances))
        return object + ": affordance id " + std::to_string(o.affordance()) +
               " is not an affordance (0.." + std::to_string(kNumAffordances - 1) +
               " or 255 unknown)";
      if (!o.scores().empty() && o.scores().size() != static_cast<std::size_t>(kNumAffordances))
        return object + ": " + std::to_string(o.scores().size()) + " affordance scores, expected " +
               std::to_string(kNumAffordances);
      if (!finite(o.scores())) return object + ": an affordance score is not finite";
    }
  }
  return std::nullopt;
}

std::optional<std::string> activity_problem(const msg::ActivityEstimate& m) {
  using afford::dataset::kNumActivities;
  if (m.video_id().empty()) return "empty video_id";
  const auto& s = m.scores();
  if (!s.empty() && s.size() != static_cast<std::size_t>(kNumActivities))
    return std::to_string(s.size()) + " activity scores, expected " + std::to_string(kNumActivities);
  if (!finite(s)) return "an activity score is not finite";
  if (!valid_label(m.activity(), kNumActivities))
    return "activity id " + std::to_string(m.activity()) + " is not an activity (0.." +
           std::to_string(kNumActivities - 1) + " or 255 unknown)";
  if (s.empty() != (m.activity() == kUnknown))
    return s.empty() ? "an activity without scores" : "scores with activity unknown";
  if (!s.empty()) {
    std::size_t best = 0;  // ties to the lower id, as the activity SVM's predict
    for (std::size_t a = 1; a < s.size(); ++a)
      if (s[a] > s[best]) best = a;
    if (best != m.activity())
      return "activity " + std::to_string(m.activity()) + " is not the argmax of its scores (" +
             std::to_string(best) + ")";
  }
  return std::nullopt;
}

}  // namespace

class Planner : public PipelineComponent {
 public:
  Planner(std::shared_ptr<afford::runtime::Context> ctx, const afford::runtime::NodeOptions& o)
      : PipelineComponent(std::move(ctx), "planner", o) {
    const planning::DecisionOptions defaults;
    afford::runtime::ParameterDescriptor d;
    d.description = "act only when the top activity score beats the runner-up by this much";
    declare_parameter<double>("min_margin", defaults.min_margin, d);
    d.description = "act only after this many labeled segments of the video";
    declare_parameter<int64_t>("min_segments", defaults.min_segments, d);
    d.description = "aggregate an object's affordances over every video with its object type";
    declare_parameter<bool>("remember_across_videos", true, d);
    d.description = "videos whose per-object state is kept (oldest finished dropped first)";
    declare_parameter<int64_t>("max_videos", 32, d);
  }

 protected:
  CallbackReturn on_configure(const State&) override {
    options_.min_margin = get_parameter_as<double>("min_margin");
    const auto min_segments = get_parameter_as<int64_t>("min_segments");
    remember_across_videos_ = get_parameter_as<bool>("remember_across_videos");
    max_videos_ = get_parameter_as<int64_t>("max_videos");
    if (!std::isfinite(options_.min_margin) || min_segments < 0 || max_videos_ < 1)
      return refuse("planner: bad parameters: min_margin must be finite, min_segments >= 0, max_videos >= 1");
    options_.min_segments = static_cast<int>(min_segments);
    const afford::runtime::QoS qos(100);
    assist_ = create_lifecycle_publisher<msg::AssistiveTask>("assist", qos);
    labels_sub_ = create_subscription<msg::LabelUpdate>(
        "labels", qos,
        [this](const msg::LabelUpdate& m) {
          if (active()) on_labels(m);
        });
    activity_sub_ = create_subscription<msg::ActivityEstimate>(
        "activity", qos,
        [this](const msg::ActivityEstimate& m) {
          if (active()) on_activity(m);
        });
    return CallbackReturn::SUCCESS;
  }
  CallbackReturn on_cleanup(const State&) override {
    release();
    return CallbackReturn::SUCCESS;
  }
  CallbackReturn on_shutdown(const State&) override {
    release();
    return CallbackReturn::SUCCESS;
  }

 private:
  struct VideoState {
    std::map<std::uint32_t, std::string> objects;  // track id -> type (last non-empty seen)
    std::uint32_t segments_observed = 0;
    bool finished = false;
  };

  void release() {
    labels_sub_.reset();
    activity_sub_.reset();
    assist_.reset();
    std::lock_guard<std::mutex> lock(mutex_);
    videos_.clear();
    order_.clear();
    per_video_.clear();
    per_type_.clear();
  }

  static std::string object_key(const std::string& video, std::uint32_t track) {
    return video + "#" + std::to_string(track);
  }

  void drop(const std::string& what, const std::string& video, const std::string& problem) {
    count_drop(dropped_, "malformed " + what, what + " for video '" + video + "'", problem);
  }

  VideoState& video(const std::string& id) {
    auto it = videos_.find(id);
    if (it != videos_.end()) return it->second;
    order_.push_back(id);
    return videos_[id];
  }

  // Keeps at most max_videos_ videos, dropping finished ones, oldest first (never a running one).
  void prune() {
    for (auto it = order_.begin();
         static_cast<int64_t>(videos_.size()) > max_videos_ && it != order_.end();) {
      if (!videos_[*it].finished) {
        ++it;
        continue;
      }
      per_video_.forget_video(*it);
      videos_.erase(*it);
      it = order_.erase(it);
    }
  }

  void on_labels(const msg::LabelUpdate& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (const auto problem = label_problem(m)) return drop("LabelUpdate", m.video_id(), *problem);
    auto& v = video(m.video_id());
    v.segments_observed = std::max(v.segments_observed, m.segments_observed());
    for (const auto& s : m.segments()) {
      const int segment = static_cast<int>(s.segment().index()) - 1;
      for (const auto& o : s.objects()) {
        if (!o.object_type().empty()) v.objects[o.track_id()] = o.object_type();
        else v.objects.emplace(o.track_id(), std::string());
        if (o.affordance() == kUnknown) continue;
        per_video_.record(object_key(m.video_id(), o.track_id()), m.video_id(), segment,
                          o.affordance());
        const auto& type = v.objects[o.track_id()];
        if (!type.empty())
          per_type_.record(type, object_key(m.video_id(), o.track_id()), segment, o.affordance());
      }
    }
  }

  void on_activity(const msg::ActivityEstimate& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (const auto problem = activity_problem(m))
      return drop("ActivityEstimate", m.video_id(), *problem);
    auto& v = video(m.video_id());
    std::vector<planning::ObjectView> objects;
    for (const auto& [track, type] : v.objects) {
      planning::ObjectView o;
      o.track_id = track;
      o.object_type = type;
      o.affordances = remember_across_videos_ && !type.empty()
                          ? per_type_.tally(type)
                          : per_video_.tally(object_key(m.video_id(), track));
      objects.push_back(std::move(o));
    }
    const auto p = planning::plan(
        {m.scores(), static_cast<int>(m.segments_observed()), m.is_final()}, objects, options_);

    msg::AssistiveTask out;
    out.header(m.header());
    out.video_id(m.video_id());
    out.task(static_cast<std::uint8_t>(p.task));
    out.description(std::string(planning::task_description(p.task)));
    out.activity(p.activity >= 0 ? static_cast<std::uint8_t>(p.activity) : kUnknown);
    out.activity_score(p.activity_score);
    out.act(p.act);
    out.reason(std::string(planning::reason_name(p.reason)) + ": " + p.explanation);
    out.segments_observed(m.segments_observed());
    out.is_final(m.is_final());
    for (const auto& o : p.objects) {
      msg::ObjectConstraint c;
      c.track_id(o.track_id);
      c.object_type(o.object_type);
      for (int a : o.affordances) c.affordances().push_back(static_cast<std::uint8_t>(a));
      c.movable(o.constraint.movable);
      c.keep_upright(o.constraint.keep_upright);
      c.is_target(o.is_target);
      out.objects().push_back(std::move(c));
    }
    assist_->publish(out);
    if (p.act && !acted_.count(m.video_id())) {
      acted_.insert(m.video_id());
      get_logger().info("planner: video '" + m.video_id() + "': " + p.explanation);
    }
    if (m.is_final()) {
      v.finished = true;
      acted_.erase(m.video_id());
      prune();
    }
  }

  planning::DecisionOptions options_;
  bool remember_across_videos_ = true;
  int64_t max_videos_ = 32;
  std::shared_ptr<afford::lifecycle::LifecyclePublisher<msg::AssistiveTask>> assist_;
  std::shared_ptr<afford::runtime::Subscription<msg::LabelUpdate>> labels_sub_;
  std::shared_ptr<afford::runtime::Subscription<msg::ActivityEstimate>> activity_sub_;

  std::mutex mutex_;  // the executor may run the two callbacks on different threads
  std::map<std::string, VideoState> videos_;
  std::deque<std::string> order_;            // videos, first seen first
  planning::AffordanceMemory per_video_;     // key video#track
  planning::AffordanceMemory per_type_;      // key object type; observations video#track
  std::set<std::string> acted_;              // videos whose decision to act was logged
  DropCounts dropped_;
};

}  // namespace afford_components

AFFORD_COMPONENT_REGISTER_NODE(afford_components::Planner)
