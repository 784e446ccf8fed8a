// Online segmentation = offline segmentation: random skeleton streams through OnlineSegmenter
// give exactly merge_short_segments(graph_segmentation / uniform_segmentation) with
// sample_frames, for both graph methods, every filter and distance, the released code's options,
// many k and lengths; segments leave before the video ends; the look-ahead bound forces cuts
// (counted) on a stream whose boundaries never settle; bad frames are refused.
#include <gtest/gtest.h>

#include <random>

#include "afford_segmentation/merge_and_sample.hpp"
#include "afford_segmentation/online_segmentation.hpp"

using namespace afford;
using namespace afford::segmentation;

namespace {

// A moving body: a random walk of the arms with occasional jumps (new sub-activities) and pauses.
raw::Skeleton random_skeleton(int frames, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> step(0, 8);
  std::uniform_real_distribution<double> u(0, 1);
  raw::Skeleton s;
  std::array<Eigen::Vector3d, raw::kNumJoints> p;
  for (int j = 0; j < raw::kNumJoints; ++j) p[j] = {100.0 * j, 50.0 * (j % 3), 2000};
  int first = 1 + static_cast<int>(seed % 5);   // files need not start at frame 1
  for (int t = 0; t < frames; ++t) {
    const bool jump = u(rng) < 0.03, pause = u(rng) < 0.3;
    for (int j = 0; j < raw::kNumJoints; ++j)
      if (!pause) p[j] += Eigen::Vector3d(step(rng), step(rng), step(rng)) * (jump ? 12 : 1);
    raw::SkeletonFrame f;
    f.frame = first + t;
    for (int j = 0; j < raw::kNumJoints; ++j) f.joints[j].position = p[j];
    const double a = 0.001 * t;
    f.joints[raw::kHead].orientation << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
    s.frames.push_back(f);
  }
  return s;
}

std::vector<OnlineSegment> offline(const raw::Skeleton& s, const OnlineOptions& o) {
  Segments raw;
  if (o.graph) {
    raw = graph_segmentation(s, o.graph_options);
  } else {
    std::vector<int> frames;
    for (const auto& f : s.frames) frames.push_back(f.frame);
    raw = uniform_segmentation(frames, o.uniform_size, o.uniform_offset);
  }
  std::vector<OnlineSegment> out;
  const auto merged = merge_short_segments(raw, o.min_length);
  for (std::size_t k = 0; k < merged.size(); ++k)
    out.push_back({static_cast<int>(k) + 1, merged[k], sample_frames(merged[k]), k + 1 == merged.size()});
  return out;
}

struct Streamed {
  std::vector<OnlineSegment> segments;
  std::vector<int> emitted_after;   // per segment: frames pushed when it came out (-1: at finish)
  int forced = 0;
};

Streamed online(const raw::Skeleton& s, const OnlineOptions& o) {
  Streamed r;
  OnlineSegmenter seg(o);
  for (const auto& f : s.frames)
    for (auto& x : seg.push(f)) {
      r.segments.push_back(std::move(x));
      r.emitted_after.push_back(f.frame);
    }
  for (auto& x : seg.finish()) {
    r.segments.push_back(std::move(x));
    r.emitted_after.push_back(-1);
  }
  r.forced = seg.forced_cuts();
  return r;
}

void expect_same(const std::vector<OnlineSegment>& a, const std::vector<OnlineSegment>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].index, b[k].index) << what << " segment " << k;
    ASSERT_EQ(a[k].frames, b[k].frames) << what << " segment " << k;
    EXPECT_EQ(a[k].sampled, b[k].sampled) << what << " segment " << k;
    EXPECT_EQ(a[k].last_in_video, b[k].last_in_video) << what << " segment " << k;
  }
}

}  // namespace

