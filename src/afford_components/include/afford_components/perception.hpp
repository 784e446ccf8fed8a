// afford_components::Perception: objects from the camera (afford_perception's Perceiver: tabletop
// segmentation, detectors every `detection_interval` frames near the hands, a particle-filter
// tracker per object, the paper's detection-track graph) in place of the recording's annotation
// tracks. Each frame's colour, depth and skeleton meet by header stamp (FramePairer); the
// perceiver's output, final `max_delay_frames` after its frame, is published per frame in frame
// order with the image's header.
//
// Parameters (read on configure):
//   detector_model      ""     detector file written by the detector training verb; "" = no
//                              detectors (tabletop segmentation + tracking only)
//   calibration_folder  ""     recordings tree whose <id>_globalTransform.txt give each video's
//                              camera -> world transform; "" or a video without one: identity
//   detection_interval  10     frames between detection frames
//   max_delay_frames    30     the online bound: a frame's objects are final this many frames later
//   use_detection       true   ablation switches (tabletop-only: both false; tracking-only:
//   use_tracking        true   use_detection false)
//   tracker             "fast" the particle filter's settings: "fast" (TrackerOptions::fast(): as
//                              accurate on the simulated table, 3x the frame rate) or "paper"
//                              (TrackerOptions defaults: more particles, finer voxels)
//   image_wait_frames   5      a frame whose colour or depth has not come once this many later
//   image_wait          0.5    skeletons have, or after this many seconds, goes on without images
//   video_timeout       10.0   seconds without a frame after which an unfinished video is finished
//                              (0 = never)
//   image_queue_depth   5      depth of the image readers' best-effort queue (sensor data: 5); a
//                              source paced on object_tracks (RecordingSource pace_topic) may run
//                              max_frames_ahead frames ahead, so that many must fit
// Topics:
//   camera/color/image_raw    sensor_msgs/Image rgb8        in, sensor-data QoS (keep image_queue_depth)
//   camera/depth/image_raw    sensor_msgs/Image 16UC1, mm   in, sensor-data QoS (keep image_queue_depth)
//   camera/color/camera_info  sensor_msgs/CameraInfo        in, sensor-data QoS: its size is checked
//   skeleton                  afford_msgs/Skeleton          in, reliable, keep all: the frame numbers
//   video_end                 afford_msgs/TemporalSegment   in: the video's last frame (RecordingSource)
//   object_tracks             afford_msgs/ObjectTrackArray  out, reliable, keep all: one per skeleton
//                             frame, every object slot of the video (TrackSlots), what Features reads
//   detections_3d             vision_msgs/Detection3DArray  out, reliable, keep 100: the objects seen
//                             in the frame, `id` = track id, poses in the image's optical frame
// Faults, each dropped or handled, counted (counts()) and logged, the component staying Active:
// an image with the wrong encoding or size, a depth without colour or a colour without depth (the
// frame goes on without images: its objects carried over, occluded), NaN joints (the frame goes
// to the perceiver without skeleton), a skeleton of frame 0 or without video id (dropped), a
// frame out of order, a video that never ends (finished after video_timeout).
#pragma once

#include <afford_msgs/msg/ObjectTrackArray.h>
#include <afford_msgs/msg/Skeleton.h>
#include <afford_msgs/msg/TemporalSegment.h>
#include <sensor_msgs/msg/CameraInfo.h>
#include <sensor_msgs/msg/Image.h>
#include <vision_msgs/msg/Detection3DArray.h>

#include <chrono>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>

#include "afford_components/perception_messages.hpp"
#include "afford_components/pipeline_component.hpp"
#include "afford_perception/perceiver.hpp"

namespace afford_components {

struct PerceptionCounts : StageCounts {   // dropped: problem -> messages dropped or frames degraded
  std::size_t frames_in = 0;          // skeleton frames taken
  std::size_t frames_paired = 0;      // frames out of the pairer, with or without their images
  std::size_t frames_perceived = 0;   // frames pushed through the perceiver with their images
  std::size_t frames_published = 0;   // object_tracks messages sent
  std::size_t videos_finished = 0;
};

class Perception : public PipelineComponent {
 public:
  Perception(std::shared_ptr<afford::runtime::Context> ctx, const afford::runtime::NodeOptions& options);
  ~Perception() override;
  PerceptionCounts counts() const;

 protected:
  CallbackReturn on_configure(const State&) override;
  CallbackReturn on_activate(const State&) override;
  CallbackReturn on_cleanup(const State&) override;

 private:
  struct Video {
    std::unique_ptr<afford::perception::Perceiver> perceiver;
    Eigen::Matrix4d world_to_camera = Eigen::Matrix4d::Identity();
    TrackSlots slots;
    // Frames in the order they went in; the perceived ones wait here for the perceiver's output.
    struct Pending {
      int frame;
      std_msgs::msg::Header header;
      bool perceived;
    };
    std::deque<Pending> order;
    std::map<int, afford::perception::FrameObjects> output;   // from the perceiver, not yet sent
    int last_frame = 0;                                        // the newest skeleton frame
    int taken = 0;                                             // the newest frame out of the pairer
    std::optional<int> end_frame;   // from video_end, or its last skeleton once frames of another video came
    std::chrono::steady_clock::time_point last_seen;
  };
  void on_skeleton(const afford_msgs::msg::Skeleton& m);
  void on_color(const sensor_msgs::msg::Image& m);
  void on_depth(const sensor_msgs::msg::Image& m);
  void on_camera_info(const sensor_msgs::msg::CameraInfo& m);
  void on_video_end(const afford_msgs::msg::TemporalSegment& m);
  void on_timer();
  // With mutex_ held:
  bool take_input();   // false (counted) while not Active
  void process(std::vector<PairedFrame> frames);
  void perceive(const PairedFrame& f);
  Video& video(const std::string& id);
  void start_slots(Video& v, bool ending);
  void publish_ready(const std::string& id, Video& v, bool ending);
  void finish(const std::string& id, const std::string& why);
  void drop(const std::string& problem, const std::string& what);

  afford::perception::PerceiverOptions options_;
  std::shared_ptr<const afford::perception::DetectorModel> detector_;
  std::map<std::string, Eigen::Matrix4d> transforms_;
  double video_timeout_ = 10;
  int64_t image_queue_depth_ = 5;

  std::shared_ptr<afford::lifecycle::LifecyclePublisher<afford_msgs::msg::ObjectTrackArray>> tracks_pub_;
  std::shared_ptr<afford::lifecycle::LifecyclePublisher<vision_msgs::msg::Detection3DArray>> detections_pub_;

  mutable std::mutex mutex_;
  std::optional<FramePairer> pairer_;
  std::map<std::string, Video> videos_;
  std::set<std::string> finished_;
  std::map<std::string, int> early_ends_;   // video_end before the video's first frame
  PerceptionCounts counts_;
  std::size_t images_without_skeleton_seen_ = 0;
};

}  // namespace afford_components
