// afford_components::Activity: the high-level activity of each video so far.
//
// Parameters: `model` (the model file the labeling component loads; its activity classifier),
// `max_videos` (videos remembered at once, default 256: the least recently updated is forgotten
// beyond it, so a stream of videos that never end cannot grow without bound).
// Subscribes `labels` (afford_msgs/LabelUpdate), keeps each video's current labeling (new and
// changed segments applied, afford_assist/streamed_labeling.hpp) and publishes `activity`
// (afford_msgs/ActivityEstimate) after every update: the activity and per-class SVM scores of the
// labels so far, is_final with the video's last segment, when the activity is exactly offline
// learning::classify_activity on the same labels (afford_assist/activity_estimate.hpp).
// An update it cannot use (another segment than the next, labels out of range, a wrong object
// count, bad occlusion features) is dropped, counted and logged, and the node stays Active.
#include <afford_msgs/msg/ActivityEstimate.h>
#include <afford_msgs/msg/ActivityEstimatePubSubTypes.h>
#include <afford_msgs/msg/LabelUpdate.h>
#include <afford_msgs/msg/LabelUpdatePubSubTypes.h>

#include <list>
#include <map>
#include <optional>

#include "afford_assist/activity_estimate.hpp"
#include "afford_assist/msg_conversions.hpp"
#include "afford_assist/streamed_labeling.hpp"
#include "afford_composition/component.hpp"
#include "afford_components/pipeline_component.hpp"

namespace afford_components {

using LabelUpdate = afford_msgs::msg::LabelUpdate;
using ActivityEstimate = afford_msgs::msg::ActivityEstimate;

class Activity : public PipelineComponent {
 public:
  Activity(std::shared_ptr<afford::runtime::Context> ctx, const afford::runtime::NodeOptions& o)
      : PipelineComponent(std::move(ctx), "activity", o) {
    model_path_ = declare_parameter<std::string>("model", "");
    max_videos_ = declare_parameter<int64_t>("max_videos", 256);
  }

 protected:
  CallbackReturn on_configure(const State&) override {
    if (model_path_.empty()) return refuse("parameter 'model' is empty: give the model file the labeling stage loads");
    if (max_videos_ < 1)
      return refuse("parameter 'max_videos' must be at least 1, not " + std::to_string(max_videos_));
    try {
      classifier_ = afford::assist::load_activity_classifier(model_path_);
    } catch (const std::exception& e) {
      return refuse(std::string("cannot use the model: ") + e.what());
    }
    pub_ = create_lifecycle_publisher<ActivityEstimate>("activity", afford::runtime::QoS(100));
    sub_ = create_subscription<LabelUpdate>(
        "labels", afford::runtime::QoS(100), [this](const LabelUpdate& m) { on_labels(m); });
    get_logger().info("activity classifier of " + model_path_ + " (features " +
                      classifier_->features.describe() + ")");
    return CallbackReturn::SUCCESS;
  }
  CallbackReturn on_cleanup(const State&) override {
    sub_.reset();
    pub_.reset();
    classifier_.reset();
    videos_.clear();
    recency_.clear();
    return CallbackReturn::SUCCESS;
  }

 private:
  struct Video {
    afford::assist::StreamedLabeling labels;
    std::list<std::string>::iterator recency;
  };

  void on_labels(const LabelUpdate& m) {
    // Updates count only while Active (a subscription has no lifecycle of its own).
    if (!active() || !classifier_) return;
    try {
      auto update = afford::assist::view_of(m);
      // Applied to a copy: a refused update leaves the video (or its absence) as it was.
      const auto known = videos_.find(update.video_id);
      afford::assist::StreamedLabeling next =
          known != videos_.end() ? known->second.labels : afford::assist::StreamedLabeling(update.video_id);
      next.apply(update);
      const auto est = afford::assist::estimate_activity(*classifier_, next.current(), next.occlusion());
      Video& v = video(update.video_id);
      v.labels = std::move(next);
      ActivityEstimate out;
      out.header(m.header());
      out.video_id(m.video_id());
      out.activity(est.activity < 0 ? afford::assist::kUnknownLabel : static_cast<uint8_t>(est.activity));
      out.scores(est.scores);
      out.segments_observed(static_cast<uint32_t>(v.labels.segments()));
      out.is_final(v.labels.is_final());
      pub_->publish(out);
    } catch (const std::exception& e) {
      count_drop(dropped_, "unusable",
                 "labels of video '" + m.video_id() + "' (segment " + std::to_string(m.new_segment()) + ")", e.what());
    }
  }

  // The video's state (created if new), now the most recently used; forgets the least recently
  // used beyond max_videos.
  Video& video(const std::string& id) {
    auto it = videos_.find(id);
    if (it != videos_.end()) {
      recency_.splice(recency_.begin(), recency_, it->second.recency);
      return it->second;
    }
    if (static_cast<int64_t>(videos_.size()) >= max_videos_) {
      const std::string& oldest = recency_.back();
      get_logger().warn("forgetting video '" + oldest + "' (" +
                        std::to_string(videos_.at(oldest).labels.segments()) +
                        " segments, " + (videos_.at(oldest).labels.is_final() ? "ended" : "never ended") +
                        "): more than max_videos = " + std::to_string(max_videos_) + " videos");
      videos_.erase(oldest);
      recency_.pop_back();
    }
    recency_.push_front(id);
    return videos_.emplace(id, Video{afford::assist::StreamedLabeling(id), recency_.begin()}).first->second;
  }

  std::string model_path_;
  int64_t max_videos_ = 256;
  std::optional<afford::learning::ActivityClassifier> classifier_;
  std::map<std::string, Video> videos_;
  std::list<std::string> recency_;  // most recent first
  DropCounts dropped_;
  std::shared_ptr<afford::lifecycle::LifecyclePublisher<ActivityEstimate>> pub_;
  std::shared_ptr<afford::runtime::Subscription<LabelUpdate>> sub_;
};

}  // namespace afford_components

AFFORD_COMPONENT_REGISTER_NODE(afford_components::Activity)
