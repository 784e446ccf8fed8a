// Tracking, the detection-track graph, the Perceiver and its output files, on frames ray-cast by
// afford_simulator (whose true boxes we know) and on hand-built detections.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <random>

#include "afford_perception/detector.hpp"
#include "afford_perception/object_cloud.hpp"
#include "afford_perception/object_tracker.hpp"
#include "afford_perception/perceive_video.hpp"
#include "afford_perception/perceiver.hpp"
#include "afford_perception/tabletop.hpp"
#include "afford_perception/track_graph.hpp"
#include "afford_perception/tracking_eval.hpp"
#include "afford_raw/camera.hpp"
#include "afford_simulator/rendering.hpp"
#include "afford_simulator/simulator.hpp"

using namespace afford;
using namespace afford::perception;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir(const std::string& tag) {
  return fs::temp_directory_path() / ("afford_" + tag + "_" + std::to_string(std::random_device{}()));
}

ImageBox box_of(const std::array<double, 4>& b) { return {b[0], b[1], b[2], b[3]}; }

// A simulated video cut to `n` frames, rendered as PNG pairs and read back: the window in which
// object `object` moves farthest (`moving`), or the video's first frames, objects on the table.
struct Clip {
  simulator::SimulatedVideo video;  // cut to the clip's frames
  std::vector<raw::RgbdFrame> frames;
  int object = 0;
};

// The clip's object and first frame, chosen from the whole video.
using ClipStart = std::function<std::pair<int, int>(const simulator::SimulatedVideo&, int n)>;

// The object and window with the largest displacement of the true centre (or the first frames).
ClipStart farthest_move(bool moving) {
  return [moving](const simulator::SimulatedVideo& v, int n) {
    int best_k = 0, best_first = 0;
    double best_d = -1;
    const int total = static_cast<int>(v.scenes.size());
    for (std::size_t k = 0; k < v.true_centres.size(); ++k)
      for (int f = 0; f + n <= (moving ? total : n); f += 5) {
        const double d = (v.true_centres[k][static_cast<std::size_t>(f + n - 1)] - v.true_centres[k][static_cast<std::size_t>(f)]).norm();
        if (d > best_d) { best_d = d; best_k = static_cast<int>(k); best_first = f; }
      }
    return std::make_pair(best_k, best_first);
  };
}

// The first object to move 50 mm from where it stood at the start, from `before` frames before it does.
ClipStart first_to_move(int before) {
  return [before](const simulator::SimulatedVideo& v, int n) {
    const int total = static_cast<int>(v.scenes.size());
    for (int f = 0; f < total; ++f)
      for (std::size_t k = 0; k < v.true_centres.size(); ++k)
        if ((v.true_centres[k][static_cast<std::size_t>(f)] - v.true_centres[k][0]).norm() > 50)
          return std::make_pair(static_cast<int>(k), std::clamp(f - before, 0, total - n));
    return std::make_pair(0, 0);
  };
}

Clip make_clip(const std::string& activity, int n, const ClipStart& start) {
  simulator::VideoOptions o;
  o.activity = simulator::activity_by_name(activity);
  o.style = simulator::default_styles()[0];
  o.seed = 5;
  simulator::SimulatedVideo v = simulator::simulate_video(o);
  const auto [best_k, best_first] = start(v, n);
  Clip c;
  c.object = best_k;
  auto cut = [&](auto& vec) { vec.erase(vec.begin(), vec.begin() + best_first); vec.resize(static_cast<std::size_t>(n)); };
  cut(v.scenes);
  cut(v.skeleton.frames);
  for (auto& t : v.objects) cut(t.frames);
  for (auto& t : v.true_centres) cut(t);
  for (auto& t : v.centroids) cut(t);
  o.rgbd = simulator::RgbdOutput::Png;
  const fs::path dir = temp_dir("track");
  simulator::write_video(v, o, dir);
  for (const auto& s : v.skeleton.frames) c.frames.push_back(raw::read_png_pair(dir / v.id, s.frame));
  fs::remove_all(dir);
  c.video = std::move(v);
  return c;
}

const Clip& carried_clip() {
  static const Clip clip = make_clip("picking_objects", 40, farthest_move(true));
  return clip;
}

const Clip& start_clip() {
  static const Clip clip = make_clip("picking_objects", 30, farthest_move(false));
  return clip;
}

}  // namespace

// ---------------------------------------------------------------- the particle-filter tracker

