// The typed per-video CAD-120 data every stage after feature extraction works on: one video's
// temporal segments with their binary features (sparse: the indices of the bits that are 1) and
// labels. Filled by the CAD120.mat reader, the per-segment text reader, and our own featurizer;
// read by the MRF model, the learner and the evaluator. Layout facts live in feature_layout.hpp.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "afford_dataset/feature_layout.hpp"

namespace afford::dataset {

// Indices (0-based, ascending, unique) of the 1-bits of one binary feature block.
using SparseBits = std::vector<std::uint16_t>;

inline constexpr int kUnlabeled = -1;  // a node whose label is unknown (skipped by loss and metrics)

// One temporal segment: object nodes, the sub-activity node and the edges inside the segment.
struct Segment {
  std::vector<SparseBits> object_node;                  // [object slot], layout.object_node bits
  SparseBits sub_activity_node;                         // layout.sub_activity_node bits
  std::vector<std::vector<SparseBits>> object_object;   // [i][j], i != j (i == j left empty)
  std::vector<SparseBits> object_sub_activity;          // [object slot]
  int sub_activity = kUnlabeled;                        // 0-based, SubActivity order
  std::vector<int> affordances;                         // [object slot], 0-based, Affordance order

  bool operator==(const Segment& o) const {
    return object_node == o.object_node && sub_activity_node == o.sub_activity_node &&
           object_object == o.object_object && object_sub_activity == o.object_sub_activity &&
           sub_activity == o.sub_activity && affordances == o.affordances;
  }
  bool operator!=(const Segment& o) const { return !(*this == o); }
};

// The temporal edges from segment s-1 to segment s (stored at index s-1).
struct TemporalLink {
  std::vector<SparseBits> object;  // [object slot], layout.temporal_object bits
  SparseBits sub_activity;         // layout.temporal_sub_activity bits

  bool operator==(const TemporalLink& o) const {
    return object == o.object && sub_activity == o.sub_activity;
  }
  bool operator!=(const TemporalLink& o) const { return !(*this == o); }
};

struct Video {
  std::string id;                    // 10-digit video id, leading zeros kept
  int subject = 0;                   // 1, 3, 4 or 5; 0 when unknown
  int activity = kUnlabeled;         // high-level activity, 0-based, Activity order
  int num_objects = 0;               // objects fill slots 0..num_objects-1
  std::vector<Segment> segments;
  std::vector<TemporalLink> temporal;      // size segments.size()-1 (empty for one segment)
  std::vector<double> occlusion;           // per-chunk occluded-object fraction (10 chunks), may be empty

  // Sizes every reader guarantees (and writers expect): object_node, object_sub_activity,
  // affordances and TemporalLink::object have num_objects entries; object_object is
  // num_objects x num_objects with the diagonal empty. Slots >= num_objects do not exist.
  bool operator==(const Video& o) const {
    return id == o.id && subject == o.subject && activity == o.activity &&
           num_objects == o.num_objects && segments == o.segments && temporal == o.temporal &&
           occlusion == o.occlusion;
  }
  bool operator!=(const Video& o) const { return !(*this == o); }
};

// A whole features folder: the layout its bits follow and its videos.
struct Dataset {
  FeatureLayout layout;
  std::string source;                // the file or folder it was read from, for messages
  std::vector<Video> videos;
  // What the reader noticed and handled without failing (a video with no high-level label, no
  // subject, ...), one line each, for `afford dataset info` and logs.
  std::vector<std::string> notes;

  const Video* find(const std::string& id) const {
    for (const auto& v : videos) if (v.id == id) return &v;
    return nullptr;
  }
};

}  // namespace afford::dataset
