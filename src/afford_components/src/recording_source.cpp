#include "afford_components/recording_source.hpp"

#include <afford_msgs/msg/ObjectTrackArrayPubSubTypes.h>
#include <afford_msgs/msg/SkeletonPubSubTypes.h>
#include <rosgraph_msgs/msg/ClockPubSubTypes.h>
#include <sensor_msgs/msg/CameraInfoPubSubTypes.h>
#include <sensor_msgs/msg/ImagePubSubTypes.h>
#include <std_msgs/msg/BoolPubSubTypes.h>
#include <afford_msgs/msg/TemporalSegmentPubSubTypes.h>

#include "afford_components/recording_messages.hpp"
#include "afford_composition/component.hpp"

namespace afford_components {

using afford::runtime::QoS;
using namespace std::chrono_literals;

RecordingSource::RecordingSource(std::shared_ptr<afford::runtime::Context> ctx,
                                 const afford::runtime::NodeOptions& o)
    : PipelineComponent(std::move(ctx), "recording_source", o) {
  declare_parameter<std::string>("recordings_folder", "recordings");
  declare_parameter<std::vector<std::string>>("videos", {});
  declare_parameter<double>("rate", 1.0);
  declare_parameter<int64_t>("wait_for_subscribers", 1);
  declare_parameter<std::string>("wait_for_topic", "");
  declare_parameter<int64_t>("wait_for_topic_subscribers", 0);
  declare_parameter<double>("subscriber_grace", 0.5);
  declare_parameter<std::string>("frame_id", "camera_color_optical_frame");
  declare_parameter<bool>("publish_object_tracks", true);
  declare_parameter<std::string>("pace_topic", "");
  declare_parameter<int64_t>("max_frames_ahead", 8);
  declare_parameter<int64_t>("decode_ahead", 8);
  color_pub_ = create_lifecycle_publisher<sensor_msgs::msg::Image>("camera/color/image_raw", QoS::sensor_data());
  depth_pub_ = create_lifecycle_publisher<sensor_msgs::msg::Image>("camera/depth/image_raw", QoS::sensor_data());
  info_pub_ = create_lifecycle_publisher<sensor_msgs::msg::CameraInfo>("camera/color/camera_info", QoS::sensor_data());
  skeleton_pub_ = create_lifecycle_publisher<afford_msgs::msg::Skeleton>("skeleton", QoS().keep_all().reliable());
  tracks_pub_ = make_tracks_publisher();
  video_end_pub_ = create_lifecycle_publisher<afford_msgs::msg::TemporalSegment>("video_end", QoS().keep_all().reliable());
  clock_pub_ = create_lifecycle_publisher<rosgraph_msgs::msg::Clock>("/clock", QoS(10).reliable());
  end_pub_ = create_lifecycle_publisher<std_msgs::msg::Bool>("stream_end", QoS(1).reliable().transient_local());
}

std::shared_ptr<afford::lifecycle::LifecyclePublisher<afford_msgs::msg::ObjectTrackArray>>
RecordingSource::make_tracks_publisher() {
  return create_lifecycle_publisher<afford_msgs::msg::ObjectTrackArray>("object_tracks", QoS().keep_all().reliable());
}

RecordingSource::~RecordingSource() { release_while_active(); }

RecordingSource::CallbackReturn RecordingSource::on_configure(const State&) {
  const std::string folder = get_parameter_as<std::string>("recordings_folder");
  rate_ = get_parameter_as<double>("rate");
  wait_for_subscribers_ = get_parameter_as<int64_t>("wait_for_subscribers");
  const std::string gate = get_parameter_as<std::string>("wait_for_topic");
  wait_for_topic_ = gate.empty() ? "" : "rt" + resolve_name(gate);
  wait_for_topic_subscribers_ = get_parameter_as<int64_t>("wait_for_topic_subscribers");
  const double grace = get_parameter_as<double>("subscriber_grace");
  if (grace < 0) return refuse("subscriber_grace " + std::to_string(grace) + " is negative (seconds)");
  gate_.reset(wait_for_subscribers_ > 0 || wait_for_topic_subscribers_ > 0 ? grace : 0);
  frame_id_ = get_parameter_as<std::string>("frame_id");
  // With a perception stage the tracks come from the camera: the recording's own must not also
  // reach `object_tracks` (the topic has one writer), so the publisher goes.
  if (!get_parameter_as<bool>("publish_object_tracks")) tracks_pub_.reset();
  else if (!tracks_pub_) tracks_pub_ = make_tracks_publisher();
  pace_topic_ = get_parameter_as<std::string>("pace_topic");
  max_frames_ahead_ = get_parameter_as<int64_t>("max_frames_ahead");
  if (!pace_topic_.empty() && max_frames_ahead_ < 1)
    return refuse("max_frames_ahead " + std::to_string(max_frames_ahead_) + " must be >= 1");
  if (rate_ < 0)
    return refuse("rate " + std::to_string(rate_) + " is negative (1 = the recording's pace, 0 = as fast as possible)");
  const int64_t decode_ahead = get_parameter_as<int64_t>("decode_ahead");
  if (decode_ahead < 0) return refuse("decode_ahead " + std::to_string(decode_ahead) + " is negative (frames; 0 = decode in the timer)");
  try {
    player_.emplace(folder, get_parameter_as<std::vector<std::string>>("videos"));
    player_->set_decode_ahead(static_cast<std::size_t>(decode_ahead));
  } catch (const std::exception& e) {
    get_logger().error(std::string("cannot play the recordings: ") + e.what());
    player_.reset();
    return CallbackReturn::FAILURE;
  }
  log_notes();
  std::size_t frames = 0;
  for (const auto& r : player_->recordings()) frames += r.skeleton.frames.size();
  get_logger().info("playing " + std::to_string(player_->recordings().size()) + " recordings, " +
                    std::to_string(frames) + " frames of " + folder + ", rate " +
                    (rate_ > 0 ? std::to_string(rate_) : "as fast as possible"));
  frames_ = images_ = 0;
  finished_ = waiting_logged_ = false;
  stamp_base_.reset();
  return CallbackReturn::SUCCESS;
}

void RecordingSource::reanchor() {
  const double played = player_->finished() ? 0 : player_->next_due_seconds();
  anchor_ = std::chrono::steady_clock::now() -
            std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                std::chrono::duration<double>(rate_ > 0 ? played / rate_ : 0));
}