TEST(ObjectTracker, FollowsAMovingObjectAcrossRenderedFrames) {
  const Clip& c = carried_clip();
  const auto& truth = c.video.objects[static_cast<std::size_t>(c.object)].frames;
  const double moved = (c.video.true_centres[c.object].back() - c.video.true_centres[c.object].front()).norm();
  ASSERT_GT(moved, 100) << "the clip's object should move";
  const TablePlane table = find_table(c.frames[0], c.video.global_transform);
  ASSERT_TRUE(table.found);
  const ObjectCloud first = object_cloud(c.frames[0], c.video.global_transform, table, truth[0].box);
  ASSERT_FALSE(first.occluded());
  Detection d;
  d.frame = c.frames[0].frame;
  d.image_box = box_of(truth[0].box);
  d.indices = first.indices;
  for (const TrackerOptions& options : {TrackerOptions{}, TrackerOptions::fast()}) {
    ObjectTracker tracker(options, c.video.global_transform);
    ASSERT_TRUE(tracker.reset(c.frames[0], d));
    int good = 0, frames = 0;
    for (std::size_t i = 1; i < c.frames.size(); ++i) {
      const auto r = tracker.track(c.frames[i], table);
      ++frames;
      good += overlap(r.detection.image_box, box_of(truth[i].box)) >= 0.4;
    }
    EXPECT_GE(good, frames * 8 / 10) << "particles " << options.particles << ": " << good << " of " << frames;
  }
}

// A held object moves with the hand. On every 4th frame of the carried clip the object moves
// 4x as far between frames as it does at 30 Hz (as taking_medicine's box lifted to the mouth at
// 35 mm a frame), past the particles' 10 mm noise: given the step of the hand that carries it,
// the tracker keeps up; without it, it falls behind.
TEST(ObjectTracker, FollowsAFastHeldObjectWithTheHandsStep) {
  const Clip& c = carried_clip();
  const auto& truth = c.video.objects[static_cast<std::size_t>(c.object)].frames;
  const Eigen::Matrix4d& t = c.video.global_transform;
  const TablePlane table = find_table(c.frames[0], t);
  ASSERT_TRUE(table.found);
  const ObjectCloud first = object_cloud(c.frames[0], t, table, truth[0].box);
  ASSERT_FALSE(first.occluded());
  Detection d;
  d.frame = c.frames[0].frame;
  d.image_box = box_of(truth[0].box);
  d.indices = first.indices;
  // The hand nearest the object over the clip carries it.
  auto hand = [&](std::size_t i, int joint) { return raw::joint_to_world(t, c.video.skeleton.frames[i].joints[joint].position); };
  double near[2] = {0, 0};
  for (std::size_t i = 0; i < c.frames.size(); ++i)
    for (int h = 0; h < 2; ++h)
      near[h] += (hand(i, h ? raw::kRightHand : raw::kLeftHand) - c.video.true_centres[c.object][i]).norm();
  const int joint = near[1] < near[0] ? raw::kRightHand : raw::kLeftHand;
  auto followed = [&](bool with_hand) {
    ObjectTracker tracker(TrackerOptions::fast(), t);
    EXPECT_TRUE(tracker.reset(c.frames[0], d));
    int good = 0, frames = 0;
    for (std::size_t i = 4; i < c.frames.size(); i += 4) {
      const Eigen::Vector3d step = with_hand ? Eigen::Vector3d(hand(i, joint) - hand(i - 4, joint)) : Eigen::Vector3d::Zero();
      const auto r = tracker.track(c.frames[i], table, step);
      ++frames;
      good += overlap(r.detection.image_box, box_of(truth[i].box)) >= 0.4;
    }
    return static_cast<double>(good) / frames;
  };
  const double with = followed(true), without = followed(false);
  EXPECT_GE(with, 0.8) << "without the hand's step: " << without;
  EXPECT_GT(with, without);
}

TEST(ObjectTracker, RefusesAnObjectWithoutPoints) {
  const Clip& c = carried_clip();
  ObjectTracker tracker(TrackerOptions{}, c.video.global_transform);
  Detection d;
  d.indices = {1, 2, 3};
  EXPECT_FALSE(tracker.reset(c.frames[0], d));
  EXPECT_FALSE(tracker.initialised());
  TablePlane none;
  EXPECT_EQ(tracker.track(c.frames[1], none).lost, LostReason::Occluded);
}

// ---------------------------------------------------------------- the detection-track graph

namespace {
ColourHistogram colour(int bin, int other = -1) {
  ColourHistogram h;
  h.bins[static_cast<std::size_t>(bin)] = 90;
  if (other >= 0) h.bins[static_cast<std::size_t>(other)] = 10;
  h.count = 100;
  return h;
}
Sighting at(double x, int bin, double score) { return {{x, 100, x + 50, 150}, colour(bin), score}; }
}  // namespace

