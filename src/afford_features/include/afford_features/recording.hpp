// What the features need from one recording: skeleton, object tracks, per-frame object centroids
// (perception's output, object_centroids.hpp) and the global transform.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "afford_raw/object_centroids.hpp"
#include "afford_raw/object_track.hpp"
#include "afford_raw/recording_folders.hpp"
#include "afford_raw/skeleton.hpp"

namespace afford::features {

struct Recording {
  std::string id;
  raw::Skeleton skeleton;
  std::vector<raw::ObjectTrack> objects;      // object k (slot k) = <id>_obj<k+1>.txt
  std::vector<raw::CentroidTrack> centroids;  // same slots
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();
};

// Reads <folder>/<id>.txt, <id>_obj<k>.txt, objects/<id>_obj<k>_centroids.txt and
// <id>_globalTransform.txt (identity when absent, as for data without one). Checks that every
// object file has a line for every skeleton frame (the original code aborts on a mismatch) and
// throws raw::ParseError naming the file otherwise.
// With require_centroids false, an object without its centroids file gets an empty centroid track
// (frame_data's fallback: centroid (0,0,0), occluded): the dataset's own recordings have none.
Recording load_recording(const raw::RecordingEntry& entry);
Recording load_recording(const raw::RecordingEntry& entry, bool require_centroids);

}  // namespace afford::features
