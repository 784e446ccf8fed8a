// Body units: the paper's features (Table 1) measure the skeleton in millimetres and its motion
// per sampled frame, so a model trained on people of one size and pace meets a taller or slower
// one outside the range it has seen (on the simulated test bed the left-handed subject, 1820 mm
// and 0.85 of the pace, against 1580-1750 mm and 1.0-1.25 for the others: about 3 points).
// Each segment's features are therefore measured in units of the person:
//   length  positions on the body (hands relative to head and torso, feet relative to the
//           torso) times kNominalBodyMm / B, B = the person's upper-body size
//           |head - torso| + |left shoulder - right shoulder|, the median over the video's first
//           kBodyFrames skeleton frames with those joints tracked (those that have arrived);
//   pace    motion (joint and object displacements per sampled frame, their squares, the
//           temporal links' changes) times kNominalPace / P, P = the mean hand speed (mm per
//           frame over kPaceLag frames, the faster hand) over the frames so far where a hand
//           moves faster than kMovingMmPerFrame (in the person's size); 1 until a hand has moved. P is a speed of the
//           person's own size, so motion needs no length factor: scaling a person by k scales
//           their motion and P alike.
// Both are causal (the frames up to a segment's last sampled frame), so the offline features and
// the online ones, segment by segment, agree by construction. Positions of objects and
// distances between joints and objects stay in millimetres: the table does not grow with the
// person.
#pragma once

#include <array>
#include <deque>
#include <vector>

#include <Eigen/Core>

#include "afford_features/recording.hpp"

namespace afford::features {

inline constexpr double kNominalBodyMm = 830;  // 0.49 of a 1.70 m person's height
inline constexpr int kBodyFrames = 30;
inline constexpr double kNominalPace = 10;  // mm per frame
inline constexpr int kPaceLag = 10;
// Well above the skeleton's jitter over kPaceLag frames; for a person of kNominalBodyMm (the
// threshold grows with the person, so that a person scaled by k moves in the same frames).
inline constexpr double kMovingMmPerFrame = 3;

// The factors a segment's features are multiplied by (1, 1: millimetres and frames as recorded).
struct BodyScale {
  double length = 1;  // kNominalBodyMm / B
  double pace = 1;    // kNominalPace / P
};

// The person's size and pace, fed frame by frame.
class BodyUnits {
 public:
  void add(const raw::SkeletonFrame& s);
  // After the frames added so far.
  BodyScale scale() const;

 private:
  double size() const;  // B so far, mm (kNominalBodyMm before any tracked frame)
  std::vector<double> sizes_;  // upper-body size of the first kBodyFrames frames
  std::array<std::deque<Eigen::Vector3d>, 2> hands_;  // the last kPaceLag + 1 positions per hand
  double moving_sum_ = 0;
  long moving_frames_ = 0;
};

// Per skeleton frame (rec.skeleton.frames order): the scale after the frames up to it.
std::vector<BodyScale> body_scales(const Recording& rec);

}  // namespace afford::features