TEST(TrackGraph, ClassifiesMergedIsolatedAndIgnoredDetections) {
  const std::vector<Sighting> tracks = {at(100, 1, 0), at(300, 2, 0)};
  const std::vector<Sighting> dets = {
      at(105, 1, 0.9),  // on track 0, same colour: merged
      at(500, 3, 0.9),  // far from both, strong: isolated
      at(295, 5, 0.9),  // on track 1 but another colour: ignored
      at(520, 3, 0.2),  // far but weak: ignored
  };
  const auto k = classify_detections(dets, tracks, GraphOptions{});
  ASSERT_EQ(k.size(), 4u);
  EXPECT_EQ(k[0].kind, DetectionKind::Merged);
  EXPECT_EQ(k[0].track, 0);
  EXPECT_EQ(k[1].kind, DetectionKind::Isolated);
  EXPECT_EQ(k[2].kind, DetectionKind::Ignored);
  EXPECT_EQ(k[3].kind, DetectionKind::Ignored);
  // A track merges with one detection only: the most similar.
  const auto two = classify_detections({at(102, 1, 0.9), at(108, 1, 0.9)}, {at(100, 1, 0)}, GraphOptions{});
  EXPECT_EQ(std::count_if(two.begin(), two.end(), [](const Classified& c) { return c.kind == DetectionKind::Merged; }), 1);
}

TEST(TrackGraph, TrackScoreIsThePapersSum) {
  const Sighting a = at(0, 1, 0), tracked = at(0, 1, 0), b = at(0, 1, 0.5);
  EXPECT_NEAR(track_score(a, tracked, b, 2.0), 1 + 1 + 2 * 0.5, 1e-9);
  EXPECT_LT(track_score(a, tracked, at(0, 7, 0.5), 1.0), track_score(a, tracked, b, 1.0));
}

TEST(TrackGraph, BestPathTakesTheHeavierEdgesAndItsTracks) {
  TrackGraph g;
  auto node = [&](int frame, double x) {
    GraphNode n;
    n.frame = frame;
    n.detection.image_box = {x, 0, x + 10, 10};
    return n;
  };
  auto step = [](double x) { TrackStep s; s.detection.image_box = {x, 0, x + 10, 10}; return s; };
  GraphNode start = node(1, 0);
  start.forward = {step(1), step(2), step(3)};  // frames 2, 3, 4
  const int a = g.add_node(start);
  GraphNode carry = node(3, 2);
  carry.forward = {step(3)};
  const int c = g.add_node(carry);
  GraphNode isolated = node(3, 50);
  isolated.backward = {step(40)};  // frame 2
  isolated.forward = {step(51)};
  const int i = g.add_node(isolated);
  g.add_edge({a, c, 1.0, false});
  g.add_edge({a, i, 2.5, true});
  const auto path = g.best_path(a);
  ASSERT_EQ(path.size(), 1u);
  EXPECT_EQ(g.edge(path[0]).to, i);
  TrackStep s;
  ASSERT_TRUE(g.box_at(path, a, 2, s));
  EXPECT_EQ(s.detection.image_box.x1, 40);  // the isolated node's backward track
  ASSERT_TRUE(g.box_at(path, a, 3, s));
  EXPECT_EQ(s.detection.image_box.x1, 50);  // the node itself
  ASSERT_TRUE(g.box_at(path, a, 4, s));
  EXPECT_EQ(s.detection.image_box.x1, 51);  // its forward track past the path's end
  EXPECT_FALSE(g.box_at(path, a, 5, s));
  // Edges must go forward in time.
  EXPECT_THROW(g.add_edge({i, a, 1, false}), std::invalid_argument);
}

// ---------------------------------------------------------------- the Perceiver

namespace {
// The Perceiver tests run the fast tracker (the default one is tested above) to keep the suite short.
PerceiverOptions fast(PerceiverOptions o) {
  o.tracker = TrackerOptions::fast();
  return o;
}

std::vector<FrameObjects> run(const Clip& c, PerceiverOptions o, int skip_skeleton_every = 0) {
  Perceiver p(fast(o), nullptr, c.video.global_transform);
  std::vector<FrameObjects> out;
  for (std::size_t i = 0; i < c.frames.size(); ++i) {
    const bool skip = skip_skeleton_every && i % static_cast<std::size_t>(skip_skeleton_every) == 0;
    for (auto& f : p.push(c.frames[i], skip ? nullptr : &c.video.skeleton.frames[i])) {
      EXPECT_LE(c.frames[i].frame - f.frame, p.delay_frames());
      out.push_back(std::move(f));
    }
  }
  for (auto& f : p.finish()) out.push_back(std::move(f));
  return out;
}

// The share of object-frames whose perceived box (the track matching the object) overlaps the
// simulator's box by >= 40 %.
double on_the_objects(const Clip& c, const std::vector<FrameObjects>& frames) {
  int tracks = 0;
  for (const auto& f : frames) tracks = std::max(tracks, static_cast<int>(f.objects.size()));
  const auto perceived = object_tracks(frames, tracks);
  const auto& truth = c.video.objects;
  const auto match = match_tracks(perceived, truth);
  OverlapCounts all;
  for (std::size_t k = 0; k < truth.size(); ++k)
    all += match[k] < 0 ? overlap_counts({}, truth[k]) : overlap_counts(perceived[static_cast<std::size_t>(match[k])], truth[k]);
  return all.frames ? static_cast<double>(all.at40) / all.frames : 0;
}
}  // namespace

