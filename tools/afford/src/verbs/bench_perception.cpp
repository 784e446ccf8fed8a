// `afford bench perception`: frames per second of the Perceiver (tabletop segmentation, tracking,
// detections and the detection-track graph) on 640x480 RGB-D frames of a simulated video with 4
// objects, one core, for each configuration beside the paper's particle-filter setting (the
// baseline of the ratios) and the goal of >= 60 fps (a 30 Hz camera with headroom).
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <random>

#include "afford_perception/perceiver.hpp"
#include "afford_raw/rgbd.hpp"
#include "afford_simulator/simulator.hpp"
#include "verb_registry.hpp"
#include "verbs/bench.hpp"

namespace bench_perception_verb {

using namespace afford;
namespace fs = std::filesystem;

struct Args {
  int frames = 60, repeats = 2;
  std::uint64_t seed = 1;
};

void run(const Args& a) {
  if (a.frames < 10 || a.repeats < 1) throw cli::ExitError{2, "--frames must be >= 10 and --repeats >= 1"};
  simulator::VideoOptions o;
  o.activity = simulator::activity_by_name("stacking_objects");
  o.variant = 1;  // 4 objects
  o.seed = a.seed;
  o.style = simulator::default_styles()[0];
  o.rgbd = simulator::RgbdOutput::Png;
  o.rgbd_max_frames = a.frames;
  std::cerr << "afford bench perception: rendering " << a.frames << " RGB-D frames of a video with 4 objects\n";
  auto v = simulator::simulate_video(o);
  const fs::path dir = fs::temp_directory_path() / ("afford_bench_perception_" + std::to_string(std::random_device{}()));
  simulator::write_video(v, o, dir);
  std::vector<raw::RgbdFrame> frames;
  for (int i = 0; i < a.frames && i < static_cast<int>(v.skeleton.frames.size()); ++i)
    frames.push_back(raw::read_png_pair(dir / v.id, v.skeleton.frames[static_cast<std::size_t>(i)].frame));
  fs::remove_all(dir);

  struct Config { const char* name; perception::PerceiverOptions o; };
  std::vector<Config> configs;
  auto add = [&](const char* name, bool tracking, bool detection, bool fast, bool new_objects = true) {
    perception::PerceiverOptions p;
    p.use_tracking = tracking;
    p.use_detection = detection;
    p.track_new_objects = new_objects;
    if (fast) p.tracker = perception::TrackerOptions::fast();
    configs.push_back({name, p});
  };
  add("combined, paper's tracker", true, true, false);  // the baseline
  add("combined, fast tracker", true, true, true);
  // As the perception component runs it: its objects are the first frame's.
  add("combined, fast, no new objects", true, true, true, false);
  add("tracking only, paper's tracker", true, false, false);
  add("tracking only, fast tracker", true, false, true);
  add("tabletop only", false, false, false);
  std::cout << std::fixed << std::setprecision(1) << "Perceiver on " << frames.size() << " frames 640x480, "
            << v.objects.size() << " objects, one core, " << a.repeats << " runs (tracker: "
            << configs[0].o.tracker.particles << "-" << configs[0].o.tracker.max_particles << " particles, "
            << configs[0].o.tracker.voxel_mm << " mm voxels; fast: " << configs[1].o.tracker.particles << "-"
            << configs[1].o.tracker.max_particles << ", " << configs[1].o.tracker.voxel_mm << " mm):\n";
  double base = 0;
  std::size_t checksum = 0;
  for (const Config& c : configs) {
    double seconds = 0;
    for (int r = 0; r < a.repeats; ++r) {
      perception::Perceiver p(c.o, nullptr, v.global_transform);
      const std::clock_t t0 = std::clock();  // CPU time: the run is single-threaded, and a shared machine's wall clock is not
      for (std::size_t i = 0; i < frames.size(); ++i)
        for (const auto& f : p.push(frames[i], &v.skeleton.frames[i])) checksum += f.objects.size();
      for (const auto& f : p.finish()) checksum += f.objects.size();
      seconds += static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
    }
    const double fps = static_cast<double>(frames.size()) * a.repeats / seconds;
    if (base == 0) base = fps;
    std::cout << "  " << std::left << std::setw(32) << c.name << std::right << std::setw(9) << fps << " fps  "
              << std::setw(6) << std::setprecision(2) << fps / base << "x baseline  " << std::setprecision(1)
              << (fps >= 60 ? "(goal >= 60 met)" : "(goal >= 60 NOT met)") << "\n";
  }
  std::cout << "paper: 16.0 fps for its whole pipeline (checksum " << checksum << ")\n";
}

void add_bench_perception(CLI::App& root) {
  auto a = std::make_shared<Args>();
  auto* cmd = cli::bench_command(root)->add_subcommand(
      "perception", "Frames per second of perception (tabletop, tracking, graph) on simulated 640x480 RGB-D");
  cmd->footer(
      "Renders --frames RGB-D frames of a simulated stacking video with 4 objects, then times the\n"
      "Perceiver (afford_perception) single-threaded on them in six configurations: combined and\n"
      "tracking-only with the paper-like particle filter (the baseline) and with the fast tracker,\n"
      "combined with the fast tracker and no objects after the first frame's (as the perception\n"
      "component runs), and tabletop segmentation alone, in process CPU time (one thread).\n"
      "Rendering and reading the frames are not timed.");
  cmd->add_option("--frames", a->frames, "frames to render and perceive")->capture_default_str();
  cmd->add_option("--repeats", a->repeats, "runs to time")->capture_default_str();
  cmd->add_option("--seed", a->seed, "simulation seed")->capture_default_str();
  cmd->callback([a] { run(*a); });
}

AFFORD_REGISTER_VERB("bench perception", add_bench_perception);

}  // namespace bench_perception_verb
