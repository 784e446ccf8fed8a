// `afford featurize`: recordings + segmentation -> binary features folder (afford_features).
#include <iostream>
#include <memory>

#include "afford_dataset/error.hpp"
#include "afford_features/pipeline.hpp"
#include "afford_perception/perceive_recording.hpp"
#include "afford_raw/object_centroids.hpp"
#include "afford_raw/parse_error.hpp"
#include "verb_registry.hpp"

namespace featurize_verb {

using namespace afford;

struct Args {
  std::string recordings, segmentation, out, fit = "train", stumps;
  int test_subject = 0, node = 630;
  bool text = false, flt_min_bug = false, no_rounding = false, quiet = false, perceive = false, recorded_hands = false,
       body_units = false;
};

void run(const Args& a) {
  features::FeaturizeOptions o;
  if (a.fit == "train") o.fit = features::StumpFit::TrainingSubjects;
  else if (a.fit == "all") o.fit = features::StumpFit::AllVideos;
  else if (a.fit == "given") o.fit = features::StumpFit::Given;
  else throw cli::ExitError{2, "--fit must be train, all or given"};
  if (o.fit == features::StumpFit::Given && a.stumps.empty()) throw cli::ExitError{2, "--fit given needs --stumps DIR"};
  if (!a.stumps.empty()) o.fit = features::StumpFit::Given;
  o.stumps = a.stumps;
  o.test_subject = a.test_subject;
  if (a.node != 630 && a.node != 1030) throw cli::ExitError{2, "--node must be 630 (released) or 1030 (paper)"};
  o.features.body_pose_quaternions = a.node == 1030;
  o.features.flt_min_max_bug = a.flt_min_bug;
  o.features.round_to_6_digits = !a.no_rounding;
  o.features.canonical_hand = !a.recorded_hands;
  o.features.canonical_body = a.body_units;
  o.text_format = a.text;
  try {
    if (a.perceive) {
      // Perception first, for the recordings whose object centroids are not there yet.
      for (const auto& e : raw::find_recordings(a.recordings)) {
        bool have = true;
        for (std::size_t k = 0; k < e.label.object_types.size(); ++k)
          have = have && std::filesystem::exists(raw::centroids_path(e.folder, e.label.id, static_cast<int>(k) + 1));
        if (have) continue;
        const auto p = perception::perceive_recording(e);
        if (!a.quiet)
          std::cerr << "  perception of " << e.label.id << ": " << p.frames << " RGB-D frames, " << p.occluded
                    << " occluded object-frames, " << p.tables_missed << " frames without a table\n";
      }
    }
    const auto r = features::featurize(a.recordings, a.segmentation, a.out, o, [&](const std::string& id) {
      if (!a.quiet) std::cerr << "  features of " << id << "\n";
    });
    for (const auto& n : r.notes) std::cerr << "  note: " << n << "\n";
    std::cout << "featurized " << r.videos << " videos, " << r.segments << " segments; wrote";
    for (const auto& f : r.written) std::cout << " " << f.string();
    std::cout << "\n";
    if (o.features.canonical_hand) {
      std::cout << "segments seen in the mirror (the left hand leading), per subject:";
      for (const auto& [subject, m] : r.mirrored) std::cout << " " << subject << ": " << m.first << "/" << m.second;
      std::cout << "\n";
    }
  } catch (const raw::ParseError& e) {
    throw cli::ExitError{1, e.what()};
  } catch (const dataset::Error& e) {
    throw cli::ExitError{1, e.what()};
  } catch (const std::invalid_argument& e) {
    throw cli::ExitError{1, e.what()};
  }
}

void add_featurize(CLI::App& root) {
  auto a = std::make_shared<Args>();
  auto* cmd = root.add_subcommand("featurize", "Compute the six binned feature maps of segmented recordings into CAD120.mat");
  cmd->footer(
      "Compute the paper's six feature maps (Table 1) for every segment of SEGMENTATION (a folder\n"
      "written by `afford segment`) on the RECORDINGS, bin them into 10-level thermometer codes and\n"
      "write CAD120.mat in the released layout (plus, with --text, the authors' text format).\n"
      "Bin thresholds: --fit train (default) fits them on the training subjects of each\n"
      "leave-one-subject-out fold and writes OUT/fold<k>/ (CAD120.mat + binStumps*.txt) per fold,\n"
      "or only OUT/ for --test-subject; evaluate fold k on OUT/fold<k>. --fit all is the original's\n"
      "choice (fitted on every video, test data included: leakage); --stumps DIR applies saved ones.\n"
      "Each folder also gets hand_frame.txt (canonical_hand: yes, or no with --recorded-hands) and\n"
      "body_units.txt (canonical_body: no, or yes with --body-units): the model `afford train` makes\n"
      "of it records both, and `afford label` and the Features component refuse features of the other\n"
      "hand frame or units.");
  cmd->add_option("RECORDINGS", a->recordings, "recordings folder")->required();
  cmd->add_option("SEGMENTATION", a->segmentation, "segmentation folder (Segmentation_sampled.txt, Segmentation_labeling.txt)")->required();
  cmd->add_option("--out,-o", a->out, "features folder")->required();
  cmd->add_option("--fit", a->fit, "bin thresholds: train, all or given")->capture_default_str();
  cmd->add_option("--stumps", a->stumps, "folder with binStumps*.txt to apply");
  cmd->add_option("--test-subject", a->test_subject, "fit on the other subjects and write one folder");
  cmd->add_option("--node", a->node, "sub-activity node bits: 630 (released) or 1030 (paper's 103 raw)")->capture_default_str();
  cmd->add_flag("--text", a->text, "also write the authors' per-segment text format to <folder>/text");
  cmd->add_flag("--flt-min-bug", a->flt_min_bug, "edge max starts at FLT_MIN, as in the original code");
  cmd->add_flag("--no-rounding", a->no_rounding, "skip the 6-significant-digit rounding of the raw files");
  cmd->add_flag("--recorded-hands", a->recorded_hands,
                "features of the frames as recorded, as the authors' code (default: each segment in a "
                "canonical frame where the right hand leads, so a left-handed person is mirrored)");
  cmd->add_flag("--body-units", a->body_units,
                "positions on the body in units of the person's upper-body size and motion in units of their "
                "hand pace, so a taller or slower person is rescaled (default: mm and frames as recorded, as "
                "the authors' code)");
  cmd->add_flag("--perceive", a->perceive,
                "first run perception (PCL) on the RGB-D frames of recordings without object centroid files");
  cmd->add_flag("--quiet,-q", a->quiet, "no progress lines");
  cmd->callback([a] { run(*a); });
}

AFFORD_REGISTER_VERB("featurize", add_featurize);

}  // namespace featurize_verb
