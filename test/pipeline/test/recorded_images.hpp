// The images a simulated recording holds, by (video, frame), and the check that a replayed or
// published sensor_msgs/Image carries exactly them: test/interop's Cyclone camera and
// test/recorded_streams' bag replay both promise the recording's pixels under the ROS 2 encodings
// (rgb8; 16UC1 in millimetres, little-endian as a PC writes it).
#pragma once

#include <sensor_msgs/msg/Image.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "afford_raw/rgbd.hpp"
#include "afford_streaming/recording_player.hpp"

namespace afford::pipeline_testing {

using VideoFrame = std::pair<std::string, uint32_t>;

struct RecordedImages {
  std::map<VideoFrame, raw::RgbdFrame> by_frame;  // the frames that have images
  std::size_t frames = 0;                          // every frame of the videos played
};

// Plays `videos` of `recording` with afford_streaming's DDS-free player and keeps their images.
inline RecordedImages recorded_images(const std::filesystem::path& recording, const std::vector<std::string>& videos) {
  RecordedImages out;
  streaming::RecordingPlayer player(recording, videos);
  streaming::RecordedFrame f;
  while (player.next(f)) {
    ++out.frames;
    if (f.rgbd) out.by_frame[{f.video_id, static_cast<uint32_t>(f.frame)}] = *f.rgbd;
  }
  return out;
}

// "" when `image` is `recorded`'s colour (`color`) or depth image; otherwise what differs.
inline std::string image_differs(const sensor_msgs::msg::Image& image, const raw::RgbdFrame& recorded, bool color) {
  std::ostringstream why;
  const std::string encoding = color ? "rgb8" : "16UC1";
  if (image.encoding() != encoding) why << "encoding " << image.encoding() << ", not " << encoding << "; ";
  if (image.width() != static_cast<uint32_t>(recorded.width) || image.height() != static_cast<uint32_t>(recorded.height))
    why << "size " << image.width() << "x" << image.height() << ", not " << recorded.width << "x" << recorded.height << "; ";
  if (!why.str().empty()) return why.str();
  if (color) {
    if (image.data() != recorded.rgb) why << "other colour pixels";
  } else if (image.data().size() != 2 * recorded.depth.size()) {
    why << image.data().size() << " depth bytes, not " << 2 * recorded.depth.size();
  } else {
    for (std::size_t k = 0; k < recorded.depth.size(); ++k)
      if ((image.data()[2 * k] | (image.data()[2 * k + 1] << 8)) != recorded.depth[k]) {
        why << "depth differs first at pixel " << k;
        break;
      }
  }
  return why.str();
}

}  // namespace afford::pipeline_testing
