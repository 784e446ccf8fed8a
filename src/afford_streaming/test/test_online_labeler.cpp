#include <gtest/gtest.h>

#include <algorithm>

#include "afford_learning/model/model_training.hpp"
#include "afford_mrf/graph.hpp"
#include "afford_streaming/node_scores.hpp"
#include "afford_streaming/online_labeler.hpp"
#include "afford_streaming/stream_accuracy.hpp"
#include "afford_streaming/window_potentials.hpp"
#include "test_helpers.hpp"

using namespace afford;
using namespace afford::streaming;
using test::random_model;

namespace {

std::shared_ptr<const LabelingModel> make_model(const dataset::Dataset& d, unsigned seed, int window = 0,
                                                mrf::ModelOptions o = mrf::ModelOptions::full()) {
  LabelerOptions opt;
  opt.window = window;
  return std::make_shared<const LabelingModel>(random_model(d.layout, seed, o), opt);
}

std::vector<const dataset::Video*> pointers(const dataset::Dataset& d) {
  std::vector<const dataset::Video*> p;
  for (const auto& v : d.videos) p.push_back(&v);
  return p;
}

// The first `n` segments of v, as a video of their own.
dataset::Video prefix(const dataset::Video& v, int n) { return sub_video(v, 0, n); }

}  // namespace

TEST(OnlineLabeler, LastUpdateEqualsOfflineLabelingOnEveryVideo) {
  const auto d = test::synthetic_dataset(30, 11);
  for (unsigned seed : {1u, 2u, 3u}) {
    const auto model = make_model(d, seed);
    const auto offline = learning::label_videos(model->model(), pointers(d), "exact", 1);
    for (std::size_t i = 0; i < d.videos.size(); ++i) {
      const auto updates = test::stream_video(model, d.videos[i]);
      ASSERT_EQ(updates.size(), d.videos[i].segments.size());
      EXPECT_TRUE(updates.back().is_final);
      const auto streamed = test::apply_updates(updates, d.videos[i].num_objects);
      EXPECT_EQ(streamed.sub_activity, offline[i].sub_activity) << d.videos[i].id << " seed " << seed;
      EXPECT_EQ(streamed.affordance, offline[i].affordance) << d.videos[i].id << " seed " << seed;
    }
  }
}

TEST(OnlineLabeler, EachUpdateIsTheMapOfThePrefixAndCarriesWhatChanged) {
  const auto d = test::synthetic_dataset(20, 5);
  const auto model = make_model(d, 7);
  int relabeled = 0;
  for (const auto& v : d.videos) {
    const auto updates = test::stream_video(model, v);
    for (std::size_t k = 0; k < updates.size(); ++k) {
      const auto& u = updates[k];
      EXPECT_EQ(u.new_segment, static_cast<int>(k));
      EXPECT_EQ(u.segments_observed, static_cast<int>(k + 1));
      EXPECT_EQ(u.is_final, k + 1 == updates.size());
      EXPECT_TRUE(u.certified) << u.status;
      EXPECT_LE(u.score, u.bound + 1e-6);
      ASSERT_FALSE(u.segments.empty());
      EXPECT_EQ(u.segments.back().segment, static_cast<int>(k));   // the new one, last (ascending)
      for (std::size_t j = 1; j < u.segments.size(); ++j)
        EXPECT_LT(u.segments[j - 1].segment, u.segments[j].segment);
      relabeled += static_cast<int>(u.segments.size()) - 1;
      // What a subscriber holds after this update is the MAP of the video so far.
      const auto pre = prefix(v, static_cast<int>(k + 1));
      const auto offline = learning::label_videos(model->model(), {&pre}, "exact", 1)[0];
      const std::vector<Update> so_far(updates.begin(), updates.begin() + k + 1);
      const auto held = test::apply_updates(so_far, v.num_objects);
      EXPECT_EQ(held.sub_activity, offline.sub_activity) << v.id << " after segment " << k + 1;
      EXPECT_EQ(held.affordance, offline.affordance) << v.id << " after segment " << k + 1;
      // An earlier segment is reported only when its labels changed.
      if (k > 0) {
        const auto before = test::apply_updates({updates.begin(), updates.begin() + k}, v.num_objects);
        for (const auto& s : u.segments) {
          if (s.segment == static_cast<int>(k)) continue;
          EXPECT_TRUE(before.sub_activity[s.segment] != s.sub_activity ||
                      before.affordance[s.segment] != s.affordances);
        }
      }
    }
  }
  // Random weights with temporal edges relabel something somewhere (the test checks the path).
  EXPECT_GT(relabeled, 0);
}

