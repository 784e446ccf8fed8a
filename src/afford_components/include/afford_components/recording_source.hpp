// afford_components::RecordingSource: plays CAD-120-format recordings (what `afford simulate`
// writes, or the dataset's activity folders) frame by frame as a camera and skeleton tracker
// would publish them (streaming::RecordingPlayer), at the recording's 30 Hz or faster.
// Until a perception stage exists it also publishes the recording's object annotation tracks
// (<id>_obj<k>.txt with objects/<id>_obj<k>_centroids.txt): the paper's ground-truth-tracks setting.
//
// Parameters (read on configure):
//   recordings_folder    recordings    a tree with activityLabel.txt folders (`afford simulate OUT`)
//   videos               []            video ids to play, in this order; [] = all, sorted by id
//   rate                 1.0           times the recording's pace; 0 = as fast as possible
//   wait_for_subscribers 1             frames start once `skeleton` has this many subscribers
//   wait_for_topic       ""            and once this topic (a relative name: e.g. `features`,
//   wait_for_topic_subscribers 0       which a later stage writes) has this many: a whole-stream
//                                      observer there (afford assist report) that came up after
//                                      the stages would miss the first segments (volatile QoS)
//   subscriber_grace     0.5           ... and both counts have held this many seconds
//                                      (SubscriberGate: the readers of other processes match on
//                                      their side a round trip after this writer counted them)
//   frame_id             camera_color_optical_frame   header.frame_id of every message
//   publish_object_tracks true          false: no `object_tracks` (a perception stage makes them)
//   pace_topic           ""            at rate 0, an ObjectTrackArray topic (e.g. the perception
//   max_frames_ahead     8             stage's object_tracks): frames go out at most this many ahead
//                                      of the messages seen there, so best-effort images are not
//                                      lost to a slower consumer; "" = no pacing
//   decode_ahead         8             RGB-D frames decoded ahead on a thread of the player's own
//                                      (in order, none lost), so that reading PNG files overlaps
//                                      publishing and the stages downstream; 0 = in the timer
// Topics (published while Active; stamps = stream start + frame time, the same on every topic):
//   camera/color/image_raw    sensor_msgs/Image rgb8           sensor-data QoS (best effort, keep 5)
//   camera/depth/image_raw    sensor_msgs/Image 16UC1, mm      sensor-data QoS; 0 = no reading (OpenNI)
//   camera/color/camera_info  sensor_msgs/CameraInfo           sensor-data QoS, with each image pair
//   skeleton                  afford_msgs/Skeleton             reliable, keep all: the segmentation
//   object_tracks             afford_msgs/ObjectTrackArray     and features need every frame, as offline
//   video_end                 afford_msgs/TemporalSegment      reliable, keep all, after a video's last frame:
//                             the whole video as one segment (segmentation "recording", its first and
//                             last frame, last_in_video), so a reader knows which frame ends it
//                             whatever the order the topics arrive in
//   /clock                    rosgraph_msgs/Clock              the stream time, once per frame
//   stream_end                std_msgs/Bool true               reliable, transient local, once at the end
// A recording whose files do not load is skipped (logged, counted); an RGB-D frame that cannot
// be read is dropped (logged, counted) and the skeleton and tracks of that frame still go out.
// Deactivate pauses, cleanup rewinds.
#pragma once

#include <afford_msgs/msg/ObjectTrackArray.h>
#include <afford_msgs/msg/Skeleton.h>
#include <rosgraph_msgs/msg/Clock.h>
#include <sensor_msgs/msg/CameraInfo.h>
#include <sensor_msgs/msg/Image.h>
#include <std_msgs/msg/Bool.h>
#include <afford_msgs/msg/TemporalSegment.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "afford_components/pipeline_component.hpp"
#include "afford_components/subscriber_gate.hpp"
#include "afford_streaming/recording_player.hpp"

namespace afford_components {

class RecordingSource : public PipelineComponent {
 public:
  RecordingSource(std::shared_ptr<afford::runtime::Context> ctx, const afford::runtime::NodeOptions& options);
  ~RecordingSource() override;

  std::size_t frames_published() const { return frames_; }
  std::size_t images_published() const { return images_; }
  std::size_t image_errors() const { return player_ ? player_->counters().image_errors : 0; }
  std::size_t videos_skipped() const { return player_ ? player_->counters().videos_skipped : 0; }
  bool finished() const { return finished_; }

 protected:
  CallbackReturn on_configure(const State&) override;
  CallbackReturn on_activate(const State&) override;
  CallbackReturn on_cleanup(const State&) override;

 private:
  void tick();
  void publish(afford::streaming::RecordedFrame& frame);   // takes the frame's images
  void log_notes();
  void reanchor();
  std::shared_ptr<afford::lifecycle::LifecyclePublisher<afford_msgs::msg::ObjectTrackArray>> make_tracks_publisher();

  template <typename T>
  using Pub = std::shared_ptr<afford::lifecycle::LifecyclePublisher<T>>;
  Pub<sensor_msgs::msg::Image> color_pub_, depth_pub_;
  Pub<sensor_msgs::msg::CameraInfo> info_pub_;
  Pub<afford_msgs::msg::Skeleton> skeleton_pub_;
  Pub<afford_msgs::msg::ObjectTrackArray> tracks_pub_;
  Pub<afford_msgs::msg::TemporalSegment> video_end_pub_;
  Pub<rosgraph_msgs::msg::Clock> clock_pub_;
  Pub<std_msgs::msg::Bool> end_pub_;
  std::shared_ptr<afford::runtime::Subscription<afford_msgs::msg::ObjectTrackArray>> pace_sub_;
  std::string pace_topic_;
  int64_t max_frames_ahead_ = 8;
  std::atomic<std::size_t> frames_done_{0};   // messages seen on pace_topic

  double rate_ = 1.0;
  int64_t wait_for_subscribers_ = 1;
  std::string wait_for_topic_;  // DDS name ("rt/..."), "" = none
  int64_t wait_for_topic_subscribers_ = 0;
  std::string frame_id_;
  std::optional<afford::streaming::RecordingPlayer> player_;
  std::size_t frames_ = 0, images_ = 0;
  int first_frame_ = 1;   // of the video being played
  std::chrono::steady_clock::time_point anchor_;
  std::optional<std::chrono::system_clock::time_point> stamp_base_;
  bool finished_ = false, waiting_logged_ = false;
  SubscriberGate gate_;
};

}  // namespace afford_components
