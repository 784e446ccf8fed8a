// The activity of a streamed video: after its last segment (labels applied through
// StreamedLabeling, with relabelled segments on the way) it is exactly offline
// learning::classify_activity on the same labels; the scores' argmax is the activity; bad
// occlusion features are refused; the model file is the one labeling loads.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>

#include "afford_assist/activity_estimate.hpp"
#include "afford_assist/streamed_labeling.hpp"
#include "afford_learning/model/model_file.hpp"
#include "afford_learning/model/model_training.hpp"
#include "afford_test_support/activity_model.hpp"
#include "afford_test_support/synthetic_videos.hpp"
#include "afford_mrf/feature_map.hpp"

using namespace afford;
namespace fs = std::filesystem;

namespace {

struct Fixture {
  dataset::Dataset data = learning::synthetic::make_dataset(24, 7);
  learning::MrfModel model;
  fs::path file = fs::temp_directory_path() / ("afford_assist_model_" + std::to_string(::getpid()));
  Fixture() {
    test_support::random_occlusion(data, 3);
    model = test_support::activity_model(data);
  }
  ~Fixture() { fs::remove(file); }
};

// The video's labels as the labeling stage streams them: segment k first gets a wrong label,
// then its true one with segment k + 1 (a changed segment), the last one right away.
mrf::Labeling stream(const dataset::Video& v, const mrf::Labeling& truth) {
  assist::StreamedLabeling l;
  const int n = static_cast<int>(v.segments.size());
  for (int k = 1; k <= n; ++k) {
    assist::LabelUpdateView u;
    u.video_id = v.id;
    u.segments_observed = u.new_segment = k;
    u.is_final = k == n;
    if (k > 1) u.segments.push_back({k - 1, truth.sub_activity[k - 2], truth.affordance[k - 2]});
    const int wrong = (truth.sub_activity[k - 1] + 1) % dataset::kNumSubActivities;
    u.segments.push_back({k, k == n ? truth.sub_activity[k - 1] : wrong, truth.affordance[k - 1]});
    if (u.is_final) u.occlusion = v.occlusion;
    l.apply(u);
  }
  EXPECT_TRUE(l.is_final());
  EXPECT_EQ(l.occlusion(), v.occlusion);
  return l.current();
}

}  // namespace

TEST(ActivityEstimate, AtTheLastSegmentItIsTheOfflineActivity) {
  Fixture f;
  learning::save_model(f.model, f.file);
  const auto classifier = assist::load_activity_classifier(f.file);
  int distinct = 0;
  std::vector<int> seen;
  for (const auto& v : f.data.videos) {
    const auto truth = mrf::truth_of(v);
    const auto streamed = stream(v, truth);
    ASSERT_EQ(streamed.sub_activity, truth.sub_activity) << v.id;
    const auto est = assist::estimate_activity(classifier, streamed, v.occlusion);
    EXPECT_EQ(est.activity, learning::classify_activity(f.model, v, truth)) << v.id;
    ASSERT_EQ(est.scores.size(), static_cast<size_t>(dataset::kNumActivities));
    EXPECT_EQ(est.activity, std::max_element(est.scores.begin(), est.scores.end()) - est.scores.begin());
    if (std::find(seen.begin(), seen.end(), est.activity) == seen.end()) {
      seen.push_back(est.activity);
      ++distinct;
    }
  }
  EXPECT_GE(distinct, 3) << "a classifier that answers one class would pass trivially";
}

TEST(ActivityEstimate, BeforeAnySegmentUnknownAndBadOcclusionRefused) {
  Fixture f;
  const auto& c = *f.model.activity;
  EXPECT_EQ(assist::estimate_activity(c, {}, {}).activity, -1);
  const auto truth = mrf::truth_of(f.data.videos[0]);
  EXPECT_GE(assist::estimate_activity(c, truth, {}).activity, 0);  // occlusion not known yet
  EXPECT_THROW(assist::estimate_activity(c, truth, {0.5, 0.5}), std::invalid_argument);
  std::vector<double> nan(10, 0.0);
  nan[3] = std::nan("");
  EXPECT_THROW(assist::estimate_activity(c, truth, nan), std::invalid_argument);
}

TEST(ActivityEstimate, ModelWithoutActivityClassifierOrMissingFileIsRefused) {
  Fixture f;
  f.model.activity.reset();
  learning::save_model(f.model, f.file);
  try {
    assist::load_activity_classifier(f.file);
    FAIL() << "no error";
  } catch (const learning::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("no high-level activity classifier"), std::string::npos) << e.what();
  }
  EXPECT_THROW(assist::load_activity_classifier(f.file.string() + ".missing"), std::exception);
}