TEST(OnlineLabeler, ScoresAreConditionalAndTheLabelMaximisesThem) {
  const auto d = test::synthetic_dataset(10, 3);
  const auto model = make_model(d, 4);
  for (const auto& v : d.videos) {
    const auto updates = test::stream_video(model, v);
    const auto& last = updates.back();
    const auto p = model->potentials(v);
    const auto y = test::apply_updates(updates, v.num_objects);
    auto labels = mrf::node_labels(p.graph, y);
    const double best = mrf::score(p, labels);
    for (const auto& s : last.segments) {
      ASSERT_EQ(s.sub_activity_scores.size(), static_cast<std::size_t>(dataset::kNumSubActivities));
      ASSERT_EQ(s.affordance_scores.size(), static_cast<std::size_t>(v.num_objects));
      const int node = p.graph.sub_activity_node[s.segment];
      for (int k = 0; k < dataset::kNumSubActivities; ++k) {
        // Changing one node's label changes the MRF's score by exactly the change of its score.
        auto changed = labels;
        changed[node] = k;
        EXPECT_NEAR(mrf::score(p, changed) - best,
                    s.sub_activity_scores[k] - s.sub_activity_scores[s.sub_activity], 1e-9);
        EXPECT_LE(s.sub_activity_scores[k], s.sub_activity_scores[s.sub_activity] + 1e-9);
      }
      for (int o = 0; o < v.num_objects; ++o) {
        ASSERT_EQ(s.affordance_scores[o].size(), static_cast<std::size_t>(dataset::kNumAffordances));
        const auto& sc = s.affordance_scores[o];
        EXPECT_EQ(std::max_element(sc.begin(), sc.end()) - sc.begin(), s.affordances[o]);
      }
    }
  }
}

TEST(OnlineLabeler, ConditioningOnTheFixedSegmentShiftsEveryScoreByOneConstant) {
  const auto d = test::synthetic_dataset(8, 21);
  const auto model = make_model(d, 9);
  std::mt19937 rng(1);
  for (const auto& v : d.videos) {
    if (v.segments.size() < 3) continue;
    const int n = static_cast<int>(v.segments.size());
    const auto context = model->potentials(sub_video(v, 0, n));
    const auto window = sub_video(v, 1, n);
    mrf::Labeling fixed;
    fixed.sub_activity = {static_cast<int>(rng() % 10)};
    fixed.affordance = {std::vector<int>(v.num_objects)};
    for (auto& a : fixed.affordance[0]) a = static_cast<int>(rng() % 12);
    const auto q = condition_on_first_segment(context, fixed, window, model->model().options);
    double offset = 0;
    for (int trial = 0; trial < 20; ++trial) {
      mrf::Labeling y;
      y.sub_activity = fixed.sub_activity;
      y.affordance = fixed.affordance;
      for (int s = 1; s < n; ++s) {
        y.sub_activity.push_back(static_cast<int>(rng() % 10));
        y.affordance.emplace_back(v.num_objects);
        for (auto& a : y.affordance.back()) a = static_cast<int>(rng() % 12);
      }
      mrf::Labeling yw;
      yw.sub_activity.assign(y.sub_activity.begin() + 1, y.sub_activity.end());
      yw.affordance.assign(y.affordance.begin() + 1, y.affordance.end());
      const double diff = mrf::score(context, y) - mrf::score(q, yw);
      if (trial == 0) offset = diff;
      EXPECT_NEAR(diff, offset, 1e-9) << v.id;
    }
  }
}

TEST(OnlineLabeler, WindowCoveringTheVideoIsTheWholeVideoAndWindowsFreezeEarlierSegments) {
  const auto d = test::synthetic_dataset(20, 8);
  const auto whole = make_model(d, 2, 0), wide = make_model(d, 2, 25), narrow = make_model(d, 2, 2);
  for (const auto& v : d.videos) {
    const auto a = test::stream_video(whole, v), b = test::stream_video(wide, v);
    EXPECT_EQ(test::apply_updates(a, v.num_objects).sub_activity, test::apply_updates(b, v.num_objects).sub_activity);
    EXPECT_EQ(test::apply_updates(a, v.num_objects).affordance, test::apply_updates(b, v.num_objects).affordance);
    for (const auto& u : test::stream_video(narrow, v)) {
      EXPECT_EQ(u.window_first, std::max(0, u.new_segment - 1));
      for (const auto& s : u.segments) EXPECT_GE(s.segment, u.window_first);
    }
  }
}

