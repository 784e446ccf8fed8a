// Tabletop segmentation and the detectors on ray-cast frames of the simulator (its true boxes are
// the reference), the model file, overlap(), and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <random>

#include "afford_perception/detector.hpp"
#include "afford_perception/tabletop.hpp"
#include "afford_raw/parse_error.hpp"
#include "afford_raw/text_fields.hpp"
#include "afford_simulator/rendering.hpp"

using namespace afford;
using namespace afford::perception;
namespace fs = std::filesystem;

namespace {

simulator::SimulatedVideo video_of(int subject_index, int activity, std::uint64_t seed) {
  simulator::VideoOptions o;
  o.activity = activity;
  o.variant = subject_index;
  o.style = simulator::default_styles()[subject_index];
  o.seed = seed;
  return simulator::simulate_video(o);
}

std::vector<LabelledBox> true_boxes(const simulator::SimulatedVideo& v, const simulator::RenderedFrame& f,
                                    int min_pixels = 150, double max_occlusion = 0.5) {
  std::vector<LabelledBox> out;
  for (std::size_t k = 0; k < f.truth.size(); ++k) {
    const auto& t = f.truth[k];
    if (t.visible_pixels < min_pixels || t.hand_occlusion() > max_occlusion) continue;
    out.push_back({v.activity_label.object_types[k], {t.box[0], t.box[1], t.box[2], t.box[3]}});
  }
  return out;
}

// A detector trained on subjects 3, 4, 5 (default_styles()[1..3]) of every activity, every
// `step`-th frame.
DetectorModel trained_on_345(int step) {
  DetectorTrainer trainer;
  for (int s = 1; s <= 3; ++s)
    for (int a = 0; a < 10; ++a) {
      const auto v = video_of(s, a, 100 + a);
      std::mt19937_64 rng(a);
      for (std::size_t i = 0; i < v.scenes.size(); i += step) {
        const auto f = simulator::render_scene(v, static_cast<int>(i), 1.4e-6, rng);
        trainer.add_frame(f.rgbd, v.global_transform, &v.skeleton.frames[i], true_boxes(v, f));
      }
    }
  return trainer.train();
}

// A quick model (one video of subject 3, three frames) for the tests that are not about accuracy.
const DetectorModel& small_model() {
  static const DetectorModel model = [] {
    DetectorTrainer trainer;
    const auto v = video_of(1, simulator::activity_by_name("making_cereal"), 5);
    std::mt19937_64 rng(2);
    for (int i : {0, 40, 80}) {
      const auto f = simulator::render_scene(v, i, 1.4e-6, rng);
      trainer.add_frame(f.rgbd, v.global_transform, &v.skeleton.frames[i], true_boxes(v, f));
    }
    return trainer.train();
  }();
  return model;
}

}  // namespace

TEST(Overlap, HandComputedCases) {
  const ImageBox a{0, 0, 9, 9};  // inclusive: 10 x 10 = 100 pixels
  EXPECT_DOUBLE_EQ(a.area(), 100);
  EXPECT_DOUBLE_EQ(overlap(a, a), 1);
  EXPECT_DOUBLE_EQ(overlap(a, {5, 0, 14, 9}), 50.0 / 150.0);     // half shifted: 50 / (100 + 100 - 50)
  EXPECT_DOUBLE_EQ(overlap(a, {0, 0, 4, 4}), 25.0 / 100.0);      // inside: 25 / 100
  EXPECT_DOUBLE_EQ(overlap(a, {10, 10, 20, 20}), 0);             // touching corners, no shared pixel
  EXPECT_DOUBLE_EQ(overlap(a, {9, 9, 18, 18}), 1.0 / 199.0);     // one shared pixel
  EXPECT_DOUBLE_EQ(overlap(a, {5, 5, 4, 4}), 0);                 // empty box
  EXPECT_DOUBLE_EQ(ImageBox({3, 3, 2, 8}).area(), 0);
}

