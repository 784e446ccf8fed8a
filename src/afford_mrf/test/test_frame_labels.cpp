// Segment labels on frames and back: gaps, the real annotations' one-frame overlaps, majority
// votes, and the refusals.
#include <gtest/gtest.h>

#include <stdexcept>

#include "afford_mrf/frame_labels.hpp"

using namespace afford::mrf;

namespace {

// Three segments: frames 1-3, 4-5 and, after a gap at 6, 7-8; two objects.
SegmentFrames three() { return SegmentFrames{{1, 4, 7}, {3, 5, 8}}; }

Labeling labels() {
  Labeling l;
  l.sub_activity = {2, 5, 0};
  l.affordance = {{1, 3}, {1, -1}, {7, 3}};
  return l;
}

}  // namespace

TEST(FrameLabels, SpanAndOwnersFollowTheRanges) {
  EXPECT_EQ(frame_span(three()), std::make_pair(1, 9));
  EXPECT_EQ(frame_owners(three(), 0, 10), (std::vector<int>{-1, 0, 0, 0, 1, 1, -1, 2, 2, -1}));
  // Overlap by one frame (as 1204174554's annotation): the later segment owns it.
  EXPECT_EQ(frame_owners(SegmentFrames{{1, 3}, {3, 4}}, 1, 5), (std::vector<int>{0, 0, 1, 1}));
}

TEST(FrameLabels, SegmentLabelsCoverTheirFramesAndGapsStayUnlabelled) {
  const auto f = to_frames(labels(), three(), 0, 10, 2);
  EXPECT_EQ(f.num_frames(), 10);
  EXPECT_EQ(f.sub_activity, (std::vector<int>{-1, 2, 2, 2, 5, 5, -1, 0, 0, -1}));
  EXPECT_EQ(f.affordance[0], (std::vector<int>{-1, 1, 1, 1, 1, 1, -1, 7, 7, -1}));
  EXPECT_EQ(f.affordance[1], (std::vector<int>{-1, 3, 3, 3, -1, -1, -1, 3, 3, -1}));
  EXPECT_EQ(f.sub_activity_at(4), 5);
  EXPECT_EQ(f.sub_activity_at(-3), -1);
  EXPECT_EQ(f.sub_activity_at(10), -1);
  EXPECT_EQ(f.affordance_at(2, 4), -1);  // no third object
  // Placed from the owners directly: the same labels.
  const auto g = to_frames(labels(), frame_owners(three(), 0, 10), 0, 2);
  EXPECT_EQ(g.sub_activity, f.sub_activity);
  EXPECT_EQ(g.affordance, f.affordance);
  EXPECT_EQ(g.end, 10);
}

TEST(FrameLabels, MajorityPerSegmentReadsFramesBackOntoSegments) {
  FrameLabels f;
  f.begin = 1;
  f.end = 9;
  f.sub_activity = {2, 2, 4, 4, 4, 1, -1, -1};
  f.affordance = {{0, 0, 0, 5, 5, 5, 5, 5}};
  // Segments 1-4 (2,2,4,4: a tie, the smaller class), 5-6 (4,1: tie -> 1), 7-8 (no label).
  const auto l = majority_per_segment(f, SegmentFrames{{1, 5, 7}, {4, 6, 8}}, 1);
  EXPECT_EQ(l.sub_activity, (std::vector<int>{2, 1, -1}));
  EXPECT_EQ(l.affordance, (std::vector<std::vector<int>>{{0}, {5}, {5}}));
  // Segments reaching outside the labelled frames count those frames as unlabelled.
  const auto outside = majority_per_segment(f, SegmentFrames{{-5, 8}, {2, 20}}, 1);
  EXPECT_EQ(outside.sub_activity, (std::vector<int>{2, -1}));
}

TEST(FrameLabels, RefusesRangesThatDoNotFitTheSegments) {
  EXPECT_THROW(frame_span(SegmentFrames{}), std::invalid_argument);
  EXPECT_THROW(frame_span(SegmentFrames{{1, 2}, {3}}), std::invalid_argument);
  EXPECT_THROW(frame_span(SegmentFrames{{5}, {4}}), std::invalid_argument);
  EXPECT_THROW(to_frames(labels(), SegmentFrames{{1}, {3}}, 0, 10, 2), std::invalid_argument);
  EXPECT_THROW(to_frames(labels(), std::vector<int>{0, 1, 3}, 0, 2), std::invalid_argument);  // 3 segments
  try {
    frame_owners(SegmentFrames{{1, 9}, {3, 8}}, 0, 10);
    FAIL() << "a segment ending before it starts was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("segment 2 ends (frame 8) before it starts (frame 9)"), std::string::npos)
        << e.what();
  }
}
