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

// Why a reference frame is not met at the threshold (a frame met is not counted), in this order
// of precedence: the object shows no pixel (the reference box is 0,0,0,0: fully hidden or out of
// view); no track stands for it, or the track has no box in that frame; the tracked box overlaps
// another reference object by >= the threshold (on the wrong object); it holds >= 70 % of the
// reference box (too big); >= 70 % of it lies inside the reference box (too small); else it is
// off to a side. Across these, `occluded` counts the misses with the person hiding >= 30 % of the
// object (the simulator's truth files: t1 visible pixels, t2 without the person), `lost` those in
// `lost_frames` (sorted: the frames in which the track said it had lost its object).
struct MissCounts {
  int not_visible = 0, no_track = 0, wrong_object = 0, too_big = 0, too_small = 0, off = 0, occluded = 0, lost = 0;
  MissCounts& operator+=(const MissCounts& o);
  int total() const { return not_visible + no_track + wrong_object + too_big + too_small + off; }
};
// `tracked` may be null (no track matched); `others` are the video's other reference objects.
MissCounts classify_misses(const raw::ObjectTrack* tracked, const raw::ObjectTrack& reference,
                           const std::vector<const raw::ObjectTrack*>& others, const std::vector<int>& lost_frames = {},
                           double threshold = 0.4);

// The reference boxes of a recording's object k: the simulator's true boxes
// objects/<id>_obj<k>_truth.txt (or <id>_obj<k>_truth.txt) when present, else the annotation
// <id>_obj<k>.txt.
std::filesystem::path reference_track_path(const std::filesystem::path& dir, const std::string& id, int k);

}  // namespace afford::perception
