// The six raw feature maps of the paper's Table 1 (Section "Features") as the authors' featgenSeg
// computes them (featureGenerationForSegments.cpp with features.cpp for the per-frame node
// features and features_multiFrame.cpp for the edge and temporal ones), per segment of sampled
// frames f0..f(n-1). This header owns the column layout; conventions:
//   m_a = floor(n/2) (node features), m_b = floor((n-1)/2) (edge and temporal features);
//   c = object centroid (world mm); J = the 8 world joints (neck, torso, LS, LE, RS, RE, LH, RH:
//   OpenNI with y/z swapped, times T); L = the same joints head-local; sq = squared distance;
//   every "/n" divides by the number of sampled frames.
//   object (18):          box(m_a) 4, t1..t6(m_a) 6, c(m_a) 3, (c(f0)-c(fn-1))/n 3,
//                         sq(c(f0),c(fn-1))/n, sum sq(c(ft-1),c(ft))/n
//   sub-activity (63):    hands rel head/torso, feet rel torso (/1000, m), 4 zeros (the code's
//                         empty hand-height history), head lean (deg), then per joint J_k:
//                         (J(f0)-J(fn-1))/n 3, sq/n, sum sq/n
//                         (103 with the paper's 40 body-pose quaternions placed first)
//   object-object (20):   g = [ci-cj, sq(ci,cj)] at f0, m_b, fn-1, min/n, max/n
//   object-sub-activity (40): h = [sq(J_k, c)]_k at f0, m_b, fn-1, min/n, max/n
//   temporal object (4):  [sq(cB,cA), czB-czA, sq/D, dz/D], A, B the m_b frames of s-1 and s,
//                         D their frame-number gap
//   temporal sub-activity (16): [sq(L_k(B),L_k(A)), sq/D] per joint
// Values are rounded to 6 significant digits, as the code's raw files were before binning.
#pragma once

#include <vector>

#include "afford_features/body_units.hpp"
#include "afford_features/recording.hpp"

namespace afford::features {

inline constexpr int kObjectRaw = 18, kSkeletonRaw = 63, kSkeletonRawWithPose = 103, kObjectObjectRaw = 20,
                     kObjectSkeletonRaw = 40, kTemporalObjectRaw = 4, kTemporalSkeletonRaw = 16;

struct FeatureOptions {
  bool body_pose_quaternions = false;  // the paper's 103-dim sub-activity node
  bool round_to_6_digits = true;
  // The code initialises the edge max to FLT_MIN (1.1755e-38), so a component negative in every
  // frame gives ~1e-39 instead of its max. Off by default (true max); on to match the originals.
  bool flt_min_max_bug = false;
  // Each segment in the canonical frame of handedness.hpp (the right hand leads; a left-handed
  // person's segments are mirrored). Off: the frames as recorded, as the authors' code.
  bool canonical_hand = true;
  // Positions on the body and all motion in units of the person's size and pace
  // (body_units.hpp). Off (the default: measured, no gain on the simulated test bed,
  // afford_evaluation/README.md): millimetres and frames as recorded, as the authors' code.
  bool canonical_body = false;
};

struct SegmentRaw {
  std::vector<std::vector<double>> object;                      // [k] 18
  std::vector<double> skeleton;                                 // 63 or 103
  std::vector<std::vector<std::vector<double>>> object_object;  // [i][j] 20 (i == j empty)
  std::vector<std::vector<double>> object_skeleton;             // [k] 40
};

struct TemporalRaw {
  std::vector<std::vector<double>> object;  // [k] 4
  std::vector<double> skeleton;             // 16
};

// Per-frame quantities of one sampled frame (precomputed once per frame).
struct FrameData {
  int frame = 0;
  const raw::SkeletonFrame* skeleton = nullptr;
  std::array<Eigen::Vector3d, 8> world_joints;  // J
  std::array<Eigen::Vector3d, 8> local_joints;  // L
  std::vector<Eigen::Vector3d> centroids;       // c per object
  std::vector<const raw::ObjectFrame*> boxes;   // per object
};

FrameData frame_data(const Recording& rec, int frame);

// `body`: the factors of the person's units (body_units.hpp; {1, 1} = as recorded).
SegmentRaw segment_features(const std::vector<FrameData>& frames, const FeatureOptions& options,
                            const BodyScale& body = {});
TemporalRaw temporal_features(const std::vector<FrameData>& previous, const std::vector<FrameData>& current,
                              const FeatureOptions& options, const BodyScale& body = {});

// Features of every segment (sampled frames) of a recording and the temporal links between
// consecutive segments (with canonical_hand, a link is seen in the frame of the segment it leads
// into; with canonical_body, measured in the units of the segment it leads into). Throws std::invalid_argument naming the video and frame when a sampled
// frame has no skeleton line.
struct VideoRaw {
  std::vector<SegmentRaw> segments;
  std::vector<TemporalRaw> temporal;  // segments.size()-1
  std::vector<bool> mirrored;         // per segment: seen in the mirror (canonical_hand)
};
VideoRaw video_features(const Recording& rec, const std::vector<std::vector<int>>& sampled,
                        const FeatureOptions& options);

// Whether a segment with these sampled frames is seen in the mirror: the left hand leads at its
// last sampled frame (`leads`: left_hand_leads(rec), handedness.hpp).
bool left_hand_leads_at(const Recording& rec, const std::vector<bool>& leads, const std::vector<int>& sampled);

// The person's units for a segment with these sampled frames: those after its last sampled frame
// (`scales`: body_scales(rec), body_units.hpp); {1, 1} when there is none.
BodyScale body_scale_at(const Recording& rec, const std::vector<BodyScale>& scales, const std::vector<int>& sampled);

double round_to_6_digits(double v);

}  // namespace afford::features
