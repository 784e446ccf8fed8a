// The one place that knows the binary feature layout of a CAD-120 segment (the released CAD120.mat
// and the paper's Section "Features"; 10 thermometer bits per raw feature, the raw features as
// afford_features/raw_features.hpp lists them): block sizes, the object-slot count, and the offsets
// of the blocks in the released 7530-bit segment vector and 360-bit temporal vector.
#pragma once

namespace afford::dataset {

struct FeatureLayout {
  int max_objects = 5;
  int object_node = 180;            // 18 raw features x 10 bins
  int sub_activity_node = 630;      // 63 raw x 10 (1030 with the paper's 40 body-pose quaternions)
  int object_object = 200;          // 20 raw x 10, per ordered pair
  int object_sub_activity = 400;    // 40 raw x 10, per object
  int temporal_object = 40;         // 4 raw x 10, per object
  int temporal_sub_activity = 160;  // 16 raw x 10

  int ordered_pairs() const { return max_objects * (max_objects - 1); }
  // Offsets inside one segment's flat vector (CAD120.mat `X`).
  int object_node_offset() const { return 0; }
  int sub_activity_node_offset() const { return max_objects * object_node; }
  int object_object_offset() const { return sub_activity_node_offset() + sub_activity_node; }
  int object_sub_activity_offset() const {
    return object_object_offset() + ordered_pairs() * object_object;
  }
  int segment_length() const {  // 7530 for the released features
    return object_sub_activity_offset() + max_objects * object_sub_activity;
  }
  // Offsets inside the temporal part that follows a segment in `Xt`.
  int temporal_object_offset() const { return 0; }
  int temporal_sub_activity_offset() const { return max_objects * temporal_object; }
  int temporal_length() const {  // 360 for the released features
    return temporal_sub_activity_offset() + temporal_sub_activity;
  }

  bool operator==(const FeatureLayout& o) const {
    return max_objects == o.max_objects && object_node == o.object_node &&
           sub_activity_node == o.sub_activity_node && object_object == o.object_object &&
           object_sub_activity == o.object_sub_activity && temporal_object == o.temporal_object &&
           temporal_sub_activity == o.temporal_sub_activity;
  }
  bool operator!=(const FeatureLayout& o) const { return !(*this == o); }
};

// Slot of the ordered object pair (i, j), i != j, in the object-object block list of the released
// files: first the pairs i<j in lexicographic order over the n objects of the video, then the same
// pairs reversed. n(n-1) blocks are used, the rest stay zero.
inline int object_pair_slot(int i, int j, int n) {
  int k = 0;
  const int lo = i < j ? i : j, hi = i < j ? j : i;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b, ++k)
      if (a == lo && b == hi) return i < j ? k : k + n * (n - 1) / 2;
  return -1;
}

}  // namespace afford::dataset