TEST(Tabletop, FindsEachObjectOfARenderedFrame) {
  int found = 0, objects = 0;
  for (int a : {simulator::activity_by_name("making_cereal"), simulator::activity_by_name("stacking_objects"),
                simulator::activity_by_name("microwaving_food")}) {
    const auto v = video_of(0, a, 7);
    std::mt19937_64 rng(3);
    const auto f = simulator::render_scene(v, 0, 1.4e-6, rng);
    const auto r = segment_tabletop(f.rgbd, v.global_transform, &v.skeleton.frames[0]);
    ASSERT_TRUE(r.problem.empty()) << r.problem;
    for (const auto& t : f.truth) {
      if (t.visible_pixels < 150) continue;
      ++objects;
      const ImageBox truth{t.box[0], t.box[1], t.box[2], t.box[3]};
      double best = 0;
      const Detection* match = nullptr;
      for (const auto& d : r.objects)
        if (overlap(d.image_box, truth) > best) { best = overlap(d.image_box, truth); match = &d; }
      if (best >= 0.5) {
        ++found;
        EXPECT_EQ(match->num_points, static_cast<int>(match->indices.size()));
        EXPECT_GT(match->centroid.z(), simulator::kTableTop);
        EXPECT_LE(match->world_box.min.z(), match->centroid.z());
      }
    }
  }
  // Every object standing alone at the start is its own cluster (stacked objects in
  // stacking_objects start as one stack: they count as one visible truth box each, so allow
  // the stack to be one cluster).
  EXPECT_GE(found, objects - 2) << found << " of " << objects;
  EXPECT_GE(found, 6);
}

// The smooth join (TabletopOptions::smooth_join): the range-scaled reach only where the surface
// runs on smoothly. Against the plain join (that reach everywhere) on the first frames of
// unstacking_objects (4 subject styles x video seeds 7, 8, 9 x noise seeds 1, 2, 3), where
// objects stand close behind one another: more true boxes (>= 150 visible pixels) have a cluster
// of their own (IoU >= 0.5), and a microwave top seen at a grazing angle stays one cluster
// either way (FindsEachObjectOfARenderedFrame, with the smooth join).
TEST(Tabletop, TheSmoothJoinSeparatesObjectsThePlainJoinMerges) {
  int found[2] = {0, 0}, objects = 0;
  for (int subject = 0; subject < 4; ++subject)
    for (std::uint64_t seed : {7u, 8u, 9u}) {
      const auto v = video_of(subject, simulator::activity_by_name("unstacking_objects"), seed);
      for (std::uint64_t noise : {1u, 2u, 3u}) {
        std::mt19937_64 rng(noise);
        const auto f = simulator::render_scene(v, 0, 1.4e-6, rng);
        for (bool smooth : {false, true}) {
          TabletopOptions o;
          o.smooth_join = smooth;
          const auto r = segment_tabletop(f.rgbd, v.global_transform, &v.skeleton.frames[0], o);
          for (const auto& t : f.truth) {
            if (t.visible_pixels < 150) continue;
            objects += smooth;
            const ImageBox truth{t.box[0], t.box[1], t.box[2], t.box[3]};
            double best = 0;
            for (const auto& d : r.objects) best = std::max(best, overlap(d.image_box, truth));
            found[smooth] += best >= 0.5;
          }
        }
      }
    }
  EXPECT_GT(found[1], found[0]) << "smooth " << found[1] << ", plain " << found[0] << " of " << objects;
}

TEST(Tabletop, BadInputGivesAReasonNotACrash) {
  const auto v = video_of(0, 0, 7);
  std::mt19937_64 rng(3);
  auto f = simulator::render_scene(v, 0, 0, rng).rgbd;
  raw::RgbdFrame empty = f;
  std::fill(empty.depth.begin(), empty.depth.end(), 0);
  EXPECT_EQ(segment_tabletop(empty, v.global_transform).problem, "no depth readings");
  // Only the wall, 3 m away: no table.
  raw::RgbdFrame wall = f;
  std::fill(wall.depth.begin(), wall.depth.end(), 3000);
  const auto r = segment_tabletop(wall, v.global_transform);
  EXPECT_EQ(r.problem, "no table plane");
  EXPECT_TRUE(r.objects.empty());
  raw::RgbdFrame wrong = f;
  wrong.depth.resize(100);
  EXPECT_THROW(segment_tabletop(wrong, v.global_transform), std::invalid_argument);
}

TEST(Detector, FindsObjectsOfAHeldOutSubjectWithTheRightClass) {
  const DetectorModel model = trained_on_345(30);
  // Subject 1 (default_styles()[0]), not trained on: the first frame of every activity, the whole
  // table searched (the skeleton only removes the person), so every visible object is a target.
  DetectorOptions whole;
  whole.near_hands_only = false;
  int targets = 0, right = 0;
  for (int a = 0; a < 10; ++a) {
    const auto v = video_of(0, a, 500 + a);
    std::mt19937_64 rng(a);
    const auto f = simulator::render_scene(v, 0, 1.4e-6, rng);
    const auto truth = true_boxes(v, f);
    const auto r = detect(model, f.rgbd, v.global_transform, &v.skeleton.frames[0], whole);
    EXPECT_TRUE(r.whole_table);
    for (const auto& t : truth) {
      ++targets;
      for (const auto& d : r.detections)
        if (d.object_type == t.object_type && overlap(d.image_box, t.box) >= 0.4) { ++right; break; }
    }
  }
  const double rate = double(right) / targets;
  std::printf("held-out subject 1: %d of %d objects detected with the right class at IoU >= 0.4 (%.1f %%)\n", right,
              targets, 100 * rate);
  // The floor: most objects (> 60 %); chance with ten classes would be about 10 %.
  EXPECT_GT(rate, 0.6);
}

