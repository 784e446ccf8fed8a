// Scoring a stream: causal (first label) and final accuracy per video and in total, the stream is
// complete only with stream_end and every video's final plan, and inconsistent input is refused.
#include <gtest/gtest.h>

#include <sstream>

#include "afford_assist/stream_report.hpp"

using namespace afford::assist;

namespace {
TruthSegment truth(const std::string& id, int index, int sub, std::vector<int> aff, bool last, int activity) {
  TruthSegment t;
  t.video_id = id;
  t.index = index;
  t.sub_activity = sub;
  t.affordances = std::move(aff);
  t.last_in_video = last;
  t.activity = activity;
  t.subject = 3;
  return t;
}
LabelUpdateView labels(const std::string& id, int observed, std::vector<SegmentUpdate> s, bool final) {
  LabelUpdateView u;
  u.video_id = id;
  u.segments_observed = u.new_segment = observed;
  u.segments = std::move(s);
  u.is_final = final;
  return u;
}
PlanView plan(const std::string& id, bool final, bool act) {
  PlanView p;
  p.video_id = id;
  p.description = "clear the table";
  p.act = act;
  p.reason = act ? "having_meal, done" : "waiting";
  p.is_final = final;
  return p;
}
}  // namespace

TEST(StreamReport, CausalAndFinalAccuracyActivityAndCompleteness) {
  StreamScore s;
  s.add_truth(truth("A", 1, 0, {1, 2}, false, 3));
  s.add_truth(truth("A", 2, 4, {6, 2}, true, 3));
  s.add_truth(truth("B", 1, 5, {7}, true, 1));
  // A: segment 1 first wrong (sub-activity 2, affordances {1, 1}), corrected with segment 2.
  s.add_labels(labels("A", 1, {{1, 2, {1, 1}}}, false));
  s.add_labels(labels("A", 2, {{1, 0, {1, 2}}, {2, 4, {6, 2}}}, true));
  s.add_labels(labels("B", 1, {{1, 5, {3}}}, true));
  s.add_activity({"A", 3, 2, true});
  s.add_activity({"B", 4, 1, true});
  s.add_plan(plan("A", true, true));
  EXPECT_FALSE(s.complete()) << "no stream_end, no plan for B";
  s.end_stream();
  EXPECT_FALSE(s.complete()) << "no final plan for B";
  s.add_plan(plan("B", false, false));
  EXPECT_FALSE(s.complete());
  s.add_plan(plan("B", true, false));
  EXPECT_TRUE(s.complete());

  const auto r = s.report();
  ASSERT_EQ(r.videos.size(), 2u);
  const auto& a = r.videos[0];
  EXPECT_EQ(a.video_id, "A");
  EXPECT_EQ(a.segments_truth, 2);
  EXPECT_EQ(a.sub_activity_causal.correct, 1);
  EXPECT_EQ(a.sub_activity_final.correct, 2);
  EXPECT_EQ(a.affordance_causal.correct, 3);  // 1 of 2, then 2 of 2
  EXPECT_EQ(a.affordance_final.correct, 4);
  EXPECT_EQ(a.affordance_final.total, 4);
  EXPECT_EQ(r.activity.correct, 1);
  EXPECT_EQ(r.activity.total, 2);
  EXPECT_EQ(r.acted, 1);
  EXPECT_EQ(r.sub_activity_final.correct, 3);
  EXPECT_EQ(r.sub_activity_final.total, 3);
  EXPECT_EQ(r.affordance_final.correct, 4);
  EXPECT_EQ(r.affordance_final.total, 5);
  EXPECT_TRUE(r.incomplete.empty());
  std::ostringstream out;
  write_report(out, r);
  EXPECT_NE(out.str().find("having_meal"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("activity: 1 / 2 correct"), std::string::npos) << out.str();
}

TEST(StreamReport, UnlabeledSegmentsCountAsWrongAndAVideoThatNeverEndsIsIncomplete) {
  StreamScore s;
  s.add_truth(truth("A", 1, 0, {1}, false, 3));
  s.add_truth(truth("A", 2, 1, {1}, false, 3));
  s.add_labels(labels("A", 1, {{1, 0, {1}}}, false));
  s.end_stream();
  EXPECT_FALSE(s.complete());
  const auto r = s.report();
  EXPECT_EQ(r.videos[0].sub_activity_final.correct, 1);
  EXPECT_EQ(r.videos[0].sub_activity_final.total, 2);
  ASSERT_EQ(r.incomplete.size(), 1u);
  EXPECT_NE(r.incomplete[0].find("never came"), std::string::npos);
  EXPECT_THROW(s.add_labels(labels("A", 3, {{3, 0, {1}}}, false)), std::invalid_argument);
  EXPECT_THROW(s.add_truth(truth("", 1, 0, {}, true, 1)), std::invalid_argument);
  EXPECT_THROW(s.add_truth(truth("A", 0, 0, {}, true, 1)), std::invalid_argument);
}

#include "afford_assist/segment_latency.hpp"

TEST(SegmentLatency, PairsEndsPerSegmentKeepsFirstArrivalsAndTakesNearestRankPercentiles) {
  SegmentLatency l;
  for (int k = 1; k <= 100; ++k) {
    l.published("v", k, 1'000'000'000LL * k);
    l.labeled("v", k, 1'000'000'000LL * k + 1'000'000LL * k);  // k ms
    l.labeled("v", k, 1'000'000'000LL * k + 900'000'000LL);    // a later relabel: ignored
  }
  l.planned("v", 1, 1'000'000'000LL + 5'000'000LL);
  l.published("w", 1, 0);  // never labeled
  EXPECT_EQ(l.segments_published(), 101u);
  const auto p = percentiles(l.to_labels_ms());
  EXPECT_EQ(p.count, 100u);
  EXPECT_DOUBLE_EQ(p.p50_ms, 50.0);
  EXPECT_DOUBLE_EQ(p.p99_ms, 99.0);
  EXPECT_DOUBLE_EQ(p.max_ms, 100.0);
  ASSERT_EQ(l.to_plan_ms().size(), 1u);
  EXPECT_DOUBLE_EQ(l.to_plan_ms()[0], 5.0);
  EXPECT_EQ(percentiles({}).count, 0u);
}