TEST(OnlineLabeler, WindowOfOneWithoutTemporalEdgesLabelsEachSegmentAlone) {
  const auto d = test::synthetic_dataset(10, 4);
  const auto model = make_model(d, 6, 1, mrf::ModelOptions::no_temporal());
  const auto offline = learning::label_videos(model->model(), pointers(d), "exact", 1);
  for (std::size_t i = 0; i < d.videos.size(); ++i) {
    const auto updates = test::stream_video(model, d.videos[i]);
    for (const auto& u : updates) EXPECT_EQ(u.segments.size(), 1u);  // nothing ever relabeled
    const auto y = test::apply_updates(updates, d.videos[i].num_objects);
    EXPECT_EQ(y.sub_activity, offline[i].sub_activity);
    EXPECT_EQ(y.affordance, offline[i].affordance);
  }
}

TEST(OnlineLabeler, ModelWithoutSubActivityNodesLabelsObjectsOnly) {
  const auto d = test::synthetic_dataset(6, 2);
  const auto model = make_model(d, 3, 0, mrf::ModelOptions::object_only());
  const auto offline = learning::label_videos(model->model(), pointers(d), "exact", 1);
  for (std::size_t i = 0; i < d.videos.size(); ++i) {
    const auto updates = test::stream_video(model, d.videos[i]);
    for (const auto& u : updates)
      for (const auto& s : u.segments) {
        EXPECT_EQ(s.sub_activity, dataset::kUnlabeled);
        EXPECT_TRUE(s.sub_activity_scores.empty());
      }
    EXPECT_EQ(test::apply_updates(updates, d.videos[i].num_objects).affordance, offline[i].affordance);
  }
}

TEST(LabelingModel, RefusesWrongWeightsAndUnknownEngines) {
  const auto d = test::synthetic_dataset(1, 1);
  auto m = random_model(d.layout, 1);
  m.w.pop_back();
  EXPECT_THROW(LabelingModel(m, {}), learning::ModelError);
  m = random_model(d.layout, 1);
  LabelerOptions o;
  o.engine = "no_such_engine";
  EXPECT_ANY_THROW(LabelingModel(m, o));
  o = {};
  o.window = -1;
  EXPECT_THROW(LabelingModel(m, o), std::invalid_argument);
}

// --- StreamLabeler: bad input is refused with the problem named and the state unchanged ---

namespace {
struct Stream {
  dataset::Dataset d = test::synthetic_dataset(6, 31);
  std::shared_ptr<const LabelingModel> model = make_model(d, 5);
  StreamLabeler labeler{model};
  const dataset::Video& video(std::size_t i) const { return d.videos[i]; }
  Update add(const dataset::Video& v, int number, StreamLabeler::Clock::time_point t = {}) {
    const auto s = static_cast<std::size_t>(number - 1);
    return labeler.add(v.id, number, v.num_objects, d.layout, v.segments.at(s), test::link_into(v, s),
                       s + 1 == v.segments.size(), t);
  }
  Problem refused(const std::function<void()>& f) {
    try {
      f();
    } catch (const StreamError& e) {
      return e.problem();
    }
    ADD_FAILURE() << "accepted";
    return Problem::UnknownVideo;
  }
};
const dataset::Video& longest(const dataset::Dataset& d) {
  return *std::max_element(d.videos.begin(), d.videos.end(), [](const auto& a, const auto& b) {
    return a.segments.size() < b.segments.size();
  });
}
}  // namespace