RecordingSource::CallbackReturn RecordingSource::on_activate(const State&) {
  reanchor();   // the pace continues from the stream time already played
  if (!stamp_base_) stamp_base_ = std::chrono::system_clock::now();
  if (!pace_topic_.empty() && !pace_sub_) {
    // The camera topics are best effort: played as fast as possible, a slower consumer would lose
    // images. Paced, frames go out at most max_frames_ahead ahead of what that consumer has made.
    pace_sub_ = create_subscription<afford_msgs::msg::ObjectTrackArray>(
        pace_topic_, QoS().keep_all().reliable(), [this](const afford_msgs::msg::ObjectTrackArray&) { ++frames_done_; });
  }
  run_while_active(2ms, [this] { tick(); });
  return CallbackReturn::SUCCESS;
}

RecordingSource::CallbackReturn RecordingSource::on_cleanup(const State&) {
  pace_sub_.reset();
  frames_done_ = 0;
  player_.reset();
  frames_ = images_ = 0;
  finished_ = waiting_logged_ = false;
  stamp_base_.reset();
  return CallbackReturn::SUCCESS;
}

void RecordingSource::log_notes() {
  for (const auto& note : player_->take_notes()) get_logger().warn(note);
}

void RecordingSource::tick() {
  if (finished_ || !player_) return;
  const auto at_least = [](std::size_t n, int64_t want) { return n >= static_cast<std::size_t>(std::max<int64_t>(0, want)); };
  const bool enough = at_least(skeleton_pub_->subscription_count(), wait_for_subscribers_) &&
                      (wait_for_topic_.empty() || at_least(context()->graph().count(wait_for_topic_, false), wait_for_topic_subscribers_));
  if (!gate_.open(enough)) {
    if (!waiting_logged_)
      get_logger().info("waiting for " + std::to_string(wait_for_subscribers_) + " subscriber(s) of skeleton" +
                        (wait_for_topic_.empty() ? std::string()
                                                 : " and " + std::to_string(wait_for_topic_subscribers_) + " of " +
                                                       wait_for_topic_.substr(2)));
    waiting_logged_ = true;
    reanchor();   // the pace starts when the consumers are there
    return;
  }
  // A bounded batch per tick keeps the executor free for lifecycle requests at rate 0.
  for (int batch = 0; batch < 16 && !player_->finished(); ++batch) {
    if (pace_sub_ && rate_ == 0 && static_cast<int64_t>(frames_) - static_cast<int64_t>(frames_done_) >= max_frames_ahead_)
      return;
    if (rate_ > 0) {
      const auto due = anchor_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                     std::chrono::duration<double>(player_->next_due_seconds() / rate_));
      if (std::chrono::steady_clock::now() < due) return;
    }
    afford::streaming::RecordedFrame frame;
    player_->next(frame);
    publish(frame);
    log_notes();
  }
  if (!player_->finished()) return;
  std_msgs::msg::Bool end;
  end.data(true);
  end_pub_->publish(end);
  finished_ = true;
  get_logger().info("stream over: " + std::to_string(frames_) + " frames (" + std::to_string(images_) +
                    " with images, " + std::to_string(image_errors()) + " image errors) of " +
                    std::to_string(player_->recordings().size()) + " recordings");
}