// A delay covering the video decides nothing before the video ends (the offline method: one
// decision on the whole graph); a short delay gives the same frames, each once, in order, no
// later than the delay.
TEST(Perceiver, ADelayCoveringTheVideoIsTheOfflineMethod) {
  const Clip& c = start_clip();
  PerceiverOptions offline;
  offline.max_delay_frames = static_cast<int>(c.frames.size());
  Perceiver p(fast(offline), nullptr, c.video.global_transform);
  EXPECT_EQ(p.delay_frames(), static_cast<int>(c.frames.size()));
  for (std::size_t i = 0; i < c.frames.size(); ++i) EXPECT_TRUE(p.push(c.frames[i], &c.video.skeleton.frames[i]).empty()) << i;
  const auto a = p.finish();
  ASSERT_EQ(a.size(), c.frames.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].frame, c.frames[i].frame);
  // A short delay still gives every frame once, in order, and tracks the moving object.
  PerceiverOptions short_delay = offline;
  short_delay.max_delay_frames = 10;
  const auto s = run(c, short_delay);
  ASSERT_EQ(s.size(), c.frames.size());
  for (std::size_t i = 0; i < s.size(); ++i) EXPECT_EQ(s[i].frame, c.frames[i].frame);
  EXPECT_GE(on_the_objects(c, s), 0.7);
  EXPECT_GE(on_the_objects(c, a), 0.7);
}

// The particle filters draw from generators seeded by TrackerOptions::seed (PCL's own draw from
// function-static generators seeded by std::random_device): the same seed gives the same boxes,
// run after run; another seed gives other particles (the boxes differ somewhere).
TEST(Perceiver, TheSameSeedGivesTheSameTracks) {
  const Clip& c = carried_clip();
  auto boxes = [&](std::uint64_t seed) {
    PerceiverOptions o;
    o.tracker = TrackerOptions::fast();
    o.tracker.seed = seed;
    Perceiver p(o, nullptr, c.video.global_transform);
    std::vector<double> out;
    auto take = [&](const std::vector<FrameObjects>& frames) {
      for (const auto& f : frames)
        for (const auto& obj : f.objects) {
          const ImageBox& b = obj.detection.image_box;
          out.insert(out.end(), {b.x1, b.y1, b.x2, b.y2, obj.detection.centroid.x(), obj.detection.centroid.z()});
        }
    };
    for (std::size_t i = 0; i < c.frames.size(); ++i) take(p.push(c.frames[i], &c.video.skeleton.frames[i]));
    take(p.finish());
    return out;
  };
  const auto a = boxes(7), b = boxes(7), other = boxes(8);
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  EXPECT_NE(a, other);
}

TEST(Perceiver, AblationsRunAndTrackingBeatsNothing) {
  const Clip& c = start_clip();
  PerceiverOptions tabletop;
  tabletop.use_tracking = false;
  tabletop.use_detection = false;
  PerceiverOptions tracking;
  tracking.use_detection = false;
  const auto t = run(c, tabletop), k = run(c, tracking);
  ASSERT_EQ(t.size(), c.frames.size());
  ASSERT_EQ(k.size(), c.frames.size());
  EXPECT_EQ(Perceiver(tabletop, nullptr, c.video.global_transform).delay_frames(), 0);
  EXPECT_GE(on_the_objects(c, k), 0.7);
  EXPECT_GE(on_the_objects(c, t), 0.5);
  // The skeleton missing on detection frames only skips those detections.
  PerceiverOptions combined;
  const auto m = run(c, combined, 10);
  ASSERT_EQ(m.size(), c.frames.size());
}

