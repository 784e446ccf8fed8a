// StreamedLabeling: new and changed segments applied, first labels kept for the causal score,
// and every kind of bad update refused with the video named, leaving the labeling unchanged.
#include <gtest/gtest.h>

#include "afford_assist/streamed_labeling.hpp"

using afford::assist::LabelUpdateView;
using afford::assist::SegmentUpdate;
using afford::assist::StreamedLabeling;

namespace {
LabelUpdateView update(int observed, std::vector<SegmentUpdate> segments, bool final = false) {
  LabelUpdateView u;
  u.video_id = "0510175411";
  u.segments_observed = observed;
  u.new_segment = observed;
  u.is_final = final;
  u.segments = std::move(segments);
  return u;
}
std::string error_of(StreamedLabeling& l, const LabelUpdateView& u) {
  try {
    l.apply(u);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(StreamedLabeling, AppliesNewAndChangedSegmentsAndKeepsFirstLabels) {
  StreamedLabeling l;
  l.apply(update(1, {{1, 0, {2, 1}}}));
  l.apply(update(2, {{1, 3, {2, 1}}, {2, 4, {6, 1}}}));  // segment 1 relabelled
  l.apply(update(3, {{2, 5, {7, 1}}, {3, 6, {8, 1}}}, true));
  EXPECT_EQ(l.segments(), 3);
  EXPECT_TRUE(l.is_final());
  EXPECT_EQ(l.current().sub_activity, (std::vector<int>{3, 5, 6}));
  EXPECT_EQ(l.first().sub_activity, (std::vector<int>{0, 4, 6}));
  EXPECT_EQ(l.current().affordance[1], (std::vector<int>{7, 1}));
  EXPECT_EQ(l.first().affordance[1], (std::vector<int>{6, 1}));
  EXPECT_EQ(l.num_objects(), 2);
}

TEST(StreamedLabeling, RefusesBadUpdatesAndStaysAsItWas) {
  StreamedLabeling l;
  l.apply(update(1, {{1, 0, {2}}}));
  const auto before = l.current();
  auto other = update(2, {{2, 0, {2}}});
  other.video_id = "123";
  EXPECT_NE(error_of(l, other).find("another video"), std::string::npos);
  EXPECT_NE(error_of(l, update(3, {{3, 0, {2}}})).find("does not follow 1"), std::string::npos);
  EXPECT_NE(error_of(l, update(2, {{1, 0, {2}}})).find("new segment 2 has no labels"), std::string::npos);
  EXPECT_NE(error_of(l, update(2, {{3, 0, {2}}})).find("outside 1..2"), std::string::npos);
  EXPECT_NE(error_of(l, update(2, {{2, 0, {2}}, {1, 0, {2}}})).find("not ascending"), std::string::npos);
  EXPECT_NE(error_of(l, update(2, {{2, 10, {2}}})).find("sub-activity 10"), std::string::npos);
  EXPECT_NE(error_of(l, update(2, {{2, 0, {12}}})).find("affordance 12"), std::string::npos);
  EXPECT_NE(error_of(l, update(2, {{2, 0, {2, 3}}})).find("2 objects, the video has 1"), std::string::npos);
  auto bad_new = update(2, {{2, 0, {2}}});
  bad_new.new_segment = 1;
  EXPECT_NE(error_of(l, bad_new).find("new_segment 1"), std::string::npos);
  EXPECT_EQ(l.segments(), 1) << "a refused update changed the labeling";
  EXPECT_EQ(l.current().sub_activity, before.sub_activity);
  EXPECT_EQ(error_of(l, update(2, {{2, 0, {2}}})), "");
  EXPECT_EQ(l.segments(), 2);
  l.apply(update(3, {{3, 1, {2}}}, true));
  EXPECT_NE(error_of(l, update(4, {{4, 1, {2}}})).find("after the video's last segment"), std::string::npos);
  EXPECT_EQ(l.segments(), 3);
}

TEST(StreamedLabeling, FirstSegmentAgainRestartsTheVideo) {
  StreamedLabeling l;
  l.apply(update(1, {{1, 0, {2}}}));
  l.apply(update(2, {{2, 1, {2}}}, true));
  l.apply(update(1, {{1, 4, {3, 3}}}));
  EXPECT_EQ(l.segments(), 1);
  EXPECT_FALSE(l.is_final());
  EXPECT_EQ(l.current().sub_activity, (std::vector<int>{4}));
  EXPECT_EQ(l.num_objects(), 2);
}

TEST(StreamedLabeling, MessageLabelsMapUnknownAndRefuseOutOfRange) {
  EXPECT_EQ(afford::assist::label_from_message(255, 10, "sub-activity"), -1);
  EXPECT_EQ(afford::assist::label_from_message(9, 10, "sub-activity"), 9);
  EXPECT_THROW(afford::assist::label_from_message(10, 10, "sub-activity"), std::invalid_argument);
}
