#include <gtest/gtest.h>

#include "afford_streaming/segment_check.hpp"
#include "test_helpers.hpp"

using namespace afford;
using namespace afford::streaming;

namespace {
// The message names the block and the problem.
void expect_malformed(const dataset::Segment& s, const std::optional<dataset::TemporalLink>& link, bool first,
                      int n, const dataset::FeatureLayout& l, const std::string& words) {
  try {
    check_segment(s, link, first, n, l, "0123456789", 4);
    ADD_FAILURE() << "accepted: " << words;
  } catch (const StreamError& e) {
    EXPECT_EQ(e.problem(), Problem::Malformed) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("video 0123456789 segment 4"), std::string::npos) << e.what();
  }
}
}  // namespace

TEST(SegmentCheck, AcceptsEverySegmentOfWellFormedVideos) {
  const auto d = test::synthetic_dataset(10, 3);
  for (const auto& v : d.videos)
    for (std::size_t s = 0; s < v.segments.size(); ++s)
      EXPECT_NO_THROW(check_segment(v.segments[s], test::link_into(v, s), s == 0, v.num_objects, d.layout, v.id,
                                    static_cast<int>(s + 1)));
}

TEST(SegmentCheck, NamesEachKindOfMalformedSegment) {
  auto d = test::synthetic_dataset(20, 3);
  const dataset::Video* v = nullptr;
  for (const auto& x : d.videos)
    if (x.num_objects >= 2 && x.segments.size() >= 2) v = &x;
  ASSERT_NE(v, nullptr);
  const auto& l = d.layout;
  const int n = v->num_objects;
  const auto good = v->segments[1];
  const auto link = v->temporal[0];

  auto s = good;
  s.object_node.pop_back();
  expect_malformed(s, link, false, n, l, "object node blocks");
  s = good;
  s.object_node[0] = {3, 2};
  expect_malformed(s, link, false, n, l, "not ascending");
  s = good;
  s.object_node[1] = {static_cast<std::uint16_t>(l.object_node)};
  expect_malformed(s, link, false, n, l, "object node block of object 2 has bit");
  s = good;
  s.object_object[0][0] = {1};
  expect_malformed(s, link, false, n, l, "diagonal");
  s = good;
  s.object_object[1].pop_back();
  expect_malformed(s, link, false, n, l, "object-object row");
  s = good;
  s.affordances.push_back(0);
  expect_malformed(s, link, false, n, l, "true affordances");
  expect_malformed(good, std::nullopt, false, n, l, "no temporal features");
  expect_malformed(good, link, true, n, l, "first segment of a video has temporal");
  auto bad_link = link;
  bad_link.sub_activity = {static_cast<std::uint16_t>(l.temporal_sub_activity)};
  expect_malformed(good, bad_link, false, n, l, "temporal sub-activity block");
  try {
    check_segment(good, link, false, l.max_objects + 1, l, "v", 2);
    ADD_FAILURE();
  } catch (const StreamError& e) {
    EXPECT_EQ(e.problem(), Problem::LayoutMismatch);
  }
}