TEST(Perceiver, BadFramesMarkTracksLostAndTheyRecover) {
  const Clip& c = start_clip();
  for (bool tracking : {true, false}) {
    PerceiverOptions o;
    o.use_tracking = tracking;
    o.max_delay_frames = 0;
    o.detection_interval = 3;
    Perceiver p(fast(o), nullptr, c.video.global_transform);
    std::vector<FrameObjects> out;
    auto push = [&](const raw::RgbdFrame& f, const raw::SkeletonFrame* s) {
      for (auto& x : p.push(f, s)) out.push_back(std::move(x));
    };
    push(c.frames[0], &c.video.skeleton.frames[0]);
    push(c.frames[1], &c.video.skeleton.frames[1]);
    raw::RgbdFrame empty;  // no pixels at all
    empty.frame = c.frames[2].frame;
    push(empty, nullptr);
    raw::RgbdFrame invalid = c.frames[3];  // every depth reading invalid
    std::fill(invalid.depth.begin(), invalid.depth.end(), 0);
    push(invalid, &c.video.skeleton.frames[3]);
    raw::RgbdFrame no_table = c.frames[4];  // only the far wall: no table, no objects
    for (auto& d : no_table.depth) d = d ? 3900 : 0;
    push(no_table, nullptr);
    for (std::size_t i = 5; i < 10; ++i) push(c.frames[i], &c.video.skeleton.frames[i]);
    for (auto& x : p.finish()) out.push_back(std::move(x));
    ASSERT_EQ(out.size(), 10u);
    ASSERT_FALSE(out[0].objects.empty());
    const std::size_t n = out[0].objects.size();
    for (const auto& f : out) ASSERT_EQ(f.objects.size(), n) << f.frame;
    for (const auto& obj : out[2].objects) EXPECT_EQ(obj.lost, LostReason::NoDepth) << tracking;
    for (const auto& obj : out[3].objects) EXPECT_EQ(obj.lost, LostReason::NoDepth) << tracking;
    for (const auto& obj : out[4].objects) EXPECT_NE(obj.lost, LostReason::None) << tracking;
    if (!tracking) {
      for (const auto& obj : out[4].objects) EXPECT_EQ(obj.lost, LostReason::NoTable);
    }
    // Seen again once the frames are good: most objects recovered, boxes on the object.
    int seen = 0;
    for (const auto& obj : out[9].objects) seen += obj.lost == LostReason::None;
    EXPECT_GE(seen, static_cast<int>(n) - 1) << tracking;
  }
}

// The tracks are the recording's objects, with and without the trained detectors: one track per
// object of microwaving_food's first frames (a microwave, whose top the camera sees at a grazing
// angle, and one object beside it; the person reaching over the table), each on its object. A
// tabletop step that keeps the person's arms, or cuts the microwave's top into bands, makes more
// tracks than objects (15 for these 2 before the fix), and Features then drops every frame.
TEST(Perceiver, OneTrackPerObjectWithAndWithoutTheDetectors) {
  static const Clip c = make_clip("microwaving_food", 30, farthest_move(false));
  // A quick detector (three frames of another subject's video): the Perceiver's detection path
  // with a model, not its accuracy (test_detector.cpp has that).
  DetectorTrainer trainer;
  {
    simulator::VideoOptions o;
    o.activity = simulator::activity_by_name("microwaving_food");
    o.style = simulator::default_styles()[1];
    o.seed = 11;
    const auto v = simulator::simulate_video(o);
    std::mt19937_64 rng(2);
    for (int i : {0, 60, 120}) {
      const auto f = simulator::render_scene(v, i, 1.4e-6, rng);
      std::vector<LabelledBox> boxes;
      for (std::size_t k = 0; k < f.truth.size(); ++k)
        if (f.truth[k].visible_pixels >= 150)
          boxes.push_back({v.activity_label.object_types[k], box_of(f.truth[k].box)});
      trainer.add_frame(f.rgbd, v.global_transform, &v.skeleton.frames[static_cast<std::size_t>(i)], boxes);
    }
  }
  const auto model = std::make_shared<const DetectorModel>(trainer.train());
  for (const auto& detector : {std::shared_ptr<const DetectorModel>(), model}) {
    Perceiver p(fast(PerceiverOptions{}), detector, c.video.global_transform);
    std::vector<FrameObjects> out;
    for (std::size_t i = 0; i < c.frames.size(); ++i)
      for (auto& f : p.push(c.frames[i], &c.video.skeleton.frames[i])) out.push_back(std::move(f));
    for (auto& f : p.finish()) out.push_back(std::move(f));
    ASSERT_EQ(out.size(), c.frames.size());
    for (const auto& f : out) ASSERT_EQ(f.objects.size(), c.video.objects.size()) << "frame " << f.frame << (detector ? ", detectors" : "");
    EXPECT_GE(on_the_objects(c, out), 0.7) << (detector ? "detectors" : "no detectors");
  }
}

