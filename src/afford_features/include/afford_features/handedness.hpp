// Handedness: the features of the paper (Table 1) name the left and the right hand, so a model
// trained on right-handed people meets a left-handed one with its hands swapped (on the simulated
// test bed the sub-activity accuracy of the left-handed subject fell from ~76 % to 29 %). Each
// segment's features are therefore computed in a canonical frame in which the leading hand is
// the right one: when the left hand has led so far, the segment is seen in the mirror.
//
// The mirror is the reflection about the person's sagittal plane, taken as the vertical plane of
// the camera's image (normal: the camera's x axis) through the torso of the video's first frame;
// left and right joints swap. It maps
//   skeleton (OpenNI mm): x -> 2 x0 - x, joint frames R -> M R M (M = diag(-1, 1, 1): still
//                         rotations), left <-> right joints with their confidences;
//   object centroids (world mm): reflected about the same plane;
//   object boxes (pixels): u -> 2 u0 - u (u0: the torso's image column; exact for a plane through
//                         the camera, about 3 px off for the ~40 mm a person stands beside it),
//                         the tracker's 2-D affine conjugated by the flip (a12, a21, tx negated).
// The leading hand is decided causally, from the frames up to a segment's last sampled frame
// (the offline features and the online ones, segment by segment, agree by construction): the
// hand whose position relative to the torso has strayed furthest from where it was at the first
// frame, when it leads by more than kLeadMarginMm; until then (both hands at rest) the frame is
// left as recorded.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "afford_features/recording.hpp"

namespace afford::features {

inline constexpr double kLeadMarginMm = 100;

class Mirror {
 public:
  // The plane through the torso of `first` (the video's first skeleton frame).
  Mirror(const raw::SkeletonFrame& first, const Eigen::Matrix4d& camera_to_world);
  raw::SkeletonFrame skeleton(const raw::SkeletonFrame& s) const;
  raw::ObjectFrame box(const raw::ObjectFrame& b) const;
  raw::ObjectCentroid centroid(const raw::ObjectCentroid& c) const;

 private:
  double x0_ = 0;              // OpenNI x of the plane
  double u0_ = 0;              // image column of the plane at the torso
  Eigen::Vector3d normal_;     // world
  Eigen::Vector3d point_;      // world, on the plane
};

// The whole recording in the mirror (an empty skeleton gives an empty copy).
Recording mirrored(const Recording& rec);

// Which hand has led up to each frame, fed frame by frame.
class LeadingHand {
 public:
  void add(const raw::SkeletonFrame& s);
  // True when, over the frames added so far, the left hand leads by more than kLeadMarginMm.
  bool left() const { return left_ > right_ + kLeadMarginMm; }

 private:
  bool started_[2] = {false, false};
  Eigen::Vector3d first_[2];
  double left_ = 0, right_ = 0;  // largest displacement so far, mm
};

// Per skeleton frame (rec.skeleton.frames order): whether the left hand has led up to it.
std::vector<bool> left_hand_leads(const Recording& rec);

}  // namespace afford::features
