// Perception for a whole recording: for every RGB-D frame (the text grid <id>_rgbd.txt or the PNG
// pairs in <id>/), the table plane and each object's cloud inside its annotated box; writes
// objects/<id>_obj<k>_centroids.txt (afford_raw/object_centroids.hpp), which the features read.
#pragma once

#include <functional>
#include <string>

#include "afford_perception/object_cloud.hpp"
#include "afford_raw/recording_folders.hpp"

namespace afford::perception {

struct PerceiveResult {
  int frames = 0;           // RGB-D frames processed
  int tables_missed = 0;    // frames without a table plane (objects then keep every box point)
  int occluded = 0;         // object-frames with <= 10 points
};

// Calls `fn` with every RGB-D frame of video `id` in `folder`, in frame order: the text grid
// <id>_rgbd.txt, else the PNG pairs <id>/RGB_<f>.png + Depth_<f>.png. Returns the frame count (0:
// neither form is there); raw::ParseError for a malformed frame.
int for_each_rgbd_frame(const std::filesystem::path& folder, const std::string& id,
                        const std::function<void(const raw::RgbdFrame&)>& fn);

// Throws raw::ParseError for unreadable inputs, or when the recording has no RGB-D frames.
PerceiveResult perceive_recording(const raw::RecordingEntry& entry, const PerceptionOptions& options = {},
                                  const std::function<void(int frame)>& progress = {});

}  // namespace afford::perception
