// The MRF of an inference window: segments [first, n) of a video, conditioned on the fixed labels
// of segment first-1 (online_labeler.hpp, "Inference window"). Built from the potentials of the
// segments [first-1, n): the window's nodes and edges keep their tables; each edge from the fixed
// segment into the window (the temporal edges) becomes part of the unary table of its window end,
// evaluated at the fixed label; edges inside the fixed segment are constant and left out.
#pragma once

#include <vector>

#include "afford_dataset/video.hpp"
#include "afford_mrf/labeling.hpp"
#include "afford_mrf/model_options.hpp"
#include "afford_mrf/potentials.hpp"

namespace afford::streaming {

// Segments [first, last) of `video` and the temporal links between them, as a video of its own.
dataset::Video sub_video(const dataset::Video& video, int first, int last);

// `context` = the potentials of sub_video(video, first - 1, n); `fixed` = the labels of segment
// first-1 (sub_activity[0] and affordance[0] of a one-segment Labeling). The result's graph is
// build_graph(sub_video(video, first, n), options).
mrf::Potentials condition_on_first_segment(const mrf::Potentials& context, const mrf::Labeling& fixed,
                                           const dataset::Video& window, const mrf::ModelOptions& options);

}  // namespace afford::streaming
