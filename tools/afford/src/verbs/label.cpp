// `afford label`: label videos with a saved model: per segment the sub-activity and each object's
// affordance, per video the high-level activity; with the accuracy against the data's labels.
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>

#include "afford_dataset/dataset.hpp"
#include "afford_dataset/labels.hpp"
#include "afford_evaluation/data_location.hpp"
#include "afford_learning/model/model_file.hpp"
#include "afford_learning/model/model_folder.hpp"
#include "afford_learning/model/model_training.hpp"
#include "verb_registry.hpp"

namespace label_verb {

namespace fs = std::filesystem;
using namespace afford;

struct Args {
  std::string model, features = evaluation::default_features_folder().string(), engine = "exact";
  std::vector<std::string> videos;
  int jobs = 0;
};

std::string name_of(int label, bool affordance) {
  if (label < 0) return "-";
  return std::string(affordance ? dataset::kAffordanceNames[label] : dataset::kSubActivityNames[label]);
}

void run(const Args& a) {
  if (!fs::exists(a.features))
    throw cli::ExitError{2, "no CAD-120 features at " + a.features +
                                " (a folder with CAD120.mat, e.g. ../shared/cad120/features/groundtruth)"};
  const auto folder = learning::load_model_folder(a.model);
  const auto& model = folder.model;
  const auto data = dataset::read_features(a.features);
  learning::check_fits(model, data, folder.model_file.string());
  // Features of the other hand frame or body units have the same layout: only the records tell.
  learning::check_hand_frame(folder, learning::recorded_hand_frame_of(a.features), a.features);
  learning::check_body_units(folder, learning::recorded_body_units_of(a.features), a.features);
  std::vector<const dataset::Video*> videos;
  std::vector<std::string> ids = a.videos;
  // A single argument naming a file is a list of ids, one a line.
  if (ids.size() == 1 && fs::is_regular_file(ids[0])) {
    std::ifstream in(ids[0]);
    ids.clear();
    for (std::string id; in >> id;) ids.push_back(fs::path(id).stem().string());
  }
  if (ids.empty())
    for (const auto& v : data.videos) videos.push_back(&v);
  for (const auto& id : ids) {
    const auto* v = data.find(id);
    if (!v) throw cli::ExitError{2, "video " + id + " is not in " + data.source};
    videos.push_back(v);
  }
  const auto labels = learning::label_videos(model, videos, a.engine, a.jobs);
  long right = 0, total = 0;
  int activity_right = 0, activity_total = 0;
  for (std::size_t i = 0; i < videos.size(); ++i) {
    const auto& v = *videos[i];
    const int act = learning::classify_activity(model, v, labels[i]);
    std::cout << "video " << v.id << "  activity "
              << (act >= 0 ? std::string(dataset::kActivityNames[act]) : "-")
              << "  (true " << (v.activity >= 0 ? std::string(dataset::kActivityNames[v.activity]) : "?")
              << ")\n";
    if (act >= 0 && v.activity >= 0) {
      ++activity_total;
      activity_right += act == v.activity;
    }
    for (std::size_t s = 0; s < v.segments.size(); ++s) {
      std::cout << "  segment " << std::setw(2) << s + 1 << "  " << std::setw(9)
                << name_of(labels[i].sub_activity[s], false) << " |";
      for (int o = 0; o < v.num_objects; ++o) std::cout << " " << name_of(labels[i].affordance[s][o], true);
      std::cout << "\n";
      const auto& seg = v.segments[s];
      if (seg.sub_activity >= 0 && labels[i].sub_activity[s] >= 0) {
        ++total;
        right += labels[i].sub_activity[s] == seg.sub_activity;
      }
      for (int o = 0; o < v.num_objects; ++o)
        if (seg.affordances[o] >= 0 && labels[i].affordance[s][o] >= 0) {
          ++total;
          right += labels[i].affordance[s][o] == seg.affordances[o];
        }
    }
  }
  std::cerr << "labelled " << videos.size() << " videos with " << a.model << ": "
            << right << "/" << total << " node labels agree with the data";
  if (activity_total) std::cerr << ", " << activity_right << "/" << activity_total << " activities";
  std::cerr << "\n";
}

void add_label(CLI::App& root) {
  auto a = std::make_shared<Args>();
  auto* cmd = root.add_subcommand(
      "label",
      "Label CAD-120 videos with a model folder or file saved by `afford train` (or `afford evaluate`'s\n"
      "models/):\n"
      "prints per segment the sub-activity and each object's affordance, per video the\n"
      "high-level activity. Refuses a damaged folder (manifest, checksums) and a model whose feature\n"
      "layout does not fit the data.");
  cmd->add_option("MODEL", a->model, "model folder (with manifest.txt) or model file")->required();
  cmd->add_option("FEATURES_FOLDER", a->features, "folder with CAD120.mat")->capture_default_str();
  cmd->add_option("--video", a->videos, "video id (repeatable), or one file listing ids; default: all");
  cmd->add_option("--engine", a->engine, "MAP engine: exact, glpk")->capture_default_str();
  cmd->add_option("--jobs,-j", a->jobs, "threads (0 = all cores)")->capture_default_str();
  cmd->callback([a] { run(*a); });
}

AFFORD_REGISTER_VERB("label", add_label);

}  // namespace label_verb
