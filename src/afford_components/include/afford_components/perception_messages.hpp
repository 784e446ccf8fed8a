// The Perception component's message side, apart from DDS so that it is tested on its own:
//  - sensor_msgs/Image pairs (rgb8 colour, 16UC1 depth in mm, as RecordingSource and OpenNI
//    drivers publish them) -> afford_raw's RgbdFrame, refusing what the perceiver cannot read;
//  - FramePairer: a frame's colour, depth and skeleton meet by header stamp, in skeleton order;
//  - TrackSlots: the perceiver's track ids -> the fixed object slots 1..N of a video that the
//    features stage requires (it fixes a video's object count at its first frame, as the
//    <id>_obj<k>.txt annotation files do);
//  - perceived objects -> afford_msgs/ObjectTrackArray and vision_msgs/Detection3DArray.
#pragma once

#include <afford_msgs/msg/ObjectTrackArray.h>
#include <afford_msgs/msg/Skeleton.h>
#include <sensor_msgs/msg/Image.h>
#include <std_msgs/msg/Header.h>
#include <vision_msgs/msg/Detection3DArray.h>

#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "afford_perception/detection.hpp"
#include "afford_raw/rgbd.hpp"

namespace afford_components {

// Throws std::invalid_argument naming the image ("colour"/"depth") and the problem: an encoding
// other than rgb8 / 16UC1, a size other than the camera model's 640x480 (afford_raw/camera.hpp:
// the perceiver back-projects with those intrinsics), a step or data size that does not hold the
// rows, or colour and depth of different sizes. Big-endian depth is byte-swapped.
afford::raw::RgbdFrame rgbd_from_images(const sensor_msgs::msg::Image& color, const sensor_msgs::msg::Image& depth,
                                        int frame);

// Nanoseconds of a header's stamp: the key a frame's messages meet on.
int64_t stamp_ns(const std_msgs::msg::Header& header);

// What the pairer hands on, in skeleton order. `images` is empty when the frame's colour or depth
// never came (then `missing` says which: "colour", "depth" or "colour and depth").
struct PairedFrame {
  std::string video_id;
  int frame = 0;
  std_msgs::msg::Header header;                       // the skeleton's (= the images') header
  std::optional<afford_msgs::msg::Skeleton> skeleton;
  std::optional<sensor_msgs::msg::Image> color, depth;
  std::string missing;
};

// Pairs each skeleton with the colour and depth image of the same stamp and frame_id. Frames
// leave in the order their skeletons came: the oldest as soon as its images are in, or without
// them once each missing image is known lost (an image of a later stamp and the same frame_id
// has come on its topic, which a camera publishes in order), or once `wait_frames` later
// skeletons have come or it has waited `wait` (so the end of a stream does not hold the last
// frames). Images whose skeleton has not come yet wait, at most
// `max_unpaired` of each kind (the oldest is dropped and counted).
class FramePairer {
 public:
  using Clock = std::chrono::steady_clock;
  FramePairer(int wait_frames, Clock::duration wait, std::size_t max_unpaired = 64)
      : wait_frames_(wait_frames), wait_(wait), max_unpaired_(max_unpaired) {}

  void add_skeleton(const afford_msgs::msg::Skeleton& m, Clock::time_point now = Clock::now());
  void add_color(const sensor_msgs::msg::Image& m);
  void add_depth(const sensor_msgs::msg::Image& m);
  // The frames that can leave now, in skeleton order.
  std::vector<PairedFrame> take(Clock::time_point now = Clock::now());
  // Every waiting frame, with or without its images (end of a video, deactivation).
  std::vector<PairedFrame> take_all();
  // The frames of one video (waiting skeletons of other videos stay).
  std::vector<PairedFrame> take_video(const std::string& video_id);

  std::size_t waiting() const { return frames_.size(); }
  // Images dropped because no skeleton of their stamp came while `max_unpaired` newer ones did.
  std::size_t images_without_skeleton() const { return images_without_skeleton_; }

 private:
  struct Key {
    int64_t stamp;
    std::string frame_id;
    bool operator<(const Key& o) const { return stamp != o.stamp ? stamp < o.stamp : frame_id < o.frame_id; }
  };
  struct Waiting {
    PairedFrame frame;
    Key key;
    Clock::time_point since;
  };
  void attach(Waiting& w);
  PairedFrame release(Waiting& w);
  void add_image(std::map<Key, sensor_msgs::msg::Image>& into, const sensor_msgs::msg::Image& m);

  bool lost(const std::map<std::string, int64_t>& newest, const Key& key) const;

  int wait_frames_;
  Clock::duration wait_;
  std::map<std::string, int64_t> newest_color_, newest_depth_;   // frame_id -> newest stamp seen
  std::size_t max_unpaired_;
  std::deque<Waiting> frames_;
  std::map<Key, sensor_msgs::msg::Image> colors_, depths_;
  std::size_t images_without_skeleton_ = 0;
};

// A video's object slots: the tracks of the frame they start from (start(); by default the first
// frame assigned), in track-id order, are slots 1..N for the whole video. A track the perceiver starts later has no slot (the features
// stage cannot take a new object mid-video): `unslotted()` lists them. A slotted track missing
// from a frame, and every slot of a frame without images, is published with its last box and
// centroid, occluded.
class TrackSlots {
 public:
  bool started() const { return started_; }
  // Fixes the slots from this frame's tracks (frames assigned before it carry these boxes, occluded).
  void start(const afford::perception::FrameObjects& frame);
  std::size_t size() const { return last_.size(); }
  // The frame's objects in slot order (fills the slots on the first call).
  std::vector<afford::perception::TrackedObject> assign(const afford::perception::FrameObjects& frame);
  // Every slot carried over, occluded (a frame the perceiver did not see).
  std::vector<afford::perception::TrackedObject> carry_over(int frame);
  const std::set<int>& unslotted() const { return unslotted_; }

 private:
  bool started_ = false;
  std::vector<int> track_ids_;                              // slot k+1 -> perceiver track id
  std::vector<afford::perception::TrackedObject> last_;     // slot k+1's last output
  std::set<int> unslotted_;
};

// One frame's slotted objects as the features stage reads them: track_id = slot, the image box
// rounded to whole pixels, the centroid in world mm, occluded when not seen in this frame.
afford_msgs::msg::ObjectTrackArray to_track_array(const std::vector<afford::perception::TrackedObject>& slotted,
                                                  const std::string& video_id, int frame,
                                                  const std_msgs::msg::Header& header);

// The objects seen in one frame as vision_msgs: `id` = the perceiver's track id, one hypothesis
// (class_id = object type, score = detection score, pose = the centroid), the bounding box
// centred on the world box with its size. Poses are in the image's optical frame (x right,
// y down, z forward, metres, as header.frame_id says): the world box, axis-aligned in the table
// frame, is an oriented box there, rotated by the camera's pose. `world_to_camera` is the inverse
// of the recording's global transform (camera: X right, Y forward, Z up, mm).
vision_msgs::msg::Detection3DArray to_detection_array(const afford::perception::FrameObjects& frame,
                                                      const Eigen::Matrix4d& world_to_camera,
                                                      const std_msgs::msg::Header& header);

}  // namespace afford_components
