#include <gtest/gtest.h>

#include <afford_msgs/msg/Labels.h>

#include "afford_components/segment_messages.hpp"
#include "afford_test_support/synthetic_videos.hpp"

using namespace afford;
using afford_components::from_message;
using afford_components::to_message;

namespace {
dataset::Dataset dataset_of_readers_sizes(int videos, unsigned seed) {
  return learning::synthetic::make_trimmed_dataset(videos, seed);
}

streaming::PlannedSegment planned(const dataset::Video& v, std::size_t s) {
  streaming::PlannedSegment p;
  p.index = static_cast<int>(s);
  p.start_frame = 10 * static_cast<int>(s) + 1;
  p.end_frame = 10 * static_cast<int>(s) + 10;
  p.last_in_video = s + 1 == v.segments.size();
  return p;
}

void expect_malformed(const afford_msgs::msg::SegmentFeatures& m, const std::string& words) {
  try {
    from_message(m);
    ADD_FAILURE() << "accepted: " << words;
  } catch (const streaming::StreamError& e) {
    EXPECT_EQ(e.problem(), streaming::Problem::Malformed);
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}
}  // namespace

TEST(SegmentMessages, EverySegmentRoundTripsWithItsLinkLayoutAndTruth) {
  const auto d = dataset_of_readers_sizes(20, 4);
  afford_components::SegmentContext c;
  c.segmentation = "groundtruth";
  c.object_types = {"bowl"};
  for (const auto& v : d.videos)
    for (std::size_t s = 0; s < v.segments.size(); ++s) {
      const auto m = to_message(v, planned(v, s), d.layout, c);
      EXPECT_EQ(m.segment().video_id(), v.id);
      EXPECT_EQ(m.segment().index(), s + 1);
      EXPECT_EQ(m.segment().end_frame(), 10 * s + 10);
      EXPECT_EQ(m.object_types().size(), static_cast<std::size_t>(v.num_objects));
      EXPECT_EQ(m.occlusion().empty(), s + 1 != v.segments.size());
      EXPECT_EQ(m.true_activity(), v.activity);
      const auto r = from_message(m);
      EXPECT_EQ(r.video_id, v.id);
      EXPECT_EQ(r.number, static_cast<int>(s + 1));
      EXPECT_EQ(r.last, s + 1 == v.segments.size());
      EXPECT_EQ(r.num_objects, v.num_objects);
      EXPECT_EQ(r.layout, d.layout);
      EXPECT_EQ(r.segment, v.segments[s]);
      ASSERT_EQ(r.link.has_value(), s > 0);
      if (s > 0) {
        EXPECT_EQ(*r.link, v.temporal[s - 1]);
      }
    }
}

TEST(SegmentMessages, UnknownLabelsTravelAsUnknown) {
  auto d = dataset_of_readers_sizes(1, 2);
  auto& v = d.videos[0];
  v.segments[0].sub_activity = dataset::kUnlabeled;
  v.segments[0].affordances[0] = dataset::kUnlabeled;
  const auto m = to_message(v, planned(v, 0), d.layout, {});
  EXPECT_EQ(m.true_sub_activity(), afford_msgs::msg::Labels_Constants::UNKNOWN);
  EXPECT_EQ(m.true_affordances()[0], afford_msgs::msg::Labels_Constants::UNKNOWN);
  EXPECT_EQ(from_message(m).segment, v.segments[0]);
}

TEST(SegmentMessages, RefusesWhatAMessageCannotMean) {
  auto d = dataset_of_readers_sizes(30, 6);
  const dataset::Video* v = nullptr;
  for (const auto& x : d.videos)
    if (x.num_objects >= 2 && x.segments.size() >= 2) v = &x;
  ASSERT_NE(v, nullptr);
  const auto good = to_message(*v, planned(*v, 1), d.layout, {});
  auto m = good;
  m.object_object().pop_back();
  expect_malformed(m, "object_object has");
  m = good;
  m.object_node().push_back({});
  expect_malformed(m, "object_node has");
  m = good;
  m.temporal_object().clear();
  expect_malformed(m, "temporal_object has 0 blocks");
  m = to_message(*v, planned(*v, 0), d.layout, {});
  m.temporal_object(good.temporal_object());
  expect_malformed(m, "first segment of a video has temporal");
  m = good;
  m.true_sub_activity(10);
  expect_malformed(m, "true_sub_activity 10 is no label id");
  m = good;
  m.true_affordances().push_back(0);
  expect_malformed(m, "true_affordances has");
  m = good;
  m.num_objects(1000000);
  expect_malformed(m, "1000000 objects");
  m = good;
  m.segment().index(0);
  expect_malformed(m, "1-based");
  m = good;
  m.segment().video_id("");
  expect_malformed(m, "empty video id");
}
