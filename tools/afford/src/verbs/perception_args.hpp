// Shared by the perception verbs (perceive, perception-eval, bench perception): the Perceiver's
// options on the command line.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "afford_perception/detector.hpp"
#include "afford_perception/perceiver.hpp"
#include "verb_registry.hpp"

namespace afford::cli {

struct PerceptionArgs {
  std::string mode = "combined";
  int interval = 10, delay = 30;
  bool fast = false;
  bool no_hand_motion = false;  // ablation: trackers not told the step of the hand holding the object
  bool no_new_objects = false;  // ablation: the objects are the first frame's tabletop clusters only
  bool plain_join = false;      // ablation: tabletop grid neighbours join by distance only (no smooth join)
  std::uint64_t seed = 1;  // the trackers' random draws: the same seed, the same tracks
  std::string detector;   // a file of `afford train-detector`; "" = tabletop clusters near the hands

  void add_to(CLI::App* cmd, bool with_mode = true) {
    if (with_mode)
      cmd->add_option("--mode", mode, "combined (detections + tracking), tracking (tracking only) or tabletop (no tracking)")
          ->capture_default_str();
    cmd->add_option("--interval", interval, "frames between detection frames")->capture_default_str();
    cmd->add_option("--delay", delay, "online: a frame is final this many frames later (>= --interval; a large value is the offline method)")
        ->capture_default_str();
    cmd->add_flag("--fast", fast, "the faster tracker (TrackerOptions::fast(): 20 particles, 30 mm voxels, every 4th pixel)");
    cmd->add_flag("--no-hand-motion", no_hand_motion,
                  "ablation: do not give a tracker the step of a hand at its object (PerceiverOptions::use_hand_motion)");
    cmd->add_flag("--no-new-objects", no_new_objects,
                  "ablation: no objects after the first frame's (PerceiverOptions::track_new_objects: clusters no "
                  "track explains, a stack's parts taken off it)");
    cmd->add_flag("--plain-join", plain_join,
                  "ablation: the tabletop segmentation's range-scaled join everywhere, not only where the surface runs on "
                  "smoothly (TabletopOptions::smooth_join)");
    cmd->add_option("--seed", seed, "seed of the particle filters' random draws (the same seed gives the same tracks)")
        ->capture_default_str();
    cmd->add_option("--detector", detector,
                    "detector file of afford train-detector, used on detection frames near the hands "
                    "(default: the tabletop clusters there, scored by colour likeness)");
  }

  // The detector file loaded, or null when none was given; exits with a message naming the file.
  std::shared_ptr<const perception::DetectorModel> load_detector() const {
    if (detector.empty()) return nullptr;
    try {
      return std::make_shared<const perception::DetectorModel>(perception::DetectorModel::load(detector));
    } catch (const std::exception& e) {
      throw ExitError{1, "--detector " + detector + ": " + e.what()};
    }
  }

  perception::PerceiverOptions options(const std::string& m) const {
    perception::PerceiverOptions o;
    if (interval < 1 || delay < 0) throw ExitError{2, "--interval must be >= 1 and --delay >= 0"};
    o.detection_interval = interval;
    o.max_delay_frames = delay;
    if (m == "tabletop") o.use_tracking = o.use_detection = false;
    else if (m == "tracking") o.use_detection = false;
    else if (m != "combined") throw ExitError{2, "--mode must be combined, tracking or tabletop"};
    if (fast) o.tracker = perception::TrackerOptions::fast();
    o.tracker.seed = seed;
    o.use_hand_motion = !no_hand_motion;
    o.track_new_objects = !no_new_objects;
    o.detection.tabletop.smooth_join = !plain_join;
    return o;
  }
  perception::PerceiverOptions options() const { return options(mode); }
};

}  // namespace afford::cli
