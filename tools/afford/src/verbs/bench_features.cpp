// `afford bench features`: frames per second of temporal segmentation + features (+ binning) on
// a simulated 1,000-frame video with 4 objects, one core, against the paper's 16.0 fps end to end
// and 74.9 fps for inference (and the >= 1,000 fps goal of a real-time 30 Hz pipeline with room
// for many streams).
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <random>

#include "afford_features/binning.hpp"
#include "afford_features/raw_features.hpp"
#include "afford_raw/global_transform.hpp"
#include "afford_simulator/simulator.hpp"
#include "afford_segmentation/merge_and_sample.hpp"
#include "verb_registry.hpp"
#include "verbs/bench.hpp"

namespace bench_features_verb {

using namespace afford;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Args {
  int frames = 1000, repeats = 20;
  double k = 500;
  std::uint64_t seed = 1;
};

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// A simulated stacking video with 4 objects, slowed down until it has at least `frames` frames,
// then cut to exactly `frames`.
simulator::SimulatedVideo make_video(const Args& a) {
  simulator::VideoOptions o;
  o.activity = simulator::activity_by_name("stacking_objects");
  o.variant = 1;  // 4 objects
  o.seed = a.seed;
  o.style = simulator::default_styles()[0];
  simulator::SimulatedVideo v;
  for (double speed = 1.0;; speed *= 0.8) {
    o.style.speed = speed;
    v = simulator::simulate_video(o);
    if (static_cast<int>(v.skeleton.frames.size()) >= a.frames) break;
  }
  v.skeleton.frames.resize(a.frames);
  for (auto& t : v.objects) t.frames.resize(a.frames);
  for (auto& c : v.centroids) c.resize(a.frames);
  for (auto& l : v.labels) l.end_frame = std::min(l.end_frame, a.frames);
  v.labels.erase(std::remove_if(v.labels.begin(), v.labels.end(), [&](const auto& l) { return l.start_frame > a.frames; }),
                 v.labels.end());
  return v;
}

void run(const Args& a) {
  if (a.frames < 50 || a.repeats < 1) throw cli::ExitError{2, "--frames must be >= 50 and --repeats >= 1"};
  std::cerr << "afford bench features: simulating a " << a.frames << "-frame video with 4 objects\n";
  const auto v = make_video(a);
  features::Recording rec;
  rec.id = v.id;
  rec.skeleton = v.skeleton;
  rec.objects = v.objects;
  rec.centroids = v.centroids;
  rec.transform = v.global_transform;

  segmentation::GraphOptions g;
  g.method = 1;
  g.k = a.k;
  features::FeatureOptions fo;
  // Thresholds fitted once beforehand (as a trained model carries them).
  const auto fit_segments = segmentation::merge_and_sample(segmentation::graph_segmentation(rec.skeleton, g), v.labels);
  std::vector<std::vector<int>> fit_sampled;
  for (const auto& s : fit_segments) fit_sampled.push_back(s.sampled);
  const features::VideoRaw fit_raw = features::video_features(rec, fit_sampled, fo);
  const features::BinStumps stumps = features::fit_bin_stumps({&fit_raw});

  double t_seg = 0, t_feat = 0, t_bin = 0, t_read = 0;
  std::size_t bits = 0, segments = 0;
  // The parse cost of the raw text files, for the end-to-end figure.
  const fs::path dir = fs::temp_directory_path() / ("afford_bench_" + std::to_string(std::random_device{}()));
  fs::create_directories(dir);
  raw::write_skeleton(rec.skeleton, dir / "s.txt");
  for (std::size_t k = 0; k < rec.objects.size(); ++k) raw::write_object_track(rec.objects[k], dir / ("o" + std::to_string(k) + ".txt"));
  for (int r = 0; r < a.repeats; ++r) {
    auto t0 = Clock::now();
    auto sk = raw::read_skeleton(dir / "s.txt");
    for (std::size_t k = 0; k < rec.objects.size(); ++k) bits += raw::read_object_track(dir / ("o" + std::to_string(k) + ".txt")).frames.size();
    t_read += seconds_since(t0);
    bits += sk.frames.size();

    t0 = Clock::now();
    const auto segs = segmentation::merge_and_sample(segmentation::graph_segmentation(rec.skeleton, g), v.labels);
    t_seg += seconds_since(t0);
    std::vector<std::vector<int>> sampled;
    for (const auto& s : segs) sampled.push_back(s.sampled);

    t0 = Clock::now();
    const features::VideoRaw raw = features::video_features(rec, sampled, fo);
    t_feat += seconds_since(t0);

    t0 = Clock::now();
    for (const auto& s : raw.segments) {
      dataset::SparseBits b;
      for (const auto& o : s.object) features::encode(o, stumps.object, b);
      features::encode(s.skeleton, stumps.skeleton, b);
      for (const auto& row : s.object_object)
        for (const auto& e : row) if (!e.empty()) features::encode(e, stumps.object_object, b);
      for (const auto& e : s.object_skeleton) features::encode(e, stumps.object_skeleton, b);
      bits += b.size();
    }
    for (const auto& t : raw.temporal) {
      dataset::SparseBits b;
      for (const auto& o : t.object) features::encode(o, stumps.temporal_object, b);
      features::encode(t.skeleton, stumps.temporal_skeleton, b);
      bits += b.size();
    }
    t_bin += seconds_since(t0);
    segments += raw.segments.size();
  }
  fs::remove_all(dir);
  const double frames = static_cast<double>(a.frames) * a.repeats;
  const double compute = t_seg + t_feat + t_bin;
  auto fps = [&](double t) { return t > 0 ? frames / t : 0.0; };
  std::cout << std::fixed << std::setprecision(1)
            << "segmentation (graph m1, k=" << a.k << ") + features + binning, " << a.frames
            << " frames, 4 objects, one core, " << a.repeats << " runs, "
            << segments / a.repeats << " segments a run:\n"
            << "  segmentation        " << std::setw(12) << fps(t_seg) << " fps\n"
            << "  features            " << std::setw(12) << fps(t_feat) << " fps\n"
            << "  binning             " << std::setw(12) << fps(t_bin) << " fps\n"
            << "  all three           " << std::setw(12) << fps(compute) << " fps   (goal >= 1000: "
            << (fps(compute) >= 1000 ? "met" : "NOT met") << ")\n"
            << "  with parsing files  " << std::setw(12) << fps(compute + t_read) << " fps\n"
            << "ratios: " << std::setprecision(0) << fps(compute) / 16.0 << "x the paper's 16.0 fps end to end, "
            << fps(compute) / 74.9 << "x its 74.9 fps inference (their figures cover more stages: "
            << "tracking, point clouds and labeling)\n"
            << "(checksum " << bits << ")\n";
}

void add_bench_features(CLI::App& root) {
  auto a = std::make_shared<Args>();
  auto* cmd = cli::bench_command(root)->add_subcommand(
      "features", "Frames per second of segmentation + features on a simulated 1,000-frame video");
  cmd->footer(
      "Simulates a stacking video with 4 objects (cut to --frames), then times, single-threaded,\n"
      "the graph-based segmentation (method 1) with merging and sampling, the six raw feature maps\n"
      "and their thermometer binning (thresholds fitted beforehand), and separately the parsing of\n"
      "the skeleton and object files. Prints frames per second and the ratio to the paper's 16.0\n"
      "fps end to end and 74.9 fps inference.");
  cmd->add_option("--frames", a->frames, "video length")->capture_default_str();
  cmd->add_option("--repeats", a->repeats, "runs to time")->capture_default_str();
  cmd->add_option("--k", a->k, "graph segmentation k")->capture_default_str();
  cmd->add_option("--seed", a->seed, "simulation seed")->capture_default_str();
  cmd->callback([a] { run(*a); });
}

AFFORD_REGISTER_VERB("bench features", add_bench_features);

}  // namespace bench_features_verb
