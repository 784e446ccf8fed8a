// A video's labels frame by frame. Two segmentations of one video (the ground truth, uniform,
// m1) cut the same frames differently, so their labels are compared, combined and scored per
// frame: the paper's combination of segmentations (Section "Multiple Segmentations") and the
// frame-level rows of afford_evaluation.
#pragma once

#include <utility>
#include <vector>

#include "afford_mrf/labeling.hpp"

namespace afford::mrf {

// The frames of a video's segments, in segment order: segment s covers frames first[s]..last[s]
// (inclusive, as labeling.txt). Segments may leave gaps (no label there) and may overlap, as a
// few real annotations do by a frame; a frame then takes the later segment's label.
struct SegmentFrames {
  std::vector<int> first, last;
  int size() const { return static_cast<int>(first.size()); }
};

// The frames [begin, end) the segments cover, from the first segment's first frame to the
// largest last frame. Throws std::invalid_argument for no segments, first/last of other
// lengths or a segment that ends before it starts.
std::pair<int, int> frame_span(const SegmentFrames&);

// Per frame of [begin, end), the segment that labels it (the later one where two overlap), -1
// where none does. Same checks as frame_span.
std::vector<int> frame_owners(const SegmentFrames&, int begin, int end);

// Labels per frame of [begin, end); -1 where no segment says (a gap, outside the segments, or
// a node without a label).
struct FrameLabels {
  int begin = 0, end = 0;
  std::vector<int> sub_activity;             // [frame - begin]
  std::vector<std::vector<int>> affordance;  // [object slot][frame - begin]
  int num_frames() const { return end - begin; }
  // -1 outside [begin, end) or for a slot the video does not have.
  int sub_activity_at(int frame) const;
  int affordance_at(int slot, int frame) const;
};

// The labeling's segment labels on the frames of [begin, end). Throws std::invalid_argument
// when `frames` has not one range per segment of `labeling`, or as frame_span.
FrameLabels to_frames(const Labeling&, const SegmentFrames&, int begin, int end, int num_objects);
// The same from frame_owners(frames, begin, begin + owner.size()), for a caller that places
// many labelings of one segmentation. Throws std::invalid_argument for an owner that is not a
// segment of `labeling`.
FrameLabels to_frames(const Labeling&, const std::vector<int>& owner, int begin, int num_objects);

// Each segment of `frames` labelled with the label most of its frames carry in `labels` (ties:
// the smallest class; -1 when none of its frames has one): frame labels read back onto a
// segmentation, e.g. onto the ground-truth segments to score them as the paper's table does.
Labeling majority_per_segment(const FrameLabels& labels, const SegmentFrames& frames, int num_objects);

}  // namespace afford::mrf
