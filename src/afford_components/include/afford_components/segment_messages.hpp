// The one place that converts between afford_msgs and the libraries' types for the labeling path:
// a dataset::Segment with the TemporalLink into it <-> afford_msgs/SegmentFeatures, and a
// streaming::Update -> afford_msgs/LabelUpdate. Shared by FeatureSource and Labeling (and their
// tests), so the two ends cannot disagree on the layout.
//
// Wire conventions: labels are the 0-based ids of labels.hpp, Labels_Constants::UNKNOWN (255) for
// "none" (kUnlabeled = -1 in the libraries); segment indices are 1-based on the wire, 0-based in
// the libraries; frames 1-based inclusive.
#pragma once

#include <afford_msgs/msg/LabelUpdate.h>
#include <afford_msgs/msg/SegmentFeatures.h>

#include <optional>
#include <string>
#include <vector>

#include "afford_dataset/feature_layout.hpp"
#include "afford_dataset/video.hpp"
#include "afford_streaming/online_labeler.hpp"
#include "afford_streaming/playback_plan.hpp"

namespace afford_components {

// What a feature source knows about one segment besides its features.
struct SegmentContext {
  std::string segmentation;                 // "groundtruth", "m1_100", ...
  std::vector<std::string> object_types;    // per object slot; may be empty
  builtin_interfaces::msg::Time stamp;      // the segment's last frame
};

// Segment `planned.index` of `video` (its features, the temporal link into it, the ground truth,
// the occlusion with the last segment).
afford_msgs::msg::SegmentFeatures to_message(const afford::dataset::Video& video,
                                             const afford::streaming::PlannedSegment& planned,
                                             const afford::dataset::FeatureLayout& layout,
                                             const SegmentContext& context);

// A received segment, in the libraries' types.
struct ReceivedSegment {
  std::string video_id;
  int number = 0;                            // 1-based
  bool last = false;
  int num_objects = 0;
  afford::dataset::FeatureLayout layout;
  afford::dataset::Segment segment;          // ground truth in sub_activity / affordances
  std::optional<afford::dataset::TemporalLink> link;  // present iff number > 1
};

// Throws streaming::StreamError(malformed) naming the field for what the message cannot mean: an
// empty video id, index 0, block lists whose length is not what num_objects says, a label id out
// of range, more objects than any layout allows. Bit-level checks are the labeler's
// (streaming::check_segment), against the model's layout.
ReceivedSegment from_message(const afford_msgs::msg::SegmentFeatures& message);

// The LabelUpdate of `update`: `segments[k]` is the TemporalSegment of the video's segment k (as
// received), `object_types` per slot.
afford_msgs::msg::LabelUpdate to_message(const afford::streaming::Update& update,
                                         const std::vector<afford_msgs::msg::TemporalSegment>& segments,
                                         const std::vector<std::string>& object_types,
                                         const std::vector<double>& occlusion);

uint8_t label_to_wire(int label);   // -1 -> UNKNOWN
int label_from_wire(uint8_t label); // UNKNOWN -> -1

}  // namespace afford_components
