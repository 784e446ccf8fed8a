// `afford train-detector`: train the object detectors (afford_perception/detector.hpp) on
// simulated recordings of chosen subjects, and optionally score them on held-out subjects.
#include <cstdio>
#include <iostream>
#include <memory>

#include "afford_perception/detector_recordings.hpp"
#include "afford_raw/parse_error.hpp"
#include "verb_registry.hpp"

namespace train_detector_verb {

using namespace afford;

struct Args {
  std::string recordings, out;
  std::vector<int> subjects{3, 4, 5}, evaluate;
  int every = 10;
  double iou = 0.4;
  bool near_hands = false, quiet = false;
};

void print_scores(const perception::DetectionScores& s, double iou, bool near_hands) {
  std::printf("held-out frames: %d (%s), IoU >= %.2f; %.1f ms per frame (tabletop + detection, one core)\n", s.frames,
              near_hands ? "objects near the hands" : "whole table", iou, s.frames ? 1000 * s.seconds / s.frames : 0.0);
  std::printf("%-12s %6s %6s %6s %9s %7s\n", "class", "tp", "fp", "missed", "precision", "recall");
  perception::ClassCounts all;
  auto line = [](const std::string& name, const perception::ClassCounts& c) {
    const double p = c.true_positives + c.false_positives ? double(c.true_positives) / (c.true_positives + c.false_positives) : 0;
    const double r = c.true_positives + c.missed ? double(c.true_positives) / (c.true_positives + c.missed) : 0;
    std::printf("%-12s %6d %6d %6d %8.1f%% %6.1f%%\n", name.c_str(), c.true_positives, c.false_positives, c.missed,
                100 * p, 100 * r);
  };
  for (std::size_t c = 0; c < s.classes.size(); ++c) {
    line(s.classes[c], s.counts[c]);
    all.true_positives += s.counts[c].true_positives;
    all.false_positives += s.counts[c].false_positives;
    all.missed += s.counts[c].missed;
  }
  line("all", all);
}

void run(const Args& a) {
  if (a.every < 1) throw cli::ExitError{2, "--every must be >= 1"};
  if (a.iou <= 0 || a.iou > 1) throw cli::ExitError{2, "--iou must be in (0, 1]"};
  auto progress = [&](const std::string& m) {
    if (!a.quiet) std::cerr << "  " << m << "\n";
  };
  try {
    perception::RecordingFrames train;
    train.subjects = a.subjects;
    train.every = a.every;
    const auto model = perception::train_detector(a.recordings, train, {}, {}, progress);
    model.save(a.out);
    std::cout << "trained detectors for " << model.classes().size() << " classes on subjects";
    for (int s : a.subjects) std::cout << " " << s;
    std::cout << "; wrote " << a.out << "\n";
    if (a.evaluate.empty()) return;
    perception::RecordingFrames test;
    test.subjects = a.evaluate;
    test.every = a.every;
    print_scores(perception::evaluate_detector(model, a.recordings, test, a.iou, a.near_hands, {}, progress), a.iou,
                 a.near_hands);
  } catch (const raw::ParseError& e) {
    throw cli::ExitError{1, e.what()};
  } catch (const std::invalid_argument& e) {
    throw cli::ExitError{1, e.what()};
  }
}

void add_train_detector(CLI::App& root) {
  auto a = std::make_shared<Args>();
  auto* cmd = root.add_subcommand("train-detector", "Train the object detectors (HoG + colour SVMs, VFH kNN) on simulated recordings");
  cmd->footer(
      "Train the paper's object detectors on the RGB-D frames of recordings under RECORDINGS (every\n"
      "folder with an activityLabel.txt) of the chosen subjects: one-vs-all linear SVMs on HoG and\n"
      "colour histograms of each object's box, and a kNN set of its VFH. The boxes are the\n"
      "simulator's true boxes (objects/<id>_obj<k>_truth.txt) where present, else <id>_obj<k>.txt.\n"
      "The recordings need RGB-D frames: afford simulate OUT --rgbd png --rgbd-frames 150. (The\n"
      "paper trained on the RGB-D object dataset of Lai et al. 2011, which is not available here.)\n"
      "--evaluate 1 then scores the detectors on subject 1: precision and recall per class at\n"
      "--iou, and the time per frame.");
  cmd->add_option("RECORDINGS", a->recordings, "recordings folder")->required();
  cmd->add_option("--out,-o", a->out, "model file to write")->required();
  cmd->add_option("--subjects", a->subjects, "train on these subjects")->delimiter(',')->capture_default_str();
  cmd->add_option("--every", a->every, "use every N-th RGB-D frame of a video")->capture_default_str();
  cmd->add_option("--evaluate", a->evaluate, "then score on these (held-out) subjects")->delimiter(',');
  cmd->add_option("--iou", a->iou, "overlap a detection needs with the true box")->capture_default_str();
  cmd->add_flag("--near-hands", a->near_hands, "evaluate as the pipeline runs: only objects near a hand are searched");
  cmd->add_flag("--quiet,-q", a->quiet, "no progress lines");
  cmd->callback([a] { run(*a); });
}

AFFORD_REGISTER_VERB("train-detector", add_train_detector);

}  // namespace train_detector_verb