TEST(StreamLabeler, RefusesOutOfOrderDuplicateAndMismatchedSegmentsAndStillEqualsOffline) {
  Stream st;
  const auto& v = longest(st.d);
  ASSERT_GE(v.segments.size(), 3u);
  EXPECT_EQ(st.refused([&] { st.add(v, 2); }), Problem::OutOfOrder);  // no segment 1 yet
  st.add(v, 1);
  EXPECT_EQ(st.refused([&] { st.add(v, 1); }), Problem::Duplicate);
  EXPECT_EQ(st.refused([&] { st.add(v, 3); }), Problem::OutOfOrder);
  auto layout = st.d.layout;
  layout.object_node += 1;
  EXPECT_EQ(st.refused([&] {
    st.labeler.add(v.id, 2, v.num_objects, layout, v.segments[1], v.temporal[0], false);
  }), Problem::LayoutMismatch);
  auto bad = v.segments[1];
  bad.sub_activity_node.push_back(static_cast<std::uint16_t>(st.d.layout.sub_activity_node));
  EXPECT_EQ(st.refused([&] {
    st.labeler.add(v.id, 2, v.num_objects, st.d.layout, bad, v.temporal[0], false);
  }), Problem::Malformed);
  EXPECT_EQ(st.refused([&] {
    st.labeler.add(v.id, 2, v.num_objects, st.d.layout, v.segments[1], std::nullopt, false);
  }), Problem::Malformed);
  const int other = v.num_objects == 1 ? 2 : 1;
  EXPECT_EQ(st.refused([&] {
    st.labeler.add(v.id, 2, other, st.d.layout, v.segments[1], v.temporal[0], false);
  }), Problem::Malformed);
  ASSERT_EQ(st.labeler.find(v.id)->segments_observed(), 1);
  Update last;
  for (int k = 2; k <= static_cast<int>(v.segments.size()); ++k) last = st.add(v, k);
  EXPECT_TRUE(last.is_final);
  EXPECT_EQ(st.labeler.open_videos(), 0u);
  EXPECT_EQ(st.refused([&] { st.add(v, 2); }), Problem::Duplicate);   // a late copy
  const auto offline = learning::label_videos(st.model->model(), {&v}, "exact", 1)[0];
  // The rejected segments changed nothing: replaying the video (segment 1 starts it again)
  // gives the offline labels again.
  std::vector<Update> replay;
  for (int k = 1; k <= static_cast<int>(v.segments.size()); ++k) replay.push_back(st.add(v, k));
  const auto y = test::apply_updates(replay, v.num_objects);
  EXPECT_EQ(y.sub_activity, offline.sub_activity);
  EXPECT_EQ(y.affordance, offline.affordance);
}

TEST(StreamLabeler, InterleavedVideosKeepTheirOwnState) {
  Stream st;
  std::vector<std::vector<Update>> updates(st.d.videos.size());
  std::size_t longest_len = 0;
  for (const auto& v : st.d.videos) longest_len = std::max(longest_len, v.segments.size());
  for (std::size_t k = 1; k <= longest_len; ++k)
    for (std::size_t i = 0; i < st.d.videos.size(); ++i)
      if (k <= st.video(i).segments.size()) updates[i].push_back(st.add(st.video(i), static_cast<int>(k)));
  const auto offline = learning::label_videos(st.model->model(), pointers(st.d), "exact", 1);
  for (std::size_t i = 0; i < st.d.videos.size(); ++i) {
    const auto y = test::apply_updates(updates[i], st.video(i).num_objects);
    EXPECT_EQ(y.sub_activity, offline[i].sub_activity);
    EXPECT_EQ(y.affordance, offline[i].affordance);
  }
}

TEST(StreamLabeler, DropsVideosThatNeverEnd) {
  Stream st;
  const auto& v = longest(st.d);
  const StreamLabeler::Clock::time_point t0{};
  st.add(v, 1, t0);
  st.add(v, 2, t0 + std::chrono::seconds(5));
  EXPECT_TRUE(st.labeler.drop_idle(t0 + std::chrono::seconds(10), std::chrono::seconds(6)).empty());
  const auto dropped = st.labeler.drop_idle(t0 + std::chrono::seconds(12), std::chrono::seconds(6));
  ASSERT_EQ(dropped.size(), 1u);
  EXPECT_EQ(dropped[0].video_id, v.id);
  EXPECT_EQ(dropped[0].segments_observed, 2);
  EXPECT_NEAR(dropped[0].idle_seconds, 7.0, 1e-9);
  EXPECT_EQ(st.labeler.open_videos(), 0u);
  EXPECT_EQ(st.refused([&] { st.add(v, 3); }), Problem::OutOfOrder);  // forgotten
}

TEST(StreamAccuracy, CausalIsTheFirstPublicationFinalTheLatestAndMissingCountsAsWrong) {
  dataset::Video v;
  v.id = "1";
  v.num_objects = 1;
  v.segments.resize(3);
  for (int s = 0; s < 3; ++s) {
    v.segments[s].sub_activity = s;
    v.segments[s].affordances = {s};
  }
  StreamAccuracy acc;
  acc.observe("1", 0, 5, {5});   // wrong at first
  acc.observe("1", 0, 0, {0});   // right in the end
  acc.observe("1", 1, 1, {7});
  // segment 3 never published
  const auto c = acc.causal_accuracy({&v}), f = acc.final_accuracy({&v});
  EXPECT_EQ(c.sub_activity_total, 3);
  EXPECT_EQ(c.sub_activity_right, 1);
  EXPECT_EQ(f.sub_activity_right, 2);
  EXPECT_EQ(c.affordance_right, 0);
  EXPECT_EQ(f.affordance_right, 1);
  EXPECT_EQ(f.affordance_total, 3);
}
