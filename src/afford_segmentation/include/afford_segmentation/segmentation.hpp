// Temporal segmentation of a CAD-120 recording (paper, Section "Temporal Segmentation"; the
// authors' segmentation_skel.cpp, "the code" below).
// A segmentation is a list of segments, each the frame numbers (as in the skeleton file, 1-based)
// it covers, in order.
//
// Graph-based (Felzenszwalb & Huttenlocher on the chain of frames):
//   descriptor: 8 upper-body joints (neck, torso, L/R shoulder, L/R elbow, L/R hand) head-local,
//               R_head^T (p - p_head), raw OpenNI mm (24 values per frame)
//   smoothing:  window 3 per coordinate. Median (default, the paper) uses the unfiltered
//               neighbours; SequentialMinimum is the released code: it takes the sorted element
//               at index 3/2-1 = 0 (the minimum) and filters in place, so frame t sees the already
//               filtered frame t-1
//   weights:    method 1: distance between consecutive descriptors; method 2: rate of change, the
//               distance between consecutive differences d(t-1,t) and d(t,t+1).
//               Euclidean (default, the paper) or Squared (the code: the squared norm)
//   merge:      edges sorted ascending; A and B merge when w <= thr(A) and w <= thr(B); thr starts at
//               k and becomes w + k/|C| after a merge
//   last frame: the code never assigns the last frame (vertices 0..n-2); by default we keep it
//               (method 2's last edge reuses the previous edge's rate of change)
//   cap:        any segment is cut every 50 frames (51st, 101st, ... frame starts a new one)
#pragma once

#include <array>
#include <string>
#include <vector>

#include "afford_raw/label_files.hpp"
#include "afford_raw/skeleton.hpp"

namespace afford::segmentation {

using Segments = std::vector<std::vector<int>>;

enum class Filter { None, Median, SequentialMinimum };
enum class Distance { Euclidean, Squared };

struct GraphOptions {
  int method = 1;          // 1: joint-position distance, 2: rate of change
  double k = 500;
  Filter filter = Filter::Median;
  Distance distance = Distance::Euclidean;
  bool drop_last_frame = false;  // the released code's behaviour
  bool float_weights = false;    // the code's 32-bit weights (changes ties only)
  int max_segment_length = 50;   // 0: no cap

  // The released code: minimum filter, squared weights, last frame dropped, float weights.
  static GraphOptions released_code(int method, double k);
};

using Descriptor = std::array<double, 24>;
// The 8 head-local joints of every frame.
std::vector<Descriptor> skeleton_descriptors(const raw::Skeleton& skeleton);
void smooth(std::vector<Descriptor>& d, Filter filter);
// Chain edge weights w[t] between frames t and t+1 (size n-1), per method and distance.
std::vector<double> chain_weights(const std::vector<Descriptor>& d, int method, Distance distance);
// Felzenszwalb on a chain of n vertices: the first vertex of each component, ascending.
std::vector<int> felzenszwalb_chain(const std::vector<double>& weights, double k, bool float_weights = false);

Segments graph_segmentation(const raw::Skeleton& skeleton, const GraphOptions& options);

// One segment per labeling interval (the ground truth), frames start..end inclusive.
Segments ground_truth_segmentation(const std::vector<raw::LabeledInterval>& intervals);
// Uniform: an `offset`-frame first segment when offset > 0, then `size`-frame segments.
Segments uniform_segmentation(const std::vector<int>& frames, int size, int offset);

// Cuts every segment longer than `cap` frames into pieces of `cap` (0: unchanged).
Segments cap_segments(const Segments& segments, int cap);

}  // namespace afford::segmentation
