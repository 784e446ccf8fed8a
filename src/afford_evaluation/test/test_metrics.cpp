// The metrics against values computed by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include "afford_evaluation/metrics.hpp"

using namespace afford::evaluation;

namespace {

// 3 classes. truth/pred pairs: (0,0) x3, (0,1) x1, (1,1) x2, (2,1) x1, (2,-1) x1, plus an
// unlabelled node (-1, 2) that must be ignored. Class 2 is never predicted.
ConfusionMatrix example() {
  ConfusionMatrix m(3);
  for (int i = 0; i < 3; ++i) m.add(0, 0);
  m.add(0, 1);
  m.add(1, 1);
  m.add(1, 1);
  m.add(2, 1);
  m.add(2, -1);
  m.add(-1, 2);
  return m;
}

}  // namespace

TEST(Confusion, RowsArePredictedColumnsAreTrue) {
  auto m = example();
  EXPECT_EQ(m.at(1, 0), 1);  // predicted 1, truly 0
  EXPECT_EQ(m.at(0, 1), 0);
  EXPECT_EQ(m.at(1, 2), 1);
  EXPECT_EQ(m.unpredicted(2), 1);
  EXPECT_EQ(m.tc(0), 4);
  EXPECT_EQ(m.tc(2), 2);
  EXPECT_EQ(m.pc(1), 4);
  EXPECT_EQ(m.pc(2), 0);
  EXPECT_EQ(m.total(), 8);
  EXPECT_THROW(m.add(3, 0), std::out_of_range);
}

TEST(Scores, MicroAndMacroByHand) {
  auto m = example();
  // tp = 3 + 2 + 0 = 5; pc = 7 (one node unpredicted); tc = 8.
  // per class: P0 = 3/3, R0 = 3/4; P1 = 2/4, R1 = 2/2; P2 = 0 (pc = 0), R2 = 0/2.
  auto s = score(m, MacroAverage::AllClasses);
  EXPECT_DOUBLE_EQ(s.micro_p, 5.0 / 7.0);
  EXPECT_DOUBLE_EQ(s.micro_r, 5.0 / 8.0);
  EXPECT_DOUBLE_EQ(s.macro_p, (1.0 + 0.5 + 0.0) / 3.0);
  EXPECT_DOUBLE_EQ(s.macro_r, (0.75 + 1.0 + 0.0) / 3.0);
  // F1_0 = 2*1*0.75/1.75 = 6/7, F1_1 = 2*0.5*1/1.5 = 2/3, F1_2 = 0.
  EXPECT_DOUBLE_EQ(s.macro_f1, (6.0 / 7.0 + 2.0 / 3.0) / 3.0);
}

TEST(Scores, AffordanceRuleSkipsClassesWithoutTruth) {
  ConfusionMatrix m(4);  // class 3 never occurs in truth but is predicted once
  m.add(0, 0);
  m.add(0, 3);
  m.add(1, 1);
  m.add(2, 0);
  // classes with tc > 0: 0, 1, 2. P0 = 1/2, P1 = 1, P2 = 0; R0 = 1/2, R1 = 1, R2 = 0.
  auto s = score(m, MacroAverage::ClassesWithTruth);
  EXPECT_DOUBLE_EQ(s.macro_p, 0.5);
  EXPECT_DOUBLE_EQ(s.macro_r, 0.5);
  EXPECT_DOUBLE_EQ(s.micro_p, 0.5);
  auto all = score(m, MacroAverage::AllClasses);  // class 3: P = 0/1, R = 0 (tc = 0)
  EXPECT_DOUBLE_EQ(all.macro_p, 1.5 / 4.0);
}

TEST(MeanSe, PopulationSdOverSqrtN) {
  // values 80, 82, 84, 86: mean 83, pop variance (9+1+1+9)/4 = 5, se = sqrt(5)/2.
  auto r = mean_se({80, 82, 84, 86});
  EXPECT_DOUBLE_EQ(r.mean, 83.0);
  EXPECT_DOUBLE_EQ(r.se, std::sqrt(5.0) / 2.0);
  EXPECT_DOUBLE_EQ(mean_se({}).mean, 0.0);
}

TEST(Segmental, PerfectPredictionIsOne) {
  SegmentalCounts c;
  add_segmental(c, {0, 0, 1, 2, 2}, {0, 0, 1, 2, 2}, 0.5);
  EXPECT_EQ(c.tp, 3);
  EXPECT_EQ(c.fp, 0);
  EXPECT_EQ(c.fn, 0);
  EXPECT_DOUBLE_EQ(c.f1(), 1.0);
}

