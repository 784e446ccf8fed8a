// `afford dataset info PATH`: what a features folder holds (videos, segments, objects per video,
// label histograms), the first thing to run on a new data folder; `afford dataset labels PATH`
// does the same for the dataset's label files. Thin front end of afford_dataset.
#include <iomanip>
#include <iostream>
#include <memory>

#include "afford_dataset/dataset.hpp"
#include "verb_registry.hpp"

namespace dataset_verb {

namespace fs = std::filesystem;
using namespace afford;

void info(const std::string& path) {
  if (!fs::exists(path))
    throw cli::ExitError{2, "no such file or folder: " + path +
                                " (give a features folder holding CAD120.mat, e.g. "
                                "../shared/cad120/features/groundtruth, a .mat file, or a text-format list)"};
  std::cerr << "reading " << path << " ..." << std::endl;
  dataset::Dataset ds;
  try {
    ds = dataset::read_features(path);
  } catch (const dataset::Error& e) {
    throw cli::ExitError{1, e.what()};
  }
  dataset::print_summary(ds, dataset::summarize(ds), std::cout);
}

void labels(const std::string& path) {
  if (!fs::exists(path))
    throw cli::ExitError{2, "no such file or folder: " + path +
                                " (give the annotations folder, e.g. ../shared/cad120/annotations, or one activity folder)"};
  dataset::LabelSet set;
  try {
    set = dataset::read_label_files(path);
  } catch (const dataset::Error& e) {
    throw cli::ExitError{1, e.what()};
  }
  std::vector<int> sub(dataset::kNumSubActivities, 0), aff(dataset::kNumAffordances, 0);
  int unlabeled = 0;
  for (const auto& v : set.videos)
    for (const auto& s : v.segments) {
      ++sub[s.sub_activity];
      for (int a : s.affordances) a >= 0 ? ++aff[a] : ++unlabeled;
    }
  std::cout << "labels     " << path << "\n"
            << "videos     " << set.videos.size() << "\n"
            << "segments   " << set.num_segments() << "\n"
            << "quirks     " << set.gap_count << " gaps, " << set.overlap_count << " overlaps between segments (kept), "
            << set.eatable_count << " 'eatable' object-segments (read as unlabelled)\n\nsub-activities\n";
  for (int i = 0; i < dataset::kNumSubActivities; ++i)
    std::cout << "  " << std::left << std::setw(14) << dataset::kSubActivityNames[i] << std::right << std::setw(6) << sub[i] << "\n";
  std::cout << "\naffordances\n";
  for (int i = 0; i < dataset::kNumAffordances; ++i)
    std::cout << "  " << std::left << std::setw(14) << dataset::kAffordanceNames[i] << std::right << std::setw(6) << aff[i] << "\n";
  if (unlabeled) std::cout << "  " << std::left << std::setw(14) << "(unlabelled)" << std::right << std::setw(6) << unlabeled << "\n";
  if (!set.notes.empty()) {
    std::cout << "\nnotes (" << set.notes.size() << ")\n";
    for (const auto& n : set.notes) std::cout << "  " << n << "\n";
  }
}

void add_dataset(CLI::App& root) {
  auto* cmd = root.add_subcommand("dataset", "Inspect CAD-120 data: features folders and label files");
  cmd->require_subcommand(1);
  auto path = std::make_shared<std::string>();
  auto* i = cmd->add_subcommand(
      "info",
      "Print what a features folder holds: videos, segments (min/mean/max per video), objects per\n"
      "video, subjects, and histograms of sub-activity, affordance and high-level labels, with\n"
      "everything the reader noticed (e.g. a video in no subject). PATH is a folder with\n"
      "CAD120.mat (../shared/cad120/features/groundtruth), a .mat file, or a text-format list.");
  i->add_option("PATH", *path, "features folder, CAD120.mat, or text-format list / folder")->required();
  i->callback([path] { info(*path); });
  auto lpath = std::make_shared<std::string>();
  auto* l = cmd->add_subcommand(
      "labels",
      "Read the dataset's label files (labeling.txt, activityLabel.txt) of a folder tree such as\n"
      "../shared/cad120/annotations and print counts, label histograms and the quirks handled.");
  l->add_option("PATH", *lpath, "annotations folder or one activity folder")->required();
  l->callback([lpath] { labels(*lpath); });
}

AFFORD_REGISTER_VERB("dataset", add_dataset);

}  // namespace dataset_verb
