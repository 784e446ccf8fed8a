// On the released ground-truth features: streaming every fold video segment by segment ends, after
// each video's last segment, with exactly the labels offline labeling gives, for a model trained
// here with a low iteration cap (any weights prove the equality; trained ones make realistic MAP
// problems) and for a window covering every video; windows of 3 segments stay certified.
#include <gtest/gtest.h>

#include "afford_dataset/folds.hpp"
#include "afford_dataset/mat_file.hpp"
#include "afford_learning/model/model_training.hpp"
#include "afford_streaming/online_labeler.hpp"
#include "afford_test_support/cad120.hpp"
#include "test_helpers.hpp"

using namespace afford;
using namespace afford::streaming;

TEST(RealData, LastUpdateEqualsOfflineLabelingOnEveryFoldVideo) {
  AFFORD_REQUIRE_CAD120(mat, "features/groundtruth/CAD120.mat");
  AFFORD_REQUIRE_CAD120(folds_dir, "folds");
  const auto data = dataset::read_features(mat);
  const auto folds = dataset::read_folds(folds_dir, data);
  std::vector<const dataset::Video*> train, all;
  for (const auto& id : folds.folds[0].train) train.push_back(data.find(id));
  for (const auto& id : folds.all_ids()) all.push_back(data.find(id));
  learning::SsvmOptions ssvm;
  ssvm.max_iterations = 15;  // any weights prove the equality; a few planes keep the test short
  const auto trained = learning::train_ssvm(data, train, mrf::ModelOptions::full(), ssvm, 0, nullptr,
                                             "groundtruth");
  const auto offline = learning::label_videos(trained, all, "exact", 0);

  LabelerOptions whole, wide, narrow;
  wide.window = 100;
  narrow.window = 3;
  for (const auto& opt : {whole, wide, narrow}) {
    const auto model = std::make_shared<const LabelingModel>(trained, opt);
    int relabeled = 0;
    for (std::size_t i = 0; i < all.size(); ++i) {
      const auto updates = test::stream_video(model, *all[i]);
      for (const auto& u : updates) {
        EXPECT_TRUE(u.certified) << all[i]->id << ": " << u.status;
        relabeled += static_cast<int>(u.segments.size()) - 1;
      }
      if (opt.window == 3) continue;   // a window of 3 need not reach the offline labels
      const auto y = test::apply_updates(updates, all[i]->num_objects);
      EXPECT_EQ(y.sub_activity, offline[i].sub_activity) << all[i]->id << " window " << opt.window;
      EXPECT_EQ(y.affordance, offline[i].affordance) << all[i]->id << " window " << opt.window;
    }
    std::cout << "window " << opt.window << ": " << relabeled << " earlier segments relabeled over "
              << all.size() << " videos\n";
  }
}
