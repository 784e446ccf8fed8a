// The one place that converts between the recording types of afford_raw / afford_streaming and
// their messages: skeleton frames <-> afford_msgs/Skeleton, a frame's object tracks <->
// afford_msgs/ObjectTrackArray, RGB-D frames -> sensor_msgs/Image (rgb8, 16UC1 mm) and the Kinect
// model of afford_raw/camera.hpp -> sensor_msgs/CameraInfo. Shared by RecordingSource and the
// stages that read its topics, so the two ends cannot disagree on a field.
#pragma once

#include <afford_msgs/msg/ObjectTrackArray.h>
#include <afford_msgs/msg/Skeleton.h>
#include <sensor_msgs/msg/CameraInfo.h>
#include <sensor_msgs/msg/Image.h>

#include <string>
#include <vector>

#include "afford_raw/object_centroids.hpp"
#include "afford_raw/object_track.hpp"
#include "afford_raw/rgbd.hpp"
#include "afford_raw/skeleton.hpp"
#include "afford_streaming/recording_player.hpp"

namespace afford_components {

std_msgs::msg::Header make_header(const builtin_interfaces::msg::Time& stamp, const std::string& frame_id);

afford_msgs::msg::Skeleton to_message(const afford::raw::SkeletonFrame& frame, const std::string& video_id);
// Throws std::invalid_argument naming the field when the message is not a usable skeleton frame:
// frame 0 or a non-finite value (NaN joints).
afford::raw::SkeletonFrame from_message(const afford_msgs::msg::Skeleton& message);

// `frames_tracked` is the frame's position in the video (1-based): the annotation tracks start
// with the video.
afford_msgs::msg::ObjectTrackArray to_message(const std::vector<afford::streaming::RecordedObject>& objects,
                                              const std::string& video_id, int frame, int frames_tracked);
// One received object: its box line and centroid, as the recording files hold them.
struct TrackedObject {
  int slot = 0;
  std::string type;
  afford::raw::ObjectFrame box;
  afford::raw::ObjectCentroid centroid;
};
// Throws std::invalid_argument naming the field for track ids that are 0 or repeated, non-finite
// values, or a frame of 0.
std::vector<TrackedObject> from_message(const afford_msgs::msg::ObjectTrackArray& message);

sensor_msgs::msg::Image color_image(const afford::raw::RgbdFrame& frame);   // rgb8
sensor_msgs::msg::Image color_image(afford::raw::RgbdFrame&& frame);        // the same, taking its pixels
sensor_msgs::msg::Image depth_image(const afford::raw::RgbdFrame& frame);   // 16UC1, mm, little-endian
sensor_msgs::msg::CameraInfo kinect_camera_info(int width, int height);

}  // namespace afford_components
