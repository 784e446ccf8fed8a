#include <gtest/gtest.h>

#include <afford_test_support/cad120.hpp>
#include <numeric>

#include "afford_raw/segmentation_files.hpp"
#include "afford_segmentation/merge_and_sample.hpp"

using namespace afford;
using namespace afford::segmentation;

namespace {
std::vector<int> range(int a, int b) {
  std::vector<int> v(b - a + 1);
  std::iota(v.begin(), v.end(), a);
  return v;
}
}  // namespace

TEST(Merge, ShortSegmentsJoinTheirNeighbours) {
  // Lengths 2, 10, 3, 8, 1: the first is prepended to the second, the 3 and the 1 are appended
  // to the segment before them.
  const Segments s = {range(1, 2), range(3, 12), range(13, 15), range(16, 23), range(24, 24)};
  const Segments m = merge_short_segments(s, 4);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0], range(1, 15));
  EXPECT_EQ(m[1], range(16, 24));
  // Exactly 4 frames is long enough (the code's "< 4").
  EXPECT_EQ(merge_short_segments({range(1, 4), range(5, 8)}, 4).size(), 2u);
}

TEST(Sample, StepsByLength) {
  EXPECT_EQ(sample_frames(range(1, 5)), range(1, 5));
  EXPECT_EQ(sample_frames(range(1, 10)), (std::vector<int>{1, 3, 5, 7, 9}));
  EXPECT_EQ(sample_frames(range(1, 15)), (std::vector<int>{1, 4, 7, 10, 13}));
  EXPECT_EQ(sample_frames(range(1, 16)), (std::vector<int>{1, 6, 11, 16}));
  EXPECT_EQ(sample_frames(range(1, 12), true), (std::vector<int>{1, 2, 5, 8, 11}));
}

TEST(Merge, MajorityLabelAndDroppedUnlabelled) {
  const std::vector<raw::LabeledInterval> gt = {{"0123456789", 1, 10, "reaching", {"reachable"}},
                                                {"0123456789", 11, 30, "moving", {"movable"}}};
  const auto out = merge_and_sample({range(1, 7), range(8, 14), range(15, 30), range(40, 45)}, gt);
  ASSERT_EQ(out.size(), 3u);  // 40..45 has no labelled frame
  EXPECT_EQ(out[0].sub_activity, "reaching");
  EXPECT_EQ(out[1].sub_activity, "moving");  // 3 reaching frames, 4 moving
  EXPECT_EQ(out[1].affordances, std::vector<std::string>{"movable"});
  // A tie goes to the earlier interval.
  EXPECT_EQ(merge_and_sample({range(9, 12)}, gt)[0].sub_activity, "reaching");
  // No dummy segment: the last real segment keeps its sampled frames.
  EXPECT_EQ(out.back().sampled.front(), 15);
  const auto labels = to_label_records("0123456789", out);
  EXPECT_EQ(labels.back().segment, 3);
}

// The shipped Segmentation_sampled.txt: taking each segment as running up to the next one's first
// frame, our shipped-variant sampling reproduces the file's frames (gaps between labelled
// intervals account for the few exceptions).
TEST(RealSampledFile, ShippedSamplingReproducesIt) {
  AFFORD_REQUIRE_CAD120(file, "segmentations/Segmentation_sampled.txt");
  int same = 0, total = 0;
  for (const auto& v : raw::read_segmentation(file))
    for (std::size_t s = 0; s + 2 < v.segments.size(); ++s) {  // the last is the dummy
      ++total;
      same += sample_frames(range(v.segments[s].front(), v.segments[s + 1].front() - 1), true) == v.segments[s];
    }
  EXPECT_GT(total, 1000);
  EXPECT_GT(same, total * 95 / 100) << same << " of " << total;
}
