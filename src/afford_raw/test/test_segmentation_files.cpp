#include <gtest/gtest.h>

#include <afford_test_support/cad120.hpp>
#include <map>

#include "afford_raw/parse_error.hpp"
#include "afford_raw/segmentation_files.hpp"
#include "afford_test_support/temp_dir.hpp"

using afford::testing::TempDir;

using namespace afford::raw;

TEST(SegmentationFile, RoundTrip) {
  TempDir d;
  std::vector<VideoSegmentation> v = {{"0123456789", {{1, 2, 3}, {4, 6, 8}, {9}}}, {"0000000002", {{5}}}};
  write_segmentation(v, d.path / "Segmentation.txt");
  const auto r = read_segmentation(d.path / "Segmentation.txt");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].segments, v[0].segments);
  EXPECT_EQ(r[1].id, "0000000002");
  EXPECT_EQ(format_segmentation(v).substr(0, 31), "0123456789;1:1,2,3;2:4,6,8;3:9;");
}

TEST(SegmentationFile, Malformed) {
  const char* cases[][2] = {{"012345678;1:1,2;\n", "10-digit"},
                            {"0123456789;\n", "no segments"},
                            {"0123456789;1:1,2;3:4;\n", "numbered"},
                            {"0123456789;1 1,2;\n", "<n>:<frames>"},
                            {"0123456789;1:1,b;\n", "segment 1 frame"},
                            {"0123456789;1:0,1;\n", "start at 1"}};
  for (auto& c : cases) {
    try {
      parse_segmentation(c[0], "Segmentation.txt");
      ADD_FAILURE() << "accepted " << c[0];
    } catch (const ParseError& e) {
      EXPECT_NE(std::string(e.what()).find(c[1]), std::string::npos) << e.what();
    }
  }
}

TEST(SegmentLabels, RoundTripAndMalformed) {
  TempDir d;
  std::vector<SegmentLabel> l = {{"0123456789", 1, "moving", {"movable", "stationary"}},
                                 {"0123456789", 2, "null", {}}};
  write_segment_labels(l, d.path / "Segmentation_labeling.txt");
  const auto r = read_segment_labels(d.path / "Segmentation_labeling.txt");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].affordances, l[0].affordances);
  EXPECT_EQ(r[1].sub_activity, "null");
  EXPECT_THROW(parse_segment_labels("0123456789,x,moving\n", "f"), ParseError);
  EXPECT_THROW(parse_segment_labels("0123456789,0,moving\n", "f"), ParseError);
  EXPECT_THROW(parse_segment_labels("0123456789,1\n", "f"), ParseError);
}

// The authors' shipped examples (feature_generation_pcl/Segmentation_labeling.txt and
// Segmentation_sampled.txt): 126 videos, 1,207 labelled segments; the sampled file has one
// extra dummy segment per video (the flush bug of mergeAndSampleSegments.pl).
TEST(RealSegmentationFiles, ParseWithSpecCounts) {
  AFFORD_REQUIRE_CAD120(labeling, "segmentations/Segmentation_labeling.txt");
  AFFORD_REQUIRE_CAD120(sampled, "segmentations/Segmentation_sampled.txt");
  const auto labels = read_segment_labels(labeling);
  EXPECT_EQ(labels.size(), 1207u);
  std::map<std::string, int> per_video;
  for (const auto& l : labels) per_video[l.id] = std::max(per_video[l.id], l.segment);
  EXPECT_EQ(per_video.size(), 126u);
  const auto seg = read_segmentation(sampled);
  ASSERT_EQ(seg.size(), 126u);
  int eatable = 0;
  for (const auto& l : labels)
    for (const auto& a : l.affordances) eatable += a == "eatable";
  EXPECT_EQ(eatable, 27);  // the affordance with no affmap index: afford_dataset/labels.hpp
  for (const auto& v : seg) {
    ASSERT_TRUE(per_video.count(v.id)) << v.id;
    EXPECT_EQ(static_cast<int>(v.segments.size()), per_video[v.id] + 1) << v.id;
    EXPECT_EQ(v.segments.back().size(), 1u) << v.id;  // the dummy holds one frame
  }
}
