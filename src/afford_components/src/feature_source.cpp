#include "afford_components/feature_source.hpp"

#include <afford_msgs/msg/SegmentFeaturesPubSubTypes.h>
#include <std_msgs/msg/BoolPubSubTypes.h>

#include <filesystem>

#include "afford_components/segment_messages.hpp"
#include "afford_composition/component.hpp"
#include "afford_dataset/error.hpp"
#include "afford_dataset/mat_file.hpp"

namespace afford_components {

namespace fs = std::filesystem;
using afford::runtime::QoS;
using namespace std::chrono_literals;

FeatureSource::FeatureSource(std::shared_ptr<afford::runtime::Context> ctx,
                             const afford::runtime::NodeOptions& o)
    : PipelineComponent(std::move(ctx), "feature_source", o) {
  declare_parameter<std::string>("features_folder", "../shared/cad120/features/groundtruth");
  declare_parameter<std::string>("folds_folder", "../shared/cad120/folds");
  declare_parameter<std::string>("annotations_folder", "../shared/cad120/annotations");
  declare_parameter<std::vector<std::string>>("videos", {});
  declare_parameter<int64_t>("subject", 0);
  declare_parameter<double>("rate", 1.0);
  declare_parameter<std::string>("segmentation", "");
  declare_parameter<int64_t>("wait_for_subscribers", 1);
  declare_parameter<double>("subscriber_grace", 0.5);
  features_pub_ = create_lifecycle_publisher<afford_msgs::msg::SegmentFeatures>(
      "features", QoS().keep_all().reliable());
  end_pub_ = create_lifecycle_publisher<std_msgs::msg::Bool>("stream_end",
                                                             QoS(1).reliable().transient_local());
}

FeatureSource::~FeatureSource() { release_while_active(); }

FeatureSource::CallbackReturn FeatureSource::on_configure(const State&) {
  const fs::path features = get_parameter_as<std::string>("features_folder");
  const fs::path folds = get_parameter_as<std::string>("folds_folder");
  const fs::path annotations = get_parameter_as<std::string>("annotations_folder");
  rate_ = get_parameter_as<double>("rate");
  wait_for_subscribers_ = get_parameter_as<int64_t>("wait_for_subscribers");
  subscriber_grace_ = get_parameter_as<double>("subscriber_grace");
  segmentation_ = get_parameter_as<std::string>("segmentation");
  if (subscriber_grace_ < 0)
    return refuse("subscriber_grace " + std::to_string(subscriber_grace_) + " is negative (seconds)");
  if (rate_ < 0)
    return refuse("rate " + std::to_string(rate_) + " is negative (1 = the recording's pace, 0 = as fast as taken)");
  if (segmentation_.empty()) {
    const auto folder = fs::is_directory(features) ? features : features.parent_path();
    segmentation_ = fs::absolute(folder).lexically_normal().filename().string();
    if (segmentation_.empty()) segmentation_ = fs::absolute(folder).lexically_normal().parent_path().filename().string();
  }
  afford::streaming::PlanRequest request;
  request.video_ids = get_parameter_as<std::vector<std::string>>("videos");
  request.subject = static_cast<int>(get_parameter_as<int64_t>("subject"));
  request.folds_folder = folds;
  request.annotated_segmentation = segmentation_ == "groundtruth";
  try {
    if (!fs::exists(features)) throw afford::dataset::Error(features.string(), "", "no such features folder or file");
    data_ = afford::dataset::read_features(features);
    labels_ = {};
    if (fs::exists(annotations)) {
      labels_ = afford::dataset::read_label_files(annotations);
      request.labels = &labels_;
    } else {
      get_logger().warn("no label files at " + annotations.string() + ": frames unknown, 30 frames a segment");
    }
    plan_ = afford::streaming::make_plan(*data_, request);
  } catch (const std::exception& e) {
    get_logger().error(std::string("cannot plan the stream: ") + e.what());
    data_.reset();
    plan_.reset();
    return CallbackReturn::FAILURE;
  }
  for (const auto& note : plan_->notes) get_logger().info(note);
  get_logger().info("planned " + std::to_string(plan_->videos.size()) + " videos, " +
                    std::to_string(plan_->num_segments()) + " segments of " + data_->source + " (" +
                    segmentation_ + "), rate " + (rate_ > 0 ? std::to_string(rate_) : "as fast as taken"));
  rewind();
  return CallbackReturn::SUCCESS;
}

void FeatureSource::rewind() {
  next_video_ = next_segment_ = published_ = 0;
  played_seconds_ = 0;
  finished_ = waiting_logged_ = false;
  stamp_base_.reset();
  gate_.reset(wait_for_subscribers_ > 0 ? subscriber_grace_ : 0);
}

FeatureSource::CallbackReturn FeatureSource::on_activate(const State&) {
  // The pace continues from the stream time already played.
  anchor_ = std::chrono::steady_clock::now() -
            std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                std::chrono::duration<double>(rate_ > 0 ? played_seconds_ / rate_ : 0));
  if (!stamp_base_) stamp_base_ = std::chrono::system_clock::now();
  run_while_active(2ms, [this] { tick(); });
  return CallbackReturn::SUCCESS;
}

