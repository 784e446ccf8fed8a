// A person's size and pace, measured from their skeleton causally (the frames so far): what
// afford_features' body units (--body-units) divide the features by, and what the pace-following
// segmentations (paced_segmentation.hpp) stretch their windows by. One place for both.
//   size  B = |head - torso| + |left shoulder - right shoulder|, the median over the video's first
//         kBodyFrames skeleton frames with those joints tracked (those that have arrived so far);
//         kNominalBodyMm before any.
//   speed P = the mean hand speed (mm per frame over kPaceLag frames, the faster hand) over the
//         frames so far where a hand moves faster than kMovingMmPerFrame (in the person's size);
//         0 until a hand has moved. A speed of the person's own size: a person scaled by k moves
//         k times as many mm per frame.
//   body pace  P * kNominalBodyMm / B: the speed in body sizes per frame, written as the mm per
//         frame of a kNominalBodyMm person. A taller person covers more mm in the same time, so
//         the time a movement takes follows the body pace, not P (on the simulated test bed the
//         left-handed style, 1820 mm at 0.85 of the pace, has P 12.1 against 12.8-14.2 but a body
//         pace of 11.3 against 13.2-14.8, and its sub-activities last 1.2-1.3 times the others').
#pragma once

#include <array>
#include <deque>
#include <vector>

#include <Eigen/Core>

#include "afford_raw/skeleton.hpp"

namespace afford::segmentation {

inline constexpr double kNominalBodyMm = 830;  // 0.49 of a 1.70 m person's height
inline constexpr int kBodyFrames = 30;
inline constexpr int kPaceLag = 10;
// Well above the skeleton's jitter over kPaceLag frames; for a person of kNominalBodyMm (the
// threshold grows with the person, so that a person scaled by k moves in the same frames).
inline constexpr double kMovingMmPerFrame = 3;

// Fed frame by frame; every accessor gives the value after the frames added so far.
class PersonPace {
 public:
  void add(const raw::SkeletonFrame& s);
  double size() const;        // B, mm
  bool moved() const { return moving_frames_ > 0; }
  double hand_speed() const;  // P, mm per frame (0 until moved)
  double body_pace() const;   // P * kNominalBodyMm / B (0 until moved)

 private:
  std::vector<double> sizes_;  // upper-body size of the first kBodyFrames tracked frames
  std::array<std::deque<Eigen::Vector3d>, 2> hands_;  // the last kPaceLag + 1 positions per hand
  double moving_sum_ = 0;
  long moving_frames_ = 0;
};

// The body pace of a whole recording (after its last frame; 0 when no hand ever moved).
double recording_body_pace(const raw::Skeleton& skeleton);

}  // namespace afford::segmentation