TEST(Detector, NearTheHandsOnlyAndWithoutASkeleton) {
  const DetectorModel& model = small_model();
  const auto v = video_of(0, simulator::activity_by_name("making_cereal"), 42);
  std::mt19937_64 rng(1);
  const int fi = static_cast<int>(v.scenes.size() / 3);
  const auto f = simulator::render_scene(v, fi, 1.4e-6, rng);
  const auto near = detect(model, f.rgbd, v.global_transform, &v.skeleton.frames[fi]);
  const auto all = detect(model, f.rgbd, v.global_transform, nullptr);
  EXPECT_FALSE(near.whole_table);
  EXPECT_TRUE(all.whole_table);  // the skeleton is missing: the whole table volume
  EXPECT_LE(near.detections.size(), all.detections.size());
  // A skeleton whose hands are not tracked counts as missing.
  raw::SkeletonFrame lost = v.skeleton.frames[fi];
  for (auto& j : lost.joints) j.position_confidence = 0;
  EXPECT_TRUE(detect(model, f.rgbd, v.global_transform, &lost).whole_table);
  for (const auto& d : all.detections) {
    EXPECT_FALSE(d.object_type.empty());
    EXPECT_GE(d.score, DetectorOptions{}.min_score);
    EXPECT_EQ(d.num_points, static_cast<int>(d.indices.size()));
  }
}

TEST(Detector, BadFramesGiveNoDetectionsAndAReason) {
  const DetectorModel& model = small_model();
  const auto v = video_of(0, 0, 9);
  std::mt19937_64 rng(1);
  auto f = simulator::render_scene(v, 0, 0, rng).rgbd;
  std::fill(f.depth.begin(), f.depth.end(), 0);
  auto r = detect(model, f, v.global_transform, &v.skeleton.frames[0]);
  EXPECT_TRUE(r.detections.empty());
  EXPECT_EQ(r.problem, "no depth readings");
  std::fill(f.depth.begin(), f.depth.end(), 3000);
  r = detect(model, f, v.global_transform, &v.skeleton.frames[0]);
  EXPECT_EQ(r.problem, "no table plane");
  EXPECT_THROW(detect(DetectorModel{}, f, v.global_transform, nullptr), std::invalid_argument);
}

TEST(Detector, ModelFileRoundTripsAndCorruptFilesAreNamed) {
  const DetectorModel& model = small_model();
  const fs::path file = fs::temp_directory_path() / ("afford_detector_" + std::to_string(std::random_device{}()) + ".txt");
  model.save(file);
  const DetectorModel back = DetectorModel::load(file);
  EXPECT_EQ(back.classes(), model.classes());
  // The same scores on a frame.
  const auto v = video_of(0, 0, 77);
  std::mt19937_64 rng(1);
  const auto f = simulator::render_scene(v, 0, 0, rng).rgbd;
  const auto a = detect(model, f, v.global_transform, nullptr), b = detect(back, f, v.global_transform, nullptr);
  ASSERT_EQ(a.detections.size(), b.detections.size());
  for (std::size_t i = 0; i < a.detections.size(); ++i) {
    EXPECT_EQ(a.detections[i].object_type, b.detections[i].object_type);
    EXPECT_DOUBLE_EQ(a.detections[i].score, b.detections[i].score);
  }
  const std::string text = raw::read_text_file(file);
  auto expect_error = [&](const std::string& corrupt, const std::string& what) {
    raw::write_text_file(file, corrupt);
    try {
      DetectorModel::load(file);
      ADD_FAILURE() << "no error for " << what;
    } catch (const raw::ParseError& e) {
      EXPECT_NE(std::string(e.what()).find(file.filename().string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  expect_error("afford_detector 2\n" + text.substr(text.find('\n') + 1), "version 2");
  expect_error("something else\n", "afford_detector");
  expect_error(text.substr(0, text.size() / 2), "");                  // truncated
  std::string bad = text;
  bad.replace(bad.find("mean ") + 5, 1, "x");
  expect_error(bad, "mean");
  fs::remove(file);
  EXPECT_THROW(DetectorModel::load(file), raw::ParseError);             // missing
}
