// The real-features path through real DDS (domain 110): FeatureSource replays one test subject's 31
// ground-truth videos, Labeling labels them online, and after each video's last segment the labels
// a subscriber holds equal offline labeling (`afford label`, learning::label_videos) of the same
// model on the same videos, segment for segment. The model is trained here with a low iteration
// cap on the other subjects' fold videos (any weights prove the equality).
//
// Manual run with other models: AFFORD_STREAM_FOLD_MODELS=<folder with full_fold{1..4}.model>
// runs FoldModelsOnEverySubject (each fold's model on its own test subject) and prints causal and
// final accuracy beside the offline figures, and per-segment latency; AFFORD_STREAM_WINDOW=K
// does the same with a window of K segments (equality then only where videos are at most K long).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <iomanip>
#include <iostream>

#include "afford_dataset/folds.hpp"
#include "afford_dataset/mat_file.hpp"
#include "afford_learning/model/model_training.hpp"
#include "afford_streaming/stream_accuracy.hpp"
#include "afford_test_support/cad120.hpp"
#include "streamed_labeling_harness.hpp"

using namespace afford;
using afford_components::test::StreamSetup;

namespace {

struct Data {
  std::filesystem::path features, folds, annotations;
  dataset::Dataset data;
  dataset::Folds fold_lists;
};

struct Outcome {
  bool all_equal = true;
  streaming::Accuracy causal, final, offline;
  std::vector<double> latency_ms, inference_ms;
  std::size_t updates = 0, relabeled = 0;
};

// Streams `fold`'s test subject with `model_file` and checks everything a subscriber can check.
Outcome stream_and_compare(const Data& d, const dataset::Fold& fold, const std::filesystem::path& model_file,
                           int domain, int window = 0) {
  const auto model = learning::load_model(model_file);
  std::vector<const dataset::Video*> videos;
  for (const auto& id : fold.test()) videos.push_back(d.data.find(id));
  const auto offline = learning::label_videos(model, videos, "exact", 0);

  StreamSetup s;
  s.domain = domain;
  s.model = model_file;
  s.features = d.features;
  s.folds = d.folds;
  s.annotations = d.annotations;
  s.subject = fold.subject;
  s.window = window;
  s.expected_videos = videos.size();
  const auto run = afford_components::test::run_stream(s);

  Outcome out;
  EXPECT_TRUE(run.stream_end);
  EXPECT_EQ(run.finished.size(), videos.size());
  EXPECT_EQ(run.counts.dropped_total(), 0u);
  EXPECT_EQ(run.counts.inactive, 0u);
  std::size_t segments = 0;
  for (const auto* v : videos) segments += v->segments.size();
  EXPECT_EQ(run.published, segments);
  EXPECT_EQ(run.updates.size(), segments);   // one update per segment, none lost

  streaming::StreamAccuracy accuracy;
  for (const auto& u : run.updates) {
    out.latency_ms.push_back(u.latency_ms());
    out.inference_ms.push_back(u.inference_ms());
    out.relabeled += u.segments().size() - 1;
    EXPECT_TRUE(u.certified()) << u.video_id() << ": " << u.engine_status();
    EXPECT_EQ(u.segments().back().segment().index(), u.new_segment());
    for (const auto& sl : u.segments()) {
      std::vector<int> aff;
      for (const auto& o : sl.objects()) aff.push_back(afford_components::label_from_wire(o.affordance()));
      accuracy.observe(u.video_id(), static_cast<int>(sl.segment().index()) - 1,
                       afford_components::label_from_wire(sl.sub_activity()), aff);
    }
  }
  out.updates = run.updates.size();
  for (std::size_t i = 0; i < videos.size(); ++i) {
    const auto& v = *videos[i];
    const auto held = afford_components::test::held_labels(run.updates, v.id);
    const bool equal = held.sub_activity == offline[i].sub_activity && held.affordance == offline[i].affordance;
    // A window shorter than the video need not reach the offline labels (online_labeler.hpp).
    if (window == 0) {
      EXPECT_TRUE(equal) << "video " << v.id << ": streamed labels differ from offline labeling";
    }
    out.all_equal = out.all_equal && equal;
    for (std::size_t k = 0; k < v.segments.size(); ++k) out.offline.add(v.segments[k], offline[i].sub_activity[k], offline[i].affordance[k]);
    // The final update forwards the video's occlusion features.
    for (const auto& u : run.updates)
      if (u.video_id() == v.id && u.is_final()) {
        EXPECT_EQ(u.occlusion(), v.occlusion) << v.id;
      }
  }
  out.causal = accuracy.causal_accuracy(videos);
  out.final = accuracy.final_accuracy(videos);
  if (window == 0) {
    EXPECT_EQ(out.final.sub_activity_right, out.offline.sub_activity_right);
    EXPECT_EQ(out.final.affordance_right, out.offline.affordance_right);
  }
  return out;
}

void print_row(int subject, const Outcome& o) {
  using afford_components::test::percentile;
  std::cout << std::fixed << std::setprecision(1) << "subject " << subject << "  equal " << (o.all_equal ? "yes" : "NO")
            << "  sub-activity causal " << 100 * o.causal.sub_activity() << " final " << 100 * o.final.sub_activity()
            << " offline " << 100 * o.offline.sub_activity() << "  affordance causal " << 100 * o.causal.affordance()
            << " final " << 100 * o.final.affordance() << " offline " << 100 * o.offline.affordance()
            << std::setprecision(2) << "  latency p50 " << percentile(o.latency_ms, 0.5) << " ms p99 "
            << percentile(o.latency_ms, 0.99) << " ms (inference p50 " << percentile(o.inference_ms, 0.5)
            << " p99 " << percentile(o.inference_ms, 0.99) << ")  " << o.updates << " updates, " << o.relabeled
            << " earlier segments relabeled\n";
}

#define REQUIRE_DATA(d)                                                            \
  AFFORD_REQUIRE_CAD120(mat_path, "features/groundtruth/CAD120.mat");              \
  AFFORD_REQUIRE_CAD120(folds_path, "folds");                                      \
  AFFORD_REQUIRE_CAD120(annotations_path, "annotations");                          \
  Data d{mat_path.parent_path(), folds_path, annotations_path, dataset::read_features(mat_path), {}}; \
  d.fold_lists = dataset::read_folds(folds_path, d.data)

}  // namespace