// ---------------------------------------------------------------- objects found after the first frame

namespace {
// The share of object k's frames from clip index `from` on whose true box the track matching it
// (matched as perception-eval does, on those frames) overlaps by >= 40 %.
double followed_from(const Clip& c, const std::vector<FrameObjects>& frames, std::size_t k, int from) {
  int tracks = 0;
  for (const auto& f : frames) tracks = std::max(tracks, static_cast<int>(f.objects.size()));
  const auto perceived = object_tracks(frames, tracks);
  std::vector<raw::ObjectTrack> truth = c.video.objects;
  for (auto& t : truth) t.frames.erase(t.frames.begin(), t.frames.begin() + from);
  const auto match = match_tracks(perceived, truth);
  const OverlapCounts n = match[k] < 0 ? overlap_counts({}, truth[k]) : overlap_counts(perceived[static_cast<std::size_t>(match[k])], truth[k]);
  return n.frames ? static_cast<double>(n.at40) / n.frames : 0;
}

PerceiverOptions without_new_objects(PerceiverOptions o) {
  o.track_new_objects = false;
  return o;
}

std::vector<Detection> clusters(const Clip& c, std::size_t i) {
  return segment_tabletop(c.frames[i], c.video.global_transform, &c.video.skeleton.frames[i], TabletopOptions{}).objects;
}

// Whether object k has a tabletop cluster (IoU >= 0.5) in the clip's frame i.
bool own_cluster(const Clip& c, std::size_t k, std::size_t i) {
  for (const auto& d : clusters(c, i))
    if (overlap(d.image_box, box_of(c.video.objects[k].frames[i].box)) >= 0.5) return true;
  return false;
}

// Whether the cluster nearest object k in frame i is another object's too (IoU >= 0.3): a stack.
bool shares_a_cluster(const Clip& c, std::size_t k, std::size_t i) {
  const auto found = clusters(c, i);
  const ImageBox mine = box_of(c.video.objects[k].frames[i].box);
  const auto best = std::max_element(found.begin(), found.end(), [&](const Detection& a, const Detection& b) {
    return overlap(a.image_box, mine) < overlap(b.image_box, mine);
  });
  if (best == found.end() || overlap(best->image_box, mine) < 0.3) return false;
  for (std::size_t j = 0; j < c.video.objects.size(); ++j)
    if (j != k && overlap(best->image_box, box_of(c.video.objects[j].frames[i].box)) >= 0.3) return true;
  return false;
}
}  // namespace

// unstacking_objects starts with its objects stacked: one tabletop cluster on the first frame, so
// one track. The first object taken off the stack is a cluster no track explains once it is
// away: it gets a track of its own, followed from then on, and the stack keeps its own.
TEST(Perceiver, AStackThatComesApartGetsATrackForThePartTakenOff) {
  constexpr int before = 10;
  static const Clip c = make_clip("unstacking_objects", 70, first_to_move(before));
  const auto k = static_cast<std::size_t>(c.object);
  ASSERT_LT(clusters(c, 0).size(), c.video.objects.size());
  ASSERT_TRUE(shares_a_cluster(c, k, 0)) << "the object should start in the stack";
  // From when it is off the stack (150 mm from where it stood) on.
  int apart = 0;
  while (apart + 1 < static_cast<int>(c.frames.size()) &&
         (c.video.true_centres[k][static_cast<std::size_t>(apart)] - c.video.true_centres[k][0]).norm() < 150) ++apart;
  ASSERT_LT(apart, 45) << "the clip should show the object away from the stack";
  PerceiverOptions online, offline;
  offline.max_delay_frames = static_cast<int>(c.frames.size());
  const double with = followed_from(c, run(c, online), k, apart);
  const double with_offline = followed_from(c, run(c, offline), k, apart);
  const double without = followed_from(c, run(c, without_new_objects(online)), k, apart);
  std::printf("taken off the stack from frame %d: with new objects %.2f (offline %.2f), without %.2f\n", apart, with, with_offline, without);
  EXPECT_GE(with, 0.6) << "without: " << without;
  EXPECT_GE(with_offline, 0.6);
  EXPECT_GT(with, without + 0.2);
}