void RecordingSource::publish(afford::streaming::RecordedFrame& f) {
  const auto at = *stamp_base_ + std::chrono::duration_cast<std::chrono::system_clock::duration>(
                                     std::chrono::duration<double>(f.due_seconds));
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(at.time_since_epoch()).count();
  builtin_interfaces::msg::Time stamp;
  stamp.sec(static_cast<int32_t>(ns / 1000000000));
  stamp.nanosec(static_cast<uint32_t>(ns % 1000000000));
  const auto header = make_header(stamp, frame_id_);
  if (f.first_in_video) first_frame_ = f.frame;

  rosgraph_msgs::msg::Clock clock;
  clock.clock(stamp);
  clock_pub_->publish(clock);
  if (f.rgbd) {
    auto depth = depth_image(*f.rgbd);
    auto color = color_image(std::move(*f.rgbd));   // its pixels go out without a copy
    auto info = kinect_camera_info(f.rgbd->width, f.rgbd->height);
    color.header(header);
    depth.header(header);
    info.header(header);
    color_pub_->publish(color);
    depth_pub_->publish(depth);
    info_pub_->publish(info);
    ++images_;
  }
  auto skeleton = to_message(*f.skeleton, f.video_id);
  skeleton.header(header);
  skeleton_pub_->publish(skeleton);
  if (tracks_pub_) {
    auto tracks = to_message(f.objects, f.video_id, f.frame, f.position);
    tracks.header(header);
    tracks_pub_->publish(tracks);
  }
  ++frames_;
  if (f.last_in_video) {
    afford_msgs::msg::TemporalSegment end;
    end.header(header);
    end.video_id(f.video_id);
    end.segmentation("recording");
    end.index(1);
    end.start_frame(static_cast<uint32_t>(first_frame_));
    end.end_frame(static_cast<uint32_t>(f.frame));
    end.last_in_video(true);
    video_end_pub_->publish(end);
    get_logger().info("video " + f.video_id + ": last frame " + std::to_string(f.frame) + " published");
  }
}

}  // namespace afford_components

AFFORD_COMPONENT_REGISTER_NODE(afford_components::RecordingSource)