TEST(OnlineSegmentation, GraphEqualsOfflineForEveryOption) {
  int compared = 0, early = 0, total = 0;
  for (int method : {1, 2})
    for (double k : {30.0, 300.0, 3000.0, 30000.0})
      for (int variant = 0; variant < 4; ++variant)
        for (int length : {1, 2, 3, 4, 7, 60, 400}) {
          OnlineOptions o;
          o.max_lookahead = 0;   // unbounded: must equal offline exactly
          o.graph_options = variant == 3 ? GraphOptions::released_code(method, k) : GraphOptions{};
          o.graph_options.method = method;
          o.graph_options.k = k;
          if (variant == 1) o.graph_options.filter = Filter::None, o.graph_options.distance = Distance::Squared;
          if (variant == 2) o.graph_options.max_segment_length = 0, o.graph_options.filter = Filter::SequentialMinimum;
          const auto s = random_skeleton(length, static_cast<std::uint32_t>(method * 1000 + k + variant * 7 + length));
          const std::string what = "m" + std::to_string(method) + " k " + std::to_string(k) + " variant " +
                                   std::to_string(variant) + " length " + std::to_string(length);
          const auto got = online(s, o);
          expect_same(got.segments, offline(s, o), what);
          EXPECT_EQ(got.forced, 0) << what;
          ++compared;
          if (length == 400 && k <= 3000)
            for (int e : got.emitted_after) early += e >= 0, ++total;
        }
  EXPECT_EQ(compared, 2 * 4 * 4 * 7);
  // Online means before the end: most segments of the long videos leave while frames still come
  // (with k up to 3000; a larger k makes components that stay open until the cut is forced).
  EXPECT_GT(early, total / 2) << early << " of " << total << " segments before the video ended";
}

TEST(OnlineSegmentation, UniformEqualsOffline) {
  for (int size : {1, 3, 20, 50})
    for (int offset : {0, 2, 7})
      for (int length : {1, 5, 19, 20, 21, 137}) {
        OnlineOptions o;
        o.graph = false;
        o.uniform_size = size;
        o.uniform_offset = offset;
        const auto s = random_skeleton(length, 1);
        expect_same(online(s, o).segments, offline(s, o),
                    "uniform " + std::to_string(size) + " offset " + std::to_string(offset) + " length " + std::to_string(length));
      }
}

TEST(OnlineSegmentation, LookAheadBoundForcesCutsOnAStreamThatNeverSettles) {
  // Ever slower motion: every edge lighter than the one before and than k, so no later edge is
  // as heavy and no left component cuts it: nothing is decided before the video ends; with the
  // bound, segments still come out, at most ~bound frames late.
  raw::Skeleton s;
  double x = 0;
  for (int t = 0; t < 2000; ++t) {
    raw::SkeletonFrame f;
    f.frame = t + 1;
    f.joints[raw::kRightHand].position = {x, 0, 0};
    x += 1000.0 / (t + 10);
    s.frames.push_back(f);
  }
  OnlineOptions o;
  o.graph_options.filter = Filter::None;
  o.graph_options.k = 1000;
  o.graph_options.max_segment_length = 0;
  o.max_lookahead = 0;
  const auto unbounded = online(s, o);
  for (int e : unbounded.emitted_after) EXPECT_EQ(e, -1) << "an undecidable stream cannot emit early";
  o.max_lookahead = 100;
  const auto bounded = online(s, o);
  EXPECT_GT(bounded.forced, 0);
  int before_end = 0;
  for (std::size_t k = 0; k < bounded.segments.size(); ++k) {
    if (bounded.emitted_after[k] < 0) continue;
    ++before_end;
    // A segment leaves at most the bound (plus the one raw segment the merge waits for) after it ends.
    EXPECT_LE(bounded.emitted_after[k] - bounded.segments[k].frames.back(), 2 * o.max_lookahead + 2);
  }
  EXPECT_GT(before_end, 0);
  // Every frame once, in order, whatever was forced.
  std::vector<int> frames;
  for (const auto& seg : bounded.segments) frames.insert(frames.end(), seg.frames.begin(), seg.frames.end());
  ASSERT_EQ(frames.size(), s.frames.size());
  for (std::size_t t = 0; t < frames.size(); ++t) EXPECT_EQ(frames[t], s.frames[t].frame);
}

TEST(OnlineSegmentation, RefusesFramesOutOfOrderAndBadOptions) {
  OnlineSegmenter seg{OnlineOptions{}};
  raw::SkeletonFrame f;
  f.frame = 5;
  seg.push(f);
  EXPECT_THROW(seg.push(f), std::invalid_argument);   // repeated
  f.frame = 3;
  EXPECT_THROW(seg.push(f), std::invalid_argument);   // earlier
  f.frame = 6;
  EXPECT_NO_THROW(seg.push(f));                        // the stream goes on
  seg.finish();
  f.frame = 7;
  EXPECT_THROW(seg.push(f), std::invalid_argument);   // after the end
  OnlineOptions bad;
  bad.graph_options.method = 3;
  EXPECT_THROW(OnlineSegmenter{bad}, std::invalid_argument);
  bad = {};
  bad.graph = false;
  bad.uniform_size = 0;
  EXPECT_THROW(OnlineSegmenter{bad}, std::invalid_argument);
  EXPECT_EQ(segmentation_name(OnlineOptions{}), "m1_k500");
}
