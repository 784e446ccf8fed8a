// Online temporal segmentation: the skeleton stream of one video, frame by frame, in; each
// segment out once its boundary can no longer change, merged and sampled as
// merge_and_sample.hpp does (without the ground-truth labels, which a live stream does not have).
// Fed a whole video and finished, it gives exactly the segments of the offline
// graph_segmentation / uniform_segmentation + merge_short_segments + sample_frames.
//
// Why a graph segment can be final before the video ends (Felzenszwalb on a chain): edges are
// taken in ascending weight (ties: left to right), so when edge e is taken, the components at its
// two ends consist only of edges already taken; they are bounded on the right by the first edge
// r > e with w[r] >= w[e] (not yet taken) and on the left by the first l < e with w[l] > w[e].
// Every edge strictly between e and r is lighter and bounded inside [e, r] likewise. So e's
// decision depends only on edges up to r: once such an r has arrived, e is decided, and the
// segmentation of a prefix agrees with the whole video's on every decided edge. An edge heavier
// than the threshold of its left component (as that stands when e is taken: earlier, lighter
// edges only, all known) is cut whatever follows, so it is decided at once. A rejected edge
// separates for good, so everything after a final boundary is computed afresh from it.
// Smoothing needs the next frame and a weight the frames after its edge (method 1: 2, method 2: 3),
// so the look-ahead is the frames up to that r, plus those. Inside a long segment, each piece the
// 50-frame cap cuts goes out once its frames are one component for good.
//
// Bounded look-ahead: when `max_lookahead` frames wait (have arrived and are not out), or the
// window since the last final boundary holds 4 x that, the segments so far are cut as if the video ended there (the segment still
// growing is kept open) and `forced_cuts` counts it; such a stream may differ from offline.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "afford_raw/skeleton.hpp"
#include "afford_segmentation/merge_and_sample.hpp"
#include "afford_segmentation/segmentation.hpp"

namespace afford::segmentation {

struct OnlineOptions {
  bool graph = true;           // false: uniform
  GraphOptions graph_options;  // graph
  int uniform_size = 20;       // uniform
  int uniform_offset = 0;
  int min_length = 4;          // merge_short_segments
  int max_lookahead = 300;     // frames (10 s at 30 Hz); 0: unbounded
};

// "m1_k500" / "uniform_20" (with "_o<offset>" when offset > 0): the name a segment carries.
std::string segmentation_name(const OnlineOptions& options);

struct OnlineSegment {
  int index = 0;             // 1-based within the video
  std::vector<int> frames;   // every frame of the merged segment
  std::vector<int> sampled;  // sample_frames(frames)
  bool last_in_video = false;
};

// merge_short_segments, one raw segment at a time: a segment goes out once the next one is known
// not to be appended to it.
class OnlineMerger {
 public:
  explicit OnlineMerger(int min_length) : min_length_(min_length) {}
  std::vector<OnlineSegment> push(std::vector<int> raw_segment);
  std::vector<OnlineSegment> finish();

 private:
  OnlineSegment emit(std::vector<int> frames, bool last);
  int min_length_;
  int raw_count_ = 0, emitted_ = 0;
  std::optional<std::vector<int>> pending_, short_first_;
};

// One video. Throws std::invalid_argument for options offline refuses, and for a frame whose
// number is not after the previous one (the caller drops and counts it).
class OnlineSegmenter {
 public:
  explicit OnlineSegmenter(const OnlineOptions& options);

  std::vector<OnlineSegment> push(const raw::SkeletonFrame& frame);
  std::vector<OnlineSegment> finish();   // the video is over: the rest goes out, the last marked

  int frames() const { return frames_seen_; }
  int forced_cuts() const { return forced_cuts_; }
  int last_frame() const { return last_frame_; }

 private:
  std::vector<OnlineSegment> raw_out(std::vector<std::vector<int>> raw);
  std::vector<std::vector<int>> graph_step(bool at_end);
  void update_weights(bool at_end);
  bool cut_by_left(std::size_t edge) const;

  OnlineOptions o_;
  OnlineMerger merger_;
  int frames_seen_ = 0, last_frame_ = 0, forced_cuts_ = 0;
  bool finished_ = false;
  // Uniform: the frames of the segment being filled.
  std::vector<int> uniform_;
  // Graph: everything from the origin (the first frame after the last final boundary) on.
  std::vector<int> numbers_;          // frame numbers
  std::vector<Descriptor> raw_, smoothed_;
  std::vector<double> weights_;       // final weights, edge t between frames t and t+1
  std::size_t smoothed_final_ = 0;    // smoothed_[0, smoothed_final_) is final
  std::size_t open_emitted_ = 0;      // frames of the window's first segment already out (cap pieces)
  std::optional<Descriptor> before_raw_, before_smoothed_;   // the frame before the origin
  std::optional<double> before_weight_;                        // the edge into the origin
};

}  // namespace afford::segmentation
