// The paper's tracking evaluation (its Table "Object Tracking Results"): the share of frames whose
// tracked box overlaps the reference box by >= 40 / 20 / 10 % (intersection over union).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "afford_raw/object_track.hpp"

namespace afford::perception {

struct OverlapCounts {
  int frames = 0, at40 = 0, at20 = 0, at10 = 0;
  OverlapCounts& operator+=(const OverlapCounts& o);
};

// Over the reference's frames; a frame the tracked track lacks counts as no overlap.
OverlapCounts overlap_counts(const raw::ObjectTrack& tracked, const raw::ObjectTrack& reference);

// Which tracked track stands for each reference object: greedy on the mean overlap over the
// reference's frames, best pairs first; -1 where no track is left (or none overlaps at all).
std::vector<int> match_tracks(const std::vector<raw::ObjectTrack>& tracked, const std::vector<raw::ObjectTrack>& reference);

// The reference boxes of a recording's object k: the simulator's true boxes
// objects/<id>_obj<k>_truth.txt (or <id>_obj<k>_truth.txt) when present, else the annotation
// <id>_obj<k>.txt.
std::filesystem::path reference_track_path(const std::filesystem::path& dir, const std::string& id, int k);

}  // namespace afford::perception