FeatureSource::CallbackReturn FeatureSource::on_cleanup(const State&) {
  plan_.reset();
  data_.reset();
  labels_ = {};
  rewind();
  return CallbackReturn::SUCCESS;
}

double FeatureSource::due_seconds() const {
  return plan_->videos[next_video_].segments[next_segment_].due_seconds;
}

void FeatureSource::tick() {
  if (finished_ || !plan_) return;
  const bool enough = features_pub_->subscription_count() >=
                      static_cast<std::size_t>(std::max<int64_t>(0, wait_for_subscribers_));
  if (!gate_.open(enough)) {
    if (!waiting_logged_) get_logger().info("waiting for " + std::to_string(wait_for_subscribers_) + " subscriber(s) of features");
    waiting_logged_ = true;
    // The pace starts when the consumers are there.
    anchor_ = std::chrono::steady_clock::now() -
              std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                  std::chrono::duration<double>(rate_ > 0 ? played_seconds_ / rate_ : 0));
    return;
  }
  // A bounded batch per tick keeps the executor free for lifecycle requests at rate 0.
  for (int batch = 0; batch < 64 && next_video_ < plan_->videos.size(); ++batch) {
    if (rate_ > 0) {
      const auto due = anchor_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                     std::chrono::duration<double>(due_seconds() / rate_));
      if (std::chrono::steady_clock::now() < due) return;
    }
    if (!publish_next()) return;
  }
  if (next_video_ < plan_->videos.size()) return;
  std_msgs::msg::Bool end;
  end.data(true);
  end_pub_->publish(end);
  finished_ = true;
  get_logger().info("stream over: " + std::to_string(published_) + " segments of " +
                    std::to_string(plan_->videos.size()) + " videos published");
}

bool FeatureSource::publish_next() {
  const auto& pv = plan_->videos[next_video_];
  const auto& ps = pv.segments[next_segment_];
  SegmentContext context;
  context.segmentation = segmentation_;
  if (const auto* l = labels_.find(pv.video->id)) context.object_types = l->object_types;
  // The stamp: the segment's last frame on a clock that starts with the stream.
  const auto at = *stamp_base_ + std::chrono::duration_cast<std::chrono::system_clock::duration>(
                                     std::chrono::duration<double>(ps.due_seconds));
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(at.time_since_epoch()).count();
  context.stamp.sec(static_cast<int32_t>(ns / 1000000000));
  context.stamp.nanosec(static_cast<uint32_t>(ns % 1000000000));
  const auto message = to_message(*pv.video, ps, data_->layout, context);
  if (!features_pub_->publish(message)) {
    get_logger().warn("video " + pv.video->id + " segment " + std::to_string(ps.index + 1) +
                      ": the writer refused it (history full?); retrying");
    return false;
  }
  ++published_;
  played_seconds_ = ps.due_seconds;
  if (++next_segment_ == pv.segments.size()) {
    get_logger().info("video " + pv.video->id + " (" + std::to_string(next_video_ + 1) + "/" +
                      std::to_string(plan_->videos.size()) + "): " + std::to_string(pv.segments.size()) +
                      " segments published");
    next_segment_ = 0;
    ++next_video_;
  }
  return true;
}

}  // namespace afford_components

AFFORD_COMPONENT_REGISTER_NODE(afford_components::FeatureSource)
