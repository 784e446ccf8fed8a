// Body units: the paper's features (Table 1) measure the skeleton in millimetres and its motion
// per sampled frame, so a model trained on people of one size and pace meets a taller or slower
// one outside the range it has seen (on the simulated test bed the left-handed subject, 1820 mm
// and 0.85 of the pace, against 1580-1750 mm and 1.0-1.25 for the others: about 3 points).
// Each segment's features are therefore measured in units of the person:
//   length  positions on the body (hands relative to head and torso, feet relative to the
//           torso) times kNominalBodyMm / B, B = the person's upper-body size
//           (afford_segmentation's person_pace.hpp: |head - torso| + |left shoulder - right
//           shoulder|, the median over the video's first kBodyFrames tracked frames);
//   pace    motion (joint and object displacements per sampled frame, their squares, the
//           temporal links' changes) times kNominalPace / P, P = the person's hand speed
//           (person_pace.hpp: the faster hand's mean mm per frame over kPaceLag frames where a
//           hand moves); 1 until a hand has moved. P is a speed of the person's own size, so
//           motion needs no length factor: scaling a person by k scales their motion and P alike.
// Both are causal (the frames up to a segment's last sampled frame), so the offline features and
// the online ones, segment by segment, agree by construction. Positions of objects and
// distances between joints and objects stay in millimetres: the table does not grow with the
// person.
#pragma once

#include <vector>

#include "afford_features/recording.hpp"
#include "afford_segmentation/person_pace.hpp"

namespace afford::features {

using segmentation::kBodyFrames;
using segmentation::kMovingMmPerFrame;
using segmentation::kNominalBodyMm;
using segmentation::kPaceLag;
inline constexpr double kNominalPace = 10;  // mm per frame

// The factors a segment's features are multiplied by (1, 1: millimetres and frames as recorded).
struct BodyScale {
  double length = 1;  // kNominalBodyMm / B
  double pace = 1;    // kNominalPace / P
};

// The person's size and pace, fed frame by frame.
class BodyUnits {
 public:
  void add(const raw::SkeletonFrame& s) { person_.add(s); }
  // After the frames added so far.
  BodyScale scale() const;

 private:
  segmentation::PersonPace person_;
};

// Per skeleton frame (rec.skeleton.frames order): the scale after the frames up to it.
std::vector<BodyScale> body_scales(const Recording& rec);

}  // namespace afford::features