// An object hidden (no depth, no colour) for the clip's first 15 frames appears on the table: it
// gets a track that covers it from then on, tracked back to the frames before the detection frames
// that found it; before it appears no box is claimed for it.
TEST(Perceiver, AnObjectAppearingMidClipGetsATrackCoveringIt) {
  constexpr int appears = 15;
  static const Clip base = make_clip("making_cereal", 50, farthest_move(false));
  Clip c = base;
  // The largest object (its true box on the first frame) is the one that appears.
  std::size_t k = 0;
  for (std::size_t j = 0; j < c.video.objects.size(); ++j)
    if (box_of(c.video.objects[j].frames[0].box).area() > box_of(c.video.objects[k].frames[0].box).area()) k = j;
  for (int i = 0; i < appears; ++i) {
    raw::RgbdFrame& f = c.frames[static_cast<std::size_t>(i)];
    const auto& b = c.video.objects[k].frames[static_cast<std::size_t>(i)].box;
    for (int v = std::max(0, int(b[1])); v <= std::min(f.height - 1, int(b[3])); ++v)
      for (int u = std::max(0, int(b[0])); u <= std::min(f.width - 1, int(b[2])); ++u) {
        const std::size_t p = static_cast<std::size_t>(raw::pixel_index(u, v));
        f.depth[p] = 0;
        f.rgb[3 * p] = f.rgb[3 * p + 1] = f.rgb[3 * p + 2] = 0;
      }
  }
  ASSERT_FALSE(own_cluster(c, k, 0));
  ASSERT_TRUE(own_cluster(c, k, appears));
  const auto with = run(c, PerceiverOptions{});
  const double covered = followed_from(c, with, k, appears);
  const double without = followed_from(c, run(c, without_new_objects(PerceiverOptions{})), k, appears);
  EXPECT_GE(covered, 0.7) << "without: " << without;
  EXPECT_LT(without, 0.1);
  // The new track is the one on the object; before it appears it claims no box there.
  int tracks = 0;
  for (const auto& f : with) tracks = std::max(tracks, static_cast<int>(f.objects.size()));
  EXPECT_EQ(tracks, static_cast<int>(c.video.objects.size())) << "one track per object";
  const auto perceived = object_tracks(with, tracks);
  const auto match = match_tracks(perceived, c.video.objects);
  ASSERT_GE(match[k], 0);
  int claimed = 0;
  for (int i = 0; i < appears; ++i)
    claimed += overlap(box_of(perceived[static_cast<std::size_t>(match[k])].frames[static_cast<std::size_t>(i)].box),
                       box_of(c.video.objects[k].frames[static_cast<std::size_t>(i)].box)) >= 0.4;
  EXPECT_LE(claimed, 2) << "frames before it appears with a box on it";
}

TEST(Perceiver, RejectsFramesOutOfOrderOrOfTheWrongSize) {
  const Clip& c = start_clip();
  Perceiver p(PerceiverOptions{}, nullptr, c.video.global_transform);
  p.push(c.frames[1], nullptr);
  EXPECT_THROW(p.push(c.frames[0], nullptr), std::invalid_argument);
  raw::RgbdFrame odd = c.frames[2];
  odd.depth.resize(10);
  EXPECT_THROW(p.push(odd, nullptr), std::invalid_argument);
  PerceiverOptions bad;
  bad.detection_interval = 0;
  EXPECT_THROW(Perceiver(bad, nullptr, Eigen::Matrix4d::Identity()), std::invalid_argument);
}

// ---------------------------------------------------------------- output files and evaluation

TEST(PerceivedFiles, RoundTripThroughTheAnnotationReaders) {
  PerceivedVideo v;
  v.id = "0123456789";
  v.tracks = 2;
  for (int f = 1; f <= 3; ++f) {
    FrameObjects fo;
    fo.frame = f;
    for (int k = 1; k <= 2; ++k) {
      TrackedObject o;
      o.track_id = k;
      o.detection.image_box = {10.0 * k + f, 20, 40.0 * k + f, 60};
      o.detection.centroid = {100.0 * k, 1500, 800.0 + f};
      o.detection.num_points = f == 2 && k == 2 ? 0 : 50;
      o.lost = f == 2 && k == 2 ? LostReason::Occluded : LostReason::None;
      fo.objects.push_back(o);
    }
    v.frames.push_back(fo);
  }
  const fs::path dir = temp_dir("perceived");
  write_perceived(v, dir, {1, 0, -1});  // object 1 is track 2, object 3 was not found
  const auto t1 = raw::read_object_track(raw::object_track_path(dir, v.id, 1));
  ASSERT_EQ(t1.frames.size(), 3u);
  EXPECT_EQ(t1.frames[0].object_id, 1);
  EXPECT_EQ(t1.frames[0].box[0], 21);
  EXPECT_EQ(t1.frames[1].transform[2], 1);  // the box centre moved one pixel right
  const auto c1 = raw::read_centroids(raw::centroids_path(dir, v.id, 1));
  ASSERT_EQ(c1.size(), 3u);
  EXPECT_TRUE(c1[1].occluded());
  EXPECT_EQ(c1[1].centroid, Eigen::Vector3d::Zero());
  EXPECT_NEAR(c1[2].centroid.z(), 803, 1e-9);
  const auto c3 = raw::read_centroids(raw::centroids_path(dir, v.id, 3));
  ASSERT_EQ(c3.size(), 3u);
  EXPECT_TRUE(c3[0].occluded());
  EXPECT_EQ(raw::read_object_track(raw::object_track_path(dir, v.id, 3)).frames.size(), 3u);
  fs::remove_all(dir);
}

