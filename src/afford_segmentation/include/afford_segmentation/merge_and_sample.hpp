// The authors' mergeAndSampleSegments.pl (feature_generation/scripts), without its dummy-segment bug:
//  1. a segment k >= 2 with fewer than `min_length` (4; the README says 3, the code 4) frames is
//     appended to the nearest earlier surviving segment; a short first segment is prepended to
//     the next one;
//  2. each segment takes the label of the ground-truth interval covering most of its frames
//     (ties: the earlier interval); segments with no labelled frame are dropped; the rest are
//     renumbered from 1;
//  3. frames are sampled by length L: all for L <= 5, every 2nd for L <= 10, every 3rd for
//     L <= 15, every 5th beyond (indices 0, s, 2s, ...). `shipped_sampling` gives the older
//     variant of the shipped example file (indices 0, 1, 1+s, 1+2s, ...).
// The original then appended a dummy segment holding the last raw frame, which made the real last
// segment lose its features whenever that frame was already sampled; we write no dummy.
#pragma once

#include <string>
#include <vector>

#include "afford_raw/label_files.hpp"
#include "afford_raw/segmentation_files.hpp"
#include "afford_segmentation/segmentation.hpp"

namespace afford::segmentation {

struct SampledSegment {
  std::vector<int> frames;   // every frame of the (merged) segment
  std::vector<int> sampled;  // the frames features are computed on
  std::string sub_activity;
  std::vector<std::string> affordances;
};

struct MergeOptions {
  int min_length = 4;
  bool shipped_sampling = false;
};

Segments merge_short_segments(const Segments& segments, int min_length);
std::vector<int> sample_frames(const std::vector<int>& frames, bool shipped_sampling = false);
std::vector<SampledSegment> merge_and_sample(const Segments& segments,
                                             const std::vector<raw::LabeledInterval>& ground_truth,
                                             const MergeOptions& options = {});

// The three files' records for one video.
raw::VideoSegmentation to_segmentation_record(const std::string& id, const Segments& segments);
raw::VideoSegmentation to_sampled_record(const std::string& id, const std::vector<SampledSegment>& s);
std::vector<raw::SegmentLabel> to_label_records(const std::string& id, const std::vector<SampledSegment>& s);

}  // namespace afford::segmentation
