// `afford simulate`: write simulated CAD-120 recordings (afford_simulator) for tests and demos.
#include <iostream>
#include <memory>
#include <sstream>

#include "afford_dataset/labels.hpp"
#include "afford_simulator/simulator.hpp"
#include "verb_registry.hpp"

namespace simulate_verb {

using namespace afford;

struct Args {
  std::string out;
  int per_pair = 1;
  std::uint64_t seed = 1;
  std::vector<std::string> activities;
  std::string rgbd = "none";
  int rgbd_frames = 5;
  double jitter = -1, dropout = -1;
  bool quiet = false;
};

void run(const Args& a) {
  simulator::DatasetOptions o;
  o.videos_per_pair = a.per_pair;
  o.seed = a.seed;
  for (const auto& name : a.activities) {
    const auto i = dataset::activity_index(name);
    if (!i) throw cli::ExitError{2, "--activities: unknown activity '" + name + "' (folder or short names, e.g. making_cereal or cereal)"};
    o.activities.push_back(*i);
  }
  if (a.rgbd == "none") o.rgbd = simulator::RgbdOutput::None;
  else if (a.rgbd == "text") o.rgbd = simulator::RgbdOutput::Text;
  else if (a.rgbd == "png") o.rgbd = simulator::RgbdOutput::Png;
  else throw cli::ExitError{2, "--rgbd must be none, text or png"};
  o.rgbd_max_frames = a.rgbd_frames;
  if (a.jitter >= 0) o.noise.joint_jitter_mm = a.jitter;
  if (a.dropout >= 0) o.noise.dropout_per_frame = a.dropout;
  if (a.per_pair < 1) throw cli::ExitError{2, "--videos-per-pair must be >= 1"};
  const int n = simulator::simulate_dataset(a.out, o, [&](const std::string& id, int done, int total) {
    if (!a.quiet) std::cerr << "  [" << done << "/" << total << "] " << id << "\n";
  });
  std::cout << "wrote " << n << " simulated videos to " << a.out << " (Subject<N>_annotations/<activity>/, folds/)\n";
}

void add_simulate(CLI::App& root) {
  auto a = std::make_shared<Args>();
  auto* cmd = root.add_subcommand("simulate", "Write simulated CAD-120 recordings (skeleton, objects, RGB-D, labels, folds)");
  cmd->footer(
      "Write simulated CAD-120 recordings: for each of 4 subject styles (subjects 1, 3, 4, 5:\n"
      "speed, handedness, height) and each high-level activity, a person at a table follows the\n"
      "activity's sub-activity script with its objects. Per video: <id>.txt skeleton (OpenNI mm,\n"
      "jitter, dropped joints), <id>_obj<k>.txt boxes and tracker transforms, the global transform,\n"
      "objects/<id>_obj<k>_centroids.txt (perception's output, hand occlusion), optional RGB-D\n"
      "frames, and activityLabel.txt / labeling.txt ground truth; plus folds/ (leave one subject\n"
      "out). Deterministic for a seed. 40 videos by default (10 activities x 4 subjects).");
  cmd->add_option("OUT", a->out, "output folder")->required();
  cmd->add_option("--videos-per-pair", a->per_pair, "videos per subject and activity")->capture_default_str();
  cmd->add_option("--seed", a->seed, "random seed")->capture_default_str();
  cmd->add_option("--activities", a->activities, "only these activities (default: all 10)")->delimiter(',');
  cmd->add_option("--rgbd", a->rgbd, "RGB-D frames: none, text (<id>_rgbd.txt) or png (<id>/RGB_<f>.png, Depth_<f>.png)")
      ->capture_default_str();
  cmd->add_option("--rgbd-frames", a->rgbd_frames, "RGB-D for the first N frames of each video (-1: all; ~5 MB a text frame)")
      ->capture_default_str();
  cmd->add_option("--jitter", a->jitter, "skeleton jitter in mm (default 6)");
  cmd->add_option("--dropout", a->dropout, "chance per frame that a limb joint starts a dropout (default 0.004)");
  cmd->add_flag("--quiet,-q", a->quiet, "no progress lines");
  cmd->callback([a] { run(*a); });
}

AFFORD_REGISTER_VERB("simulate", add_simulate);

}  // namespace simulate_verb
