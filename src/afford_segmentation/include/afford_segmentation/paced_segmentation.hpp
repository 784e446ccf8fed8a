// Pace-following segmentations: beyond the paper. Its uniform segmentation cuts a fixed number of
// frames and its graph segmentation caps segments at 50 frames, so a slow person's sub-activities
// are cut into more segments than a fast one's: the sub-activity durations in segments, which the
// model's temporal edges learn, then fall outside what the training people showed. (On the
// simulated test bed the left-handed style's sub-activities last 53 frames against 36-46 for the
// others: 24.4 uniform segments per video against 17.5-21.0, and 14.5 graph segments against
// 11.7-12.9 of which 186 capped against 118-143.) Felzenszwalb's merge rule on the chain is itself
// about invariant to a stretch of time (every weight divided by r and every component r times as
// long leave w <= Int + k/|C| unchanged), so the cap is what does not follow the person.
//
// Here the window (uniform) and the cap (graph) are lengths at a reference body pace
// (person_pace.hpp): a window starting at a frame is `length * reference / pace` frames, the pace
// being the person's body pace after the frames before that one (causal: a window's length is
// known when it starts), clamped to [min_factor, max_factor] of the length; before a hand has
// moved the length is as given. The reference is a constant of the model (a pace of the training
// people: afford segment --test-subject fits it on the other subjects' recordings).
#pragma once

#include <vector>

#include "afford_raw/skeleton.hpp"
#include "afford_segmentation/segmentation.hpp"

namespace afford::segmentation {

struct PaceOptions {
  bool follow = false;     // false: the paper's fixed lengths
  double reference = 0;    // body pace (mm per frame of a kNominalBodyMm person) of the lengths given
  double min_factor = 0.5, max_factor = 2;
  // > 0: the pace of every window, measured beforehand (the person's over their recordings,
  // segment_recordings' PaceSource::Person), instead of this recording's pace so far.
  double person_pace = 0;
};

// std::invalid_argument unless reference > 0 and 0 < min_factor <= 1 <= max_factor.
void check_pace_options(const PaceOptions& options);

// Per skeleton frame index i: the body pace after frames 0..i-1 (0 before any hand moved).
std::vector<double> body_pace_before(const raw::Skeleton& skeleton);
// The pace each frame's window follows: body_pace_before, or options.person_pace everywhere.
std::vector<double> window_paces(const raw::Skeleton& skeleton, const PaceOptions& options);

// `length` frames stretched to the person's pace (>= 1).
int paced_length(int length, double pace, const PaceOptions& options);

// uniform_segmentation whose windows follow the pace (the `offset` first segment stays fixed).
Segments paced_uniform_segmentation(const raw::Skeleton& skeleton, int size, int offset,
                                    const PaceOptions& options);

// cap_segments whose cap follows the pace at each piece's first frame (0: unchanged).
Segments paced_cap_segments(const Segments& segments, int cap, const raw::Skeleton& skeleton,
                            const PaceOptions& options);

}  // namespace afford::segmentation
