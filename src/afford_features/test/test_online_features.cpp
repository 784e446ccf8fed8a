// OnlineVideoFeatures = the offline path: a simulated recording fed frame by frame and segment by
// segment gives exactly build_video(video_features(...)) with the same thresholds (every block,
// every temporal link) and occlusion_chunks; frames out of order, a missing sampled frame, a
// wrong object count and segments that go back are refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "afford_features/online_features.hpp"
#include "afford_features/pipeline.hpp"
#include "afford_raw/recording_folders.hpp"
#include "afford_segmentation/merge_and_sample.hpp"
#include "afford_simulator/simulator.hpp"

using namespace afford;
namespace fs = std::filesystem;

namespace {
void expect_online_equals_offline(const features::FeatureOptions& fo) {
  const fs::path root = fs::temp_directory_path() / ("online_features_" + std::to_string(std::random_device{}()));
  simulator::DatasetOptions o;
  o.activities = {simulator::activity_by_name("stacking_objects")};
  const auto styles = simulator::default_styles();
  o.styles = {styles[0], styles[2]};
  simulator::simulate_dataset(root, o);
  const auto entries = raw::find_recordings(root);
  ASSERT_EQ(entries.size(), 2u);
  std::vector<features::Recording> recs;
  std::vector<std::vector<segmentation::SampledSegment>> segs;
  std::vector<features::VideoRaw> raws;
  for (const auto& e : entries) {
    recs.push_back(features::load_recording(e));
    segmentation::GraphOptions g;
    g.k = 300;
    segs.push_back(segmentation::merge_and_sample(segmentation::graph_segmentation(recs.back().skeleton, g), e.intervals));
    std::vector<std::vector<int>> sampled;
    for (const auto& s : segs.back()) sampled.push_back(s.sampled);
    raws.push_back(features::video_features(recs.back(), sampled, fo));
  }
  // Subject 4 is the left-handed style: its segments go through the mirror (handedness.hpp).
  EXPECT_GT(std::count(raws[1].mirrored.begin(), raws[1].mirrored.end(), true), 0);
  const auto stumps = features::fit_bin_stumps({&raws[0], &raws[1]});
  for (std::size_t v = 0; v < entries.size(); ++v) {
    std::vector<std::string> notes;
    const auto offline = features::build_video(entries[v], raws[v], segmentation::to_label_records(entries[v].label.id, segs[v]),
                                               stumps, dataset::FeatureLayout{}, notes);
    const auto& rec = recs[v];
    const int n = static_cast<int>(rec.objects.size());
    features::OnlineVideoFeatures online(rec.id, n, rec.transform, stumps, fo);
    std::size_t next = 0;
    auto try_segments = [&](bool at_end) {
      while (next < segs[v].size() && (online.has_frames(segs[v][next].sampled) || at_end)) {
        const auto out = online.next_segment(segs[v][next].sampled);
        const auto& e = offline.segments[next];
        EXPECT_EQ(out.segment.object_node, e.object_node) << rec.id << " segment " << next + 1;
        EXPECT_EQ(out.segment.sub_activity_node, e.sub_activity_node) << rec.id << " segment " << next + 1;
        EXPECT_EQ(out.segment.object_object, e.object_object) << rec.id << " segment " << next + 1;
        EXPECT_EQ(out.segment.object_sub_activity, e.object_sub_activity) << rec.id << " segment " << next + 1;
        ASSERT_EQ(out.link.has_value(), next > 0);
        if (next > 0) {
          EXPECT_EQ(*out.link, offline.temporal[next - 1]) << rec.id << " link into " << next + 1;
        }
        ++next;
      }
    };
    for (std::size_t i = 0; i < rec.skeleton.frames.size(); ++i) {
      std::vector<raw::ObjectFrame> boxes;
      std::vector<raw::ObjectCentroid> centroids;
      for (int k = 0; k < n; ++k) {
        boxes.push_back(rec.objects[k].frames[rec.objects[k].index_of(rec.skeleton.frames[i].frame)]);
        centroids.push_back(rec.centroids[k][i]);
      }
      online.add_frame(rec.skeleton.frames[i], boxes, centroids);
      try_segments(false);   // each segment as soon as its frames are in
    }
    try_segments(true);
    EXPECT_EQ(next, segs[v].size());
    EXPECT_EQ(online.occlusion(), features::occlusion_chunks(rec));
  }
  fs::remove_all(root);
}
}  // namespace

TEST(OnlineFeatures, FrameByFrameEqualsTheOfflineBits) { expect_online_equals_offline({}); }

// In body units (body_units.hpp) the person's size and pace are measured from the frames so far.
TEST(OnlineFeatures, FrameByFrameEqualsTheOfflineBitsInBodyUnits) {
  features::FeatureOptions fo;
  fo.canonical_body = true;
  expect_online_equals_offline(fo);
}

TEST(OnlineFeatures, RefusesWhatItCannotCompute) {
  features::BinStumps stumps;
  features::OnlineVideoFeatures online("v", 1, Eigen::Matrix4d::Identity(), stumps);
  raw::SkeletonFrame f;
  f.frame = 5;
  raw::ObjectFrame box;
  raw::ObjectCentroid c;
  online.add_frame(f, {box}, {c});
  EXPECT_THROW(online.add_frame(f, {box}, {c}), std::invalid_argument);          // not after frame 5
  f.frame = 6;
  EXPECT_THROW(online.add_frame(f, {box, box}, {c, c}), std::invalid_argument);  // 2 objects for 1
  EXPECT_EQ(online.frames(), 1);
  EXPECT_FALSE(online.has_frames({5, 6}));
  EXPECT_THROW(online.next_segment({5, 6}), std::invalid_argument);               // frame 6 missing
  EXPECT_THROW(online.next_segment({}), std::invalid_argument);
  EXPECT_THROW(online.next_segment({6, 5}), std::invalid_argument);
}
