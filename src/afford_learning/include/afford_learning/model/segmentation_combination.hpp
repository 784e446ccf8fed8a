// Several temporal segmentations of one video combined (paper, Section "Multiple
// Segmentations", Eqs. combinedObj, model2, inference1-2). Each hypothesis h_n (a segmentation
// with its own SSVM, weights w_n) labels its own segments; theta_n^k, the confidence in
// hypothesis n's label k, weighs their votes on each frame:
//   g(y^n, y; theta_n) = lambda sum_frames sum_k theta_n^k [y^n(f) = k] [y(f) = k]
// over the sub-activity frames and every object's affordance frames (y^n(f): the label of the
// segment of h_n that holds frame f), and inference maximises the joint objective
//   J = sum_n [ w_n . Psi(x^n, y^n) + g(y^n, y; theta_n) ]
// by alternating inference1 (each y^n by exact MAP of its MRF with g added to its node scores,
// y fixed) and inference2 (y by the theta-weighted vote on each frame, the y^n fixed). Each step
// maximises J over its own variables, so J never decreases; the loop stops when a vote changes
// no frame (converged) or after max_iterations.
//
// Choices the paper leaves open (src/afford_evaluation/README.md has the table):
// - lambda = agreement_weight / (the video's mean segment length over its hypotheses): a
//   segment that agrees on all its frames gains about theta, the scale of one node's loss in
//   the SSVM's margin, whatever the frame rate or segment length.
// - theta (Eq. model2, min 1/2 |theta|^2 - sum_n g(y^n, y; theta_n) s.t. sum_n theta_n^k = 1,
//   on held-out videos the SSVMs were not trained on): the problem splits by class k; with g in
//   frame counts theta would grow with the videos' length, so the counts are divided by the
//   class's true frames (c_n^k = hypothesis n's recall of k), and theta >= 0 is added (a
//   negative confidence would reward disagreement). Then theta^k is the Euclidean projection of
//   c^k onto the probability simplex, the QP's exact solution. A class with no held-out frame
//   gets equal weights.
// - Initial point: each y^n by plain MAP (g = 0), then the vote. Vote ties keep the previous
//   label, then the smallest class.
#pragma once

#include <vector>

#include "afford_inference/engine.hpp"
#include "afford_mrf/frame_labels.hpp"
#include "afford_mrf/potentials.hpp"

namespace afford::learning {

// theta: [hypothesis][class], every entry >= 0, each class's entries summing to 1.
struct CombinationWeights {
  std::vector<std::vector<double>> sub_activity, affordance;
  int hypotheses() const { return static_cast<int>(sub_activity.size()); }
};

CombinationWeights uniform_combination_weights(int hypotheses);

// The Euclidean projection onto {x >= 0, sum x = 1} (Duchi et al., ICML 2008).
std::vector<double> project_to_simplex(const std::vector<double>& c);

// One held-out video: its true frame labels and each hypothesis's predicted ones.
struct HeldOutVideo {
  mrf::FrameLabels truth;
  std::vector<mrf::FrameLabels> predicted;  // [hypothesis]
};

// theta from held-out videos (above). Throws std::invalid_argument for no hypotheses or a video
// with another number of them.
CombinationWeights learn_combination_weights(const std::vector<HeldOutVideo>& videos, int hypotheses);

// One hypothesis of a video: its MRF under its own SSVM, and its segments' frames.
struct Hypothesis {
  const mrf::Potentials* potentials = nullptr;
  mrf::SegmentFrames frames;
};

struct CombinationOptions {
  int max_iterations = 20;
  double agreement_weight = 1.0;
};

struct CombinationResult {
  mrf::FrameLabels labels;                // y, over the frames any hypothesis covers
  std::vector<mrf::Labeling> hypotheses;  // y^n
  int iterations = 0;                     // (inference1, inference2) rounds after the initial point
  bool converged = false;
  double lambda = 0;
  // J at the initial point, then after each inference1 and each inference2.
  std::vector<double> objective;
};

// Throws std::invalid_argument for no hypotheses, a weight table of another size, a hypothesis
// without potentials or whose frame ranges do not match its segments.
CombinationResult combine_segmentations(const std::vector<Hypothesis>& hypotheses,
                                        const CombinationWeights& theta, const inference::Engine& engine,
                                        int num_objects, const CombinationOptions& options = {});

// J of the given labels (the result's objective entries are this function's values).
double joint_objective(const std::vector<Hypothesis>& hypotheses, const CombinationWeights& theta,
                       const std::vector<mrf::Labeling>& labelings, const mrf::FrameLabels& labels,
                       int num_objects, double lambda);

}  // namespace afford::learning