TEST(Segmental, OverlapThresholdsByHand) {
  // truth runs: A [0,4), B [4,6). prediction runs: A [0,2), B [2,6).
  // IoU(predA, A) = 2/4 = 0.5; IoU(predB, B) = 2/4 = 0.5.
  std::vector<int> truth{0, 0, 0, 0, 1, 1}, pred{0, 0, 1, 1, 1, 1};
  SegmentalCounts at50, at25, at75;
  add_segmental(at50, truth, pred, 0.50);
  add_segmental(at25, truth, pred, 0.25);
  add_segmental(at75, truth, pred, 0.75);
  EXPECT_EQ(at50.tp, 2);
  EXPECT_DOUBLE_EQ(at50.f1(), 1.0);
  EXPECT_DOUBLE_EQ(at25.f1(), 1.0);
  EXPECT_EQ(at75.tp, 0);
  EXPECT_EQ(at75.fp, 2);
  EXPECT_EQ(at75.fn, 2);
  EXPECT_DOUBLE_EQ(at75.f1(), 0.0);
}

TEST(Segmental, OverSegmentationCostsFalsePositives) {
  // truth one run of A (4 units); prediction A B A A -> runs A[0,1), B[1,2), A[2,4).
  // predA1: IoU 1/4 -> at 0.10 TP (hit); predB: no B in truth -> FP; predA2: best is the same
  // true run, already hit -> FP. tp 1, fp 2, fn 0: P 1/3, R 1, F1 = 0.5.
  SegmentalCounts c;
  add_segmental(c, {0, 0, 0, 0}, {0, 1, 0, 0}, 0.10);
  EXPECT_EQ(c.tp, 1);
  EXPECT_EQ(c.fp, 2);
  EXPECT_EQ(c.fn, 0);
  EXPECT_DOUBLE_EQ(c.f1(), 0.5);
}

TEST(Segmental, UnlabelledTruthRemovedAndLengthsUsed) {
  // Lengths 1, 3, 1: truth A, (unlabelled), A -> after removal two adjacent A units form one run.
  SegmentalCounts c;
  add_segmental(c, {0, -1, 0}, {0, 1, 0}, 0.5, {1.0, 3.0, 1.0});
  EXPECT_EQ(c.tp, 1);
  EXPECT_EQ(c.fp, 0);
  // Length-weighted IoU: truth A [0,1) B [1,4); prediction A [0,4): IoU with A = 1/4.
  SegmentalCounts w;
  add_segmental(w, {0, 1}, {0, 0}, 0.5, {1.0, 3.0});
  EXPECT_EQ(w.tp, 0);
  EXPECT_EQ(w.fp, 1);
  EXPECT_EQ(w.fn, 2);
  EXPECT_THROW(add_segmental(w, {0}, {0, 1}, 0.5), std::invalid_argument);
}

// Frames, not segments, are the units once the scored labels come from another segmentation:
// truth cut 1-4 | 5-8 (classes 0, 1), the prediction cut 1-3 | 4-8, frame 9 unlabelled.
TEST(Frames, CountEveryFrameOnceByHand) {
  const std::vector<int> truth = {0, 0, 0, 0, 1, 1, 1, 1, -1};
  const std::vector<int> predicted = {0, 0, 0, 1, 1, 1, 1, 1, 1};
  ConfusionMatrix m(2);
  add_frames(m, truth, predicted);
  EXPECT_EQ(m.total(), 8);
  // class 0: tp 3, pc 3, tc 4; class 1: tp 4, pc 5, tc 4.
  const auto s = score(m, MacroAverage::AllClasses);
  EXPECT_DOUBLE_EQ(s.micro_p, 7.0 / 8.0);
  EXPECT_DOUBLE_EQ(s.micro_r, 7.0 / 8.0);
  EXPECT_DOUBLE_EQ(s.macro_p, (1.0 + 0.8) / 2.0);
  EXPECT_DOUBLE_EQ(s.macro_r, (0.75 + 1.0) / 2.0);
  // F1_0 = 2*1*0.75/1.75 = 6/7, F1_1 = 2*0.8*1/1.8 = 8/9.
  EXPECT_DOUBLE_EQ(s.macro_f1, (6.0 / 7.0 + 8.0 / 9.0) / 2.0);
  // Segmental F1 over the same frames: IoU 3/4 for the first segment, 4/5 for the second.
  for (const auto& [overlap, f1] : std::vector<std::pair<double, double>>{{0.5, 1.0}, {0.8, 0.5}, {0.85, 0.0}}) {
    SegmentalCounts c;
    add_segmental(c, truth, predicted, overlap);
    EXPECT_DOUBLE_EQ(c.f1(), f1) << overlap;
  }
  EXPECT_THROW(add_frames(m, truth, {0, 1}), std::invalid_argument);
}
