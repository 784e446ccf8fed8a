// Recordings -> segmentation -> features folder, read back by afford_dataset's reader.
#include <gtest/gtest.h>

#include <random>

#include "afford_dataset/hand_frame.hpp"
#include "afford_dataset/mat_file.hpp"
#include "afford_features/pipeline.hpp"
#include "afford_raw/parse_error.hpp"
#include "afford_raw/text_fields.hpp"
#include "afford_segmentation/segment_recordings.hpp"
#include "afford_simulator/simulator.hpp"

using namespace afford;
namespace fs = std::filesystem;

namespace {
struct Fixture : ::testing::Test {
  static fs::path root;
  static void SetUpTestSuite() {
    root = fs::temp_directory_path() / ("afford_features_test_" + std::to_string(std::random_device{}()));
    simulator::DatasetOptions o;
    o.activities = {simulator::activity_by_name("picking_objects"), simulator::activity_by_name("arranging_objects")};
    simulator::simulate_dataset(root / "rec", o);
    segmentation::segment_recordings(root / "rec", root / "seg_gt", {});
  }
  static void TearDownTestSuite() { fs::remove_all(root); }
};
fs::path Fixture::root;
}  // namespace

TEST_F(Fixture, PerFoldFeatureFoldersReadBack) {
  const auto res = features::featurize(root / "rec", root / "seg_gt", root / "feat", {});
  EXPECT_EQ(res.videos, 8);
  ASSERT_EQ(res.written.size(), 4u);  // one folder per left-out subject
  for (int k = 1; k <= 4; ++k) {
    const fs::path folder = root / "feat" / ("fold" + std::to_string(k));
    EXPECT_TRUE(fs::exists(folder / "binStumpsSkelObj.txt"));
    EXPECT_EQ(dataset::read_hand_frame(folder), std::optional<bool>(true));  // the default: canonical hand
    const dataset::Dataset ds = dataset::read_features(folder);
    ASSERT_EQ(ds.videos.size(), 8u);
    EXPECT_EQ(ds.layout, dataset::FeatureLayout{});
    int segments = 0;
    for (const auto& v : ds.videos) {
      EXPECT_EQ(v.num_objects, 1);
      EXPECT_TRUE(v.subject == 1 || v.subject == 3 || v.subject == 4 || v.subject == 5) << v.id << " " << v.subject << " " << (ds.notes.empty() ? "" : ds.notes[0]);
      EXPECT_TRUE(v.activity == simulator::activity_by_name("picking_objects") ||
                  v.activity == simulator::activity_by_name("arranging_objects")) << v.activity;
      segments += static_cast<int>(v.segments.size());
      for (const auto& s : v.segments) {
        EXPECT_GE(s.sub_activity, 0);
        EXPECT_GE(s.affordances[0], 0);
        EXPECT_FALSE(s.sub_activity_node.empty());
      }
      EXPECT_EQ(v.temporal.size() + 1, v.segments.size());
    }
    EXPECT_EQ(segments, res.segments);
  }
  // Different training subjects give different thresholds.
  EXPECT_NE(raw::read_text_file(root / "feat" / "fold1" / "binStumpsSkel.txt"),
            raw::read_text_file(root / "feat" / "fold2" / "binStumpsSkel.txt"));
}

TEST_F(Fixture, AllVideosAndGivenStumps) {
  features::FeaturizeOptions o;
  o.fit = features::StumpFit::AllVideos;
  const auto a = features::featurize(root / "rec", root / "seg_gt", root / "all", o);
  ASSERT_EQ(a.written.size(), 1u);
  o.features.canonical_hand = false;
  features::featurize(root / "rec", root / "seg_gt", root / "as_recorded", o);
  EXPECT_EQ(dataset::read_hand_frame(root / "as_recorded"), std::optional<bool>(false));
  o.features.canonical_hand = true;
  o.fit = features::StumpFit::Given;
  o.stumps = root / "all";
  features::featurize(root / "rec", root / "seg_gt", root / "given", o);
  const auto x = dataset::read_features(root / "all"), y = dataset::read_features(root / "given");
  ASSERT_EQ(x.videos.size(), y.videos.size());
  EXPECT_EQ(x.videos[3].segments[1].sub_activity_node, y.videos[3].segments[1].sub_activity_node);
  EXPECT_EQ(x.videos[3].temporal[0].object[0], y.videos[3].temporal[0].object[0]);
}

TEST_F(Fixture, GraphSegmentationFeedsTheFeatures) {
  segmentation::SegmentOptions s;
  s.method = segmentation::Method::Graph;
  s.graph.k = 500;
  const auto r = segmentation::segment_recordings(root / "rec", root / "seg_m1", s);
  EXPECT_EQ(r.videos, 8);
  features::FeaturizeOptions o;
  o.test_subject = 3;
  o.features.body_pose_quaternions = true;
  const auto f = features::featurize(root / "rec", root / "seg_m1", root / "m1", o);
  EXPECT_EQ(f.segments, r.segments);
  EXPECT_EQ(dataset::read_features(root / "m1").layout.sub_activity_node, 1030);
}

TEST_F(Fixture, BadSegmentationFolderIsRejected) {
  const fs::path bad = root / "bad";
  fs::create_directories(bad);
  fs::copy_file(root / "seg_gt" / "Segmentation_sampled.txt", bad / "Segmentation_sampled.txt");
  std::string labels = raw::read_text_file(root / "seg_gt" / "Segmentation_labeling.txt");
  labels.erase(labels.find('\n') + 1, labels.find('\n', labels.find('\n') + 1) - labels.find('\n'));  // drop line 2
  raw::write_text_file(bad / "Segmentation_labeling.txt", labels);
  EXPECT_THROW(features::featurize(root / "rec", bad, root / "x", {}), raw::ParseError);
  EXPECT_THROW(features::featurize(root / "rec", root / "nowhere", root / "x", {}), raw::ParseError);
}

#include "afford_dataset/text_format.hpp"

TEST_F(Fixture, TextFormatHoldsTheSameBits) {
  features::FeaturizeOptions o;
  o.test_subject = 1;
  o.text_format = true;
  features::featurize(root / "rec", root / "seg_gt", root / "text", o);
  const auto m = dataset::read_features(root / "text");
  const auto t = dataset::read_text_format(root / "text" / "text");
  ASSERT_EQ(m.videos.size(), t.videos.size());
  for (const auto& v : m.videos) {
    const auto* w = t.find(v.id);
    ASSERT_NE(w, nullptr) << v.id;
    ASSERT_EQ(w->segments.size(), v.segments.size());
    for (std::size_t s = 0; s < v.segments.size(); ++s) {
      EXPECT_EQ(w->segments[s].sub_activity_node, v.segments[s].sub_activity_node);
      EXPECT_EQ(w->segments[s].object_sub_activity, v.segments[s].object_sub_activity);
      EXPECT_EQ(w->segments[s].sub_activity, v.segments[s].sub_activity);
    }
  }
}