TEST(TrackingEval, CountsOverlapThresholdsAndMatchesTracks) {
  raw::ObjectTrack truth, good, off;
  for (int f = 1; f <= 4; ++f) {
    truth.frames.push_back({f, 1, {0, 0, 99, 99}, {}});
    good.frames.push_back({f, 1, {0, 0, 99, 99}, {}});
    // IoU (x2 + 1) / 100 against the 100x100 truth: 0.5, 0.3, 0.15, then a box elsewhere
    const double x2[4] = {49, 29, 14, 0};
    off.frames.push_back({f, 1, {0, 0, x2[f - 1], 99}, {}});
  }
  off.frames[3].box = {200, 200, 250, 250};
  const auto a = overlap_counts(good, truth);
  EXPECT_EQ(a.frames, 4);
  EXPECT_EQ(a.at40, 4);
  const auto b = overlap_counts(off, truth);
  EXPECT_EQ(b.at40, 1);
  EXPECT_EQ(b.at20, 2);
  EXPECT_EQ(b.at10, 3);
  const auto m = match_tracks({off, good}, {truth});
  EXPECT_EQ(m[0], 1);
}

TEST(TrackingEval, PrefersTheSimulatorsTrueBoxes) {
  const fs::path dir = temp_dir("reference");
  fs::create_directories(dir / "objects");
  raw::write_object_track({}, raw::object_track_path(dir, "0000000001", 1));
  EXPECT_EQ(reference_track_path(dir, "0000000001", 1), raw::object_track_path(dir, "0000000001", 1));
  raw::write_object_track({}, dir / "objects" / "0000000001_obj1_truth.txt");
  EXPECT_EQ(reference_track_path(dir, "0000000001", 1), dir / "objects" / "0000000001_obj1_truth.txt");
  fs::remove_all(dir);
}

// Each miss at 40 % gets one reason: hidden, no track, on another object, too big, too small, off.
TEST(TrackingEval, ClassifiesWhyFramesMiss) {
  raw::ObjectTrack truth, tracked, neighbour;
  const std::array<double, 4> boxes[7] = {
      {0, 0, 99, 99},      // met (not a miss)
      {0, 0, 99, 99},      // the truth is hidden (0,0,0,0 below)
      {0, 0, 99, 99},      // the track has no box this frame (frame left out below)
      {300, 0, 399, 99},   // on the neighbour
      {-50, -50, 149, 149},  // too big: holds the whole true box, IoU 0.25
      {10, 10, 49, 49},    // too small: inside it, IoU 0.16
      {80, 80, 179, 179}};  // off to a side
  for (int f = 1; f <= 7; ++f) {
    raw::ObjectFrame t{f, 1, {0, 0, 99, 99}, {10000, 10000, 0, 0, 0, 0}};
    if (f == 2) t.box = {0, 0, 0, 0};
    if (f == 6) t.transform = {1000, 10000, 0, 0, 0, 0};  // 90 % hidden by the person
    truth.frames.push_back(t);
    neighbour.frames.push_back({f, 2, {300, 0, 399, 99}, {}});
    if (f != 3) tracked.frames.push_back({f, 1, boxes[f - 1], {}});
  }
  const MissCounts m = classify_misses(&tracked, truth, {&neighbour}, {5, 6});
  EXPECT_EQ(m.not_visible, 1);
  EXPECT_EQ(m.no_track, 1);
  EXPECT_EQ(m.wrong_object, 1);
  EXPECT_EQ(m.too_big, 1);
  EXPECT_EQ(m.too_small, 1);
  EXPECT_EQ(m.off, 1);
  EXPECT_EQ(m.total(), 6);
  EXPECT_EQ(m.occluded, 1);
  EXPECT_EQ(m.lost, 2);
  const MissCounts none = classify_misses(nullptr, truth, {}, {});
  EXPECT_EQ(none.not_visible, 1);
  EXPECT_EQ(none.no_track, 6);
}
