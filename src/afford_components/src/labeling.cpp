#include "afford_components/labeling.hpp"

#include <afford_msgs/msg/LabelUpdatePubSubTypes.h>
#include <afford_msgs/msg/SegmentFeaturesPubSubTypes.h>

#include "afford_components/segment_messages.hpp"
#include "afford_learning/model/model_folder.hpp"
#include "afford_composition/component.hpp"

namespace afford_components {

namespace st = afford::streaming;
using afford::runtime::QoS;

afford::learning::MrfModel load_labeling_model(const std::filesystem::path& model) {
  if (model.empty())
    throw afford::learning::ModelError("<model>", "parameter `model` is empty: give a model folder written by "
                                                  "`afford train` (or a model file of `afford evaluate`)");
  // A folder is checked against its manifest (sizes, checksums, label maps): model_folder.hpp.
  return afford::learning::load_model_folder(model).model;
}

Labeling::Labeling(std::shared_ptr<afford::runtime::Context> ctx, const afford::runtime::NodeOptions& o)
    : PipelineComponent(std::move(ctx), "labeling", o) {
  declare_parameter<std::string>("model", "");
  declare_parameter<std::string>("engine", "exact");
  declare_parameter<int64_t>("window", 0);
  declare_parameter<double>("video_timeout", 60.0);
  pub_ = create_lifecycle_publisher<afford_msgs::msg::LabelUpdate>("labels", QoS().keep_all().reliable());
}

Labeling::~Labeling() { release_while_active(); }

LabelingCounts Labeling::counts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counts_;
}

Labeling::CallbackReturn Labeling::on_configure(const State&) {
  const std::string path = get_parameter_as<std::string>("model");
  st::LabelerOptions options;
  options.engine = get_parameter_as<std::string>("engine");
  options.window = static_cast<int>(get_parameter_as<int64_t>("window"));
  video_timeout_ = get_parameter_as<double>("video_timeout");
  try {
    auto model = std::make_shared<const st::LabelingModel>(load_labeling_model(path), options);
    std::lock_guard<std::mutex> lock(mutex_);
    labeler_ = std::make_unique<st::StreamLabeler>(model);
    wire_.clear();
    counts_ = {};
    const auto& m = model->model();
    get_logger().info("model " + path + ": " + m.options.name() + ", trained on " + m.segmentation + " (" +
                      std::to_string(m.training_videos.size()) + " videos), " + std::to_string(m.layout.max_objects) +
                      " object slots; engine " + options.engine + ", window " +
                      (options.window > 0 ? std::to_string(options.window) + " segments" : "whole video"));
  } catch (const std::exception& e) {
    return refuse(std::string("cannot label: ") + e.what());
  }
  return CallbackReturn::SUCCESS;
}

Labeling::CallbackReturn Labeling::on_activate(const State&) {
  inactive_logged_ = false;
  // Subscribed only while Active: a source waiting for subscribers (FeatureSource's
  // wait_for_subscribers) then starts only once segments will be labeled, whatever the bring-up
  // order.
  subscribe_while_active<afford_msgs::msg::SegmentFeatures>(
      "features", QoS().keep_all().reliable(), [this](const afford_msgs::msg::SegmentFeatures& m) { on_segment(m); });
  if (video_timeout_ > 0) run_while_active(std::chrono::milliseconds(500), [this] { drop_idle_videos(); });
  return CallbackReturn::SUCCESS;
}

Labeling::CallbackReturn Labeling::on_cleanup(const State&) {
  std::lock_guard<std::mutex> lock(mutex_);
  labeler_.reset();
  wire_.clear();
  return CallbackReturn::SUCCESS;
}

void Labeling::forget(const std::string& id) { wire_.erase(id); }

void Labeling::on_segment(const afford_msgs::msg::SegmentFeatures& message) {
  const auto received = std::chrono::steady_clock::now();
  std::lock_guard<std::mutex> lock(mutex_);
  if (!active() || !labeler_) {
    ++counts_.inactive;
    if (!inactive_logged_)
      get_logger().warn("segments arrive while the node is not Active: dropped (and counted)");
    inactive_logged_ = true;
    return;
  }
  std::string video = message.segment().video_id();
  try {
    auto r = from_message(message);
    auto update = labeler_->add(r.video_id, r.number, r.num_objects, r.layout, std::move(r.segment),
                                std::move(r.link), r.last, received);
    auto& wire = wire_[r.video_id];
    if (r.number == 1) wire = {{}, message.object_types()};
    wire.segments.push_back(message.segment());
    wire.segments.back().header(message.header());
    auto out = to_message(update, wire.segments, wire.object_types, message.occlusion());
    ++counts_.segments_labeled;
    if (update.is_final) {
      ++counts_.videos_finished;
      forget(r.video_id);
      get_logger().info("video " + r.video_id + ": " + std::to_string(update.segments_observed) +
                        " segments labeled, final");
    }
    out.latency_ms(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - received).count());
    pub_->publish(out);
  } catch (const st::StreamError& e) {
    count_drop(counts_.dropped, st::to_string(e.problem()), "a segment", e.what());
  } catch (const std::exception& e) {
    count_drop(counts_.dropped, "error", "video " + video + " segment " + std::to_string(message.segment().index()),
               e.what());
  }
}

void Labeling::drop_idle_videos() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!labeler_) return;
  const auto timeout = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(video_timeout_));
  for (const auto& a : labeler_->drop_idle(std::chrono::steady_clock::now(), timeout)) {
    ++counts_.videos_abandoned;
    forget(a.video_id);
    get_logger().warn("video " + a.video_id + ": no segment for " + std::to_string(a.idle_seconds) +
                      " s after segment " + std::to_string(a.segments_observed) +
                      " and no last segment; its state is dropped (the labels published stand, never final)");
  }
}

}  // namespace afford_components

AFFORD_COMPONENT_REGISTER_NODE(afford_components::Labeling)
