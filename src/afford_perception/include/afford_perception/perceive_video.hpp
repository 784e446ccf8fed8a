// Perception of whole recordings from their RGB-D frames and skeleton (the Perceiver, offline or
// online), and its output in CAD-120's annotation forms, so the features stage and the offline
// tools read perception's tracks as they read annotations:
//   <dir>/<id>_obj<k>.txt                  afford_raw/object_track.hpp: frame, k, box, and the
//                                          frame-to-frame 2-D transform (here the box centre's shift)
//   <dir>/objects/<id>_obj<k>_centroids.txt  afford_raw/object_centroids.hpp: centroid, points
// A lost object keeps its last box and has 0 points (centroid (0,0,0): occluded, as annotations).
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "afford_perception/perceiver.hpp"
#include "afford_raw/object_centroids.hpp"
#include "afford_raw/object_track.hpp"
#include "afford_raw/recording_folders.hpp"

namespace afford::perception {

struct PerceivedVideo {
  std::string id;
  std::vector<FrameObjects> frames;  // every RGB-D frame, in order
  int tracks = 0;                    // objects found (the largest object count of a frame)
  double seconds = 0;                // spent in the Perceiver (reading frames excluded)
};

// Every RGB-D frame of the recording (<id>_rgbd.txt or <id>/RGB_<f>.png + Depth_<f>.png) with its
// skeleton frame (absent ones passed as missing). raw::ParseError for unreadable inputs or a
// recording without RGB-D frames.
PerceivedVideo perceive_video(const raw::RecordingEntry& entry, const PerceiverOptions& options,
                              std::shared_ptr<const DetectorModel> detector = nullptr,
                              const std::function<void(int frame)>& progress = {});

// Track k (1-based, as TrackedObject::track_id) as <id>_obj<k>.txt rows and centroid rows.
std::vector<raw::ObjectTrack> object_tracks(const std::vector<FrameObjects>& frames, int tracks);
std::vector<raw::CentroidTrack> centroid_tracks(const std::vector<FrameObjects>& frames, int tracks);

// Writes the files above into `dir` for tracks in `order` (order[k] is the 0-based track written
// as object k+1; empty: tracks in their own order).
void write_perceived(const PerceivedVideo& video, const std::filesystem::path& dir,
                     const std::vector<int>& order = {});

}  // namespace afford::perception