TEST(StreamedLabeling, EqualsOfflineLabelingOnEveryVideoOfATestSubject) {
  REQUIRE_DATA(d);
  const auto& fold = d.fold_lists.folds[0];
  std::vector<const dataset::Video*> train;
  for (const auto& id : fold.train) train.push_back(d.data.find(id));
  learning::SsvmOptions ssvm;
  ssvm.max_iterations = 15;  // any weights prove the equality; a few planes keep the test short
  const auto model = learning::train_ssvm(d.data, train, mrf::ModelOptions::full(), ssvm, 0, nullptr,
                                             "groundtruth");
  const auto file = std::filesystem::temp_directory_path() /
                    ("afford_streamed_labeling_" + std::to_string(::getpid()) + ".model");
  learning::save_model(model, file);
  const auto outcome = stream_and_compare(d, fold, file, 110);
  std::filesystem::remove(file);
  EXPECT_TRUE(outcome.all_equal);
  EXPECT_GT(outcome.relabeled, 0u);   // the path that revises earlier segments was exercised
  print_row(fold.subject, outcome);
}

TEST(StreamedLabeling, FoldModelsOnEverySubject) {
  const char* dir = std::getenv("AFFORD_STREAM_FOLD_MODELS");
  if (!dir || !*dir) GTEST_SKIP() << "manual run: set AFFORD_STREAM_FOLD_MODELS to a folder with full_fold{1..4}.model";
  REQUIRE_DATA(d);
  const char* window_text = std::getenv("AFFORD_STREAM_WINDOW");
  const int window = window_text ? std::atoi(window_text) : 0;
  std::cout << "window " << window << (window == 0 ? " (whole video)" : " segments") << "\n";
  for (int k = 0; k < 4; ++k) {
    const auto file = std::filesystem::path(dir) / ("full_fold" + std::to_string(k + 1) + ".model");
    ASSERT_TRUE(std::filesystem::exists(file)) << file;
    const auto outcome = stream_and_compare(d, d.fold_lists.folds[k], file, 111, window);
    print_row(d.fold_lists.folds[k].subject, outcome);
  }
}
