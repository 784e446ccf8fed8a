#include <gtest/gtest.h>

#include "afford_dataset/error.hpp"
#include "afford_dataset/folds.hpp"
#include "afford_streaming/playback_plan.hpp"
#include "afford_test_support/cad120.hpp"
#include "afford_dataset/mat_file.hpp"
#include "test_helpers.hpp"

using namespace afford;
using namespace afford::streaming;

namespace {
dataset::LabeledVideo labeled(const std::string& id, std::vector<std::pair<int, int>> frames) {
  dataset::LabeledVideo v;
  v.id = id;
  for (auto [a, b] : frames) {
    dataset::LabeledSegment s;
    s.start_frame = a;
    s.end_frame = b;
    s.sub_activity = 0;
    v.segments.push_back(s);
  }
  return v;
}
}  // namespace

TEST(PlaybackPlan, AnnotatedFramesSetThePaceAndVideosFollowEachOther) {
  const auto d = test::synthetic_dataset(3, 1);
  dataset::LabelSet labels;
  const auto& a = d.videos[0];
  const auto& b = d.videos[1];
  std::vector<std::pair<int, int>> fa, fb;
  for (std::size_t s = 0; s < a.segments.size(); ++s) fa.push_back({int(20 + 30 * s), int(49 + 30 * s)});
  for (std::size_t s = 0; s <= b.segments.size(); ++s) fb.push_back({int(1 + 60 * s), int(60 + 60 * s)});  // one more
  labels.videos = {labeled(a.id, fa), labeled(b.id, fb)};
  PlanRequest r;
  r.video_ids = {b.id, a.id};
  r.labels = &labels;
  const auto plan = make_plan(d, r);
  ASSERT_EQ(plan.videos.size(), 2u);
  EXPECT_TRUE(plan.notes.empty());
  EXPECT_EQ(plan.num_segments(), a.segments.size() + b.segments.size());
  EXPECT_EQ(plan.videos[0].video, &b);
  const auto& pb = plan.videos[0].segments;
  for (std::size_t s = 0; s < pb.size(); ++s) {
    EXPECT_TRUE(pb[s].frames_known);
    EXPECT_EQ(pb[s].index, int(s));
    EXPECT_EQ(pb[s].end_frame, int(60 + 60 * s));
    EXPECT_DOUBLE_EQ(pb[s].due_seconds, pb[s].end_frame / 30.0);
    EXPECT_EQ(pb[s].last_in_video, s + 1 == pb.size());
  }
  // The second video starts where the first ended (its last segment's end frame).
  const double b_end = pb.back().end_frame / 30.0;
  EXPECT_DOUBLE_EQ(plan.videos[1].start_seconds, b_end);
  for (std::size_t s = 0; s < a.segments.size(); ++s)
    EXPECT_DOUBLE_EQ(plan.videos[1].segments[s].due_seconds, b_end + (49 + 30.0 * s) / 30.0);
}

TEST(PlaybackPlan, UnknownFramesFallBackAndSayWhy) {
  const auto d = test::synthetic_dataset(2, 4);
  dataset::LabelSet labels;
  const auto& a = d.videos[0];
  labels.videos = {labeled(a.id, {{11, 40}})};   // fewer annotated segments than features
  PlanRequest r;
  r.labels = &labels;
  const auto plan = make_plan(d, r);               // every video, file order
  ASSERT_EQ(plan.videos.size(), 2u);
  ASSERT_EQ(plan.notes.size(), 2u);
  EXPECT_NE(plan.notes[0].find("spread evenly over the annotated frames 11-40"), std::string::npos) << plan.notes[0];
  EXPECT_NE(plan.notes[1].find("30 frames a segment"), std::string::npos) << plan.notes[1];
  const auto& sa = plan.videos[0].segments;
  EXPECT_EQ(sa.front().start_frame, 11);
  EXPECT_EQ(sa.back().end_frame, 40);
  for (std::size_t s = 1; s < sa.size(); ++s) {
    EXPECT_FALSE(sa[s].frames_known);
    EXPECT_EQ(sa[s].start_frame, sa[s - 1].end_frame + 1);
    EXPECT_GT(sa[s].due_seconds, sa[s - 1].due_seconds);
  }
  const auto& sb = plan.videos[1].segments;
  EXPECT_EQ(sb.front().start_frame, 1);
  EXPECT_EQ(sb.back().end_frame, int(30 * sb.size()));
}

TEST(PlaybackPlan, RefusesAnUnknownVideo) {
  const auto d = test::synthetic_dataset(2, 4);
  PlanRequest r;
  r.video_ids = {"0000000042"};
  try {
    make_plan(d, r);
    ADD_FAILURE();
  } catch (const dataset::Error& e) {
    EXPECT_NE(std::string(e.what()).find("0000000042"), std::string::npos);
  }
}

TEST(PlaybackPlan, SubjectOfTheRealFoldsInFoldOrderWithTheLabelFilesFrames) {
  AFFORD_REQUIRE_CAD120(mat, "features/groundtruth/CAD120.mat");
  AFFORD_REQUIRE_CAD120(folds_dir, "folds");
  AFFORD_REQUIRE_CAD120(annotations, "annotations");
  const auto data = dataset::read_features(mat);
  const auto labels = dataset::read_label_files(annotations);
  const auto folds = dataset::read_folds(folds_dir, data);
  for (const auto& fold : folds.folds) {
    PlanRequest r;
    r.subject = fold.subject;
    r.folds_folder = folds_dir;
    r.labels = &labels;
    const auto plan = make_plan(data, r);
    ASSERT_EQ(plan.videos.size(), 31u);
    EXPECT_TRUE(plan.notes.empty()) << plan.notes.front();
    for (std::size_t i = 0; i < 31; ++i) {
      EXPECT_EQ(plan.videos[i].video->id, fold.test()[i]);
      EXPECT_EQ(plan.videos[i].video->subject, fold.subject);
      const auto* l = labels.find(fold.test()[i]);
      for (const auto& s : plan.videos[i].segments) EXPECT_EQ(s.end_frame, l->segments[s.index].end_frame);
    }
  }
  PlanRequest r;
  r.subject = 2;
  r.folds_folder = folds_dir;
  EXPECT_THROW(make_plan(data, r), dataset::Error);
}
