// The features of a video as its frames and segments stream in: frame by frame the skeleton, the
// object boxes and centroids (what a Recording holds), segment by segment (its sampled frames)
// the six binned feature maps and the temporal link from the segment before, with thresholds
// given (the model's binStumps*.txt: never fitted at run time). Fed a whole recording and its
// segmentation, it gives exactly the bits `afford featurize` writes with those thresholds.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "afford_dataset/video.hpp"
#include "afford_features/binning.hpp"
#include "afford_features/handedness.hpp"
#include "afford_features/raw_features.hpp"

namespace afford::features {

// dataset_builder's encoding of one segment's raw features and of one temporal link.
dataset::Segment encode_segment(const SegmentRaw& raw, int num_objects, const BinStumps& stumps);
dataset::TemporalLink encode_link(const TemporalRaw& raw, int num_objects, const BinStumps& stumps);

class OnlineVideoFeatures {
 public:
  // `transform`: camera -> world (<id>_globalTransform.txt), as the recording's.
  OnlineVideoFeatures(std::string id, int num_objects, const Eigen::Matrix4d& transform, const BinStumps& stumps,
                      const FeatureOptions& options = {});

  // One frame; frames in ascending order, every object slot present. std::invalid_argument
  // (nothing added) for a frame not after the last one or the wrong number of objects.
  void add_frame(const raw::SkeletonFrame& skeleton, const std::vector<raw::ObjectFrame>& boxes,
                 const std::vector<raw::ObjectCentroid>& centroids);
  bool has_frames(const std::vector<int>& sampled) const;

  struct Output {
    dataset::Segment segment;                  // labels unknown (kUnlabeled)
    std::optional<dataset::TemporalLink> link; // from the previous segment; none for the first
  };
  // The next segment of the video; std::invalid_argument when a sampled frame has not arrived
  // or the frames are empty or not ascending.
  Output next_segment(const std::vector<int>& sampled);

  // occlusion_chunks of the frames so far (the whole video's once it is over).
  std::vector<double> occlusion() const;
  const std::string& id() const { return rec_.id; }
  int num_objects() const { return static_cast<int>(rec_.objects.size()); }
  int segments() const { return segments_; }
  int frames() const { return static_cast<int>(rec_.skeleton.frames.size()); }

 private:
  Recording rec_;
  // With options.canonical_hand: the frames in the mirror and, per frame, whether the left hand
  // has led so far (handedness.hpp).
  Recording mirror_rec_;
  std::optional<Mirror> mirror_;
  LeadingHand lead_;
  std::vector<bool> left_leads_;
  // With options.canonical_body: the person's units after each frame (body_units.hpp).
  BodyUnits units_;
  std::vector<BodyScale> scales_;
  const BinStumps* stumps_;
  FeatureOptions options_;
  std::vector<int> previous_;   // the previous segment's sampled frames
  int segments_ = 0;
};

}  // namespace afford::features
