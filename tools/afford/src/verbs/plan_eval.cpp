// `afford plan-eval`: the paper's "Using Affordances" table (object movement and constrained
// movement, one observation and many) and the assistive task chosen per video, reproduced on
// CAD-120's test subjects with the fold models that `afford evaluate` saves.
#include <fstream>
#include <iostream>
#include <memory>

#include "afford_dataset/dataset.hpp"
#include "afford_evaluation/data_location.hpp"
#include "afford_files/atomic_write.hpp"
#include "afford_learning/model/model_file.hpp"
#include "afford_learning/model/model_folder.hpp"
#include "afford_planning/plan_evaluation.hpp"
#include "verb_registry.hpp"

namespace plan_eval_verb {

namespace fs = std::filesystem;
using namespace afford;

struct Args {
  std::string models, features = evaluation::default_features_folder().string();
  std::string annotations, folds, out, row = "full";
  double min_margin = planning::DecisionOptions{}.min_margin;
  int min_segments = planning::DecisionOptions{}.min_segments;
  int jobs = 0;
  bool online = false;
};

template <typename Write>
void write_file(const fs::path& path, Write write) {
  files::AtomicFile f(path);
  write(f.stream());
  try {
    f.commit();
  } catch (const files::FileWriteError& e) {
    throw cli::ExitError{1, e.what()};
  }
}

void run(const Args& a) {
  const fs::path features(a.features);
  const fs::path folds_dir =
      a.folds.empty() ? evaluation::default_folds_folder(features) : fs::path(a.folds);
  const fs::path annotations_dir =
      a.annotations.empty() ? folds_dir.parent_path() / "annotations" : fs::path(a.annotations);
  std::vector<fs::path> model_files;
  for (int k = 1; k <= 4; ++k) {
    model_files.push_back(fs::path(a.models) / (a.row + "_fold" + std::to_string(k) + ".model"));
    if (!fs::is_regular_file(model_files.back()))
      throw cli::ExitError{2, "no model " + model_files.back().string() +
                                  " (MODELS_FOLDER is the models/ folder of `afford evaluate`; "
                                  "--row picks the row)"};
  }
  if (a.min_segments < 0) throw cli::ExitError{2, "--min-segments must be >= 0"};
  if (const auto missing = evaluation::missing_data(features, folds_dir))
    throw cli::ExitError{2, *missing};
  if (!fs::is_directory(annotations_dir))
    throw cli::ExitError{2, "no CAD-120 annotations at " + annotations_dir.string() +
                                " (Subject*_annotations/<activity>/activityLabel.txt; --annotations)"};

  const auto data = dataset::read_features(features);
  const auto folds = dataset::read_folds(folds_dir, data);
  const auto labels = dataset::read_label_files(annotations_dir);
  std::vector<const dataset::Video*> fold_videos;
  for (const auto& id : folds.all_ids())
    if (const auto* v = data.find(id)) fold_videos.push_back(v);
  const auto slot_problems = planning::check_object_slots(fold_videos, labels);
  for (const auto& p : slot_problems) std::cerr << "  slot check: " << p << "\n";
  if (!slot_problems.empty())
    throw cli::ExitError{1, std::to_string(slot_problems.size()) +
                                " videos' feature slots do not match activityLabel.txt's objects"};
  std::cerr << "afford plan-eval: " << fold_videos.size()
            << " fold videos; feature slot k = object k of activityLabel.txt in all of them\n";

  std::vector<learning::MrfModel> models;
  for (const auto& f : model_files) {
    models.push_back(learning::load_model_folder(f).model);
    if (!models.back().activity)
      std::cerr << "  note: " << f.string() << " has no activity classifier: no task chosen\n";
  }
  std::vector<planning::ObservedVideo> observed;
  try {
    observed = planning::observe_test_subjects(data, folds, labels, models, a.jobs);
  } catch (const std::invalid_argument& e) {
    throw cli::ExitError{2, e.what()};
  }
  planning::DecisionOptions options;
  options.min_margin = a.min_margin;
  options.min_segments = a.min_segments;
  const auto e = planning::evaluate_planning(observed, options);

  std::cout << "CAD-120 " << features.filename().string() << ", " << a.row
            << " model per test subject (leave-one-subject-out), " << observed.size()
            << " videos, " << e.instances.size() << " object instances\n\n";
  planning::write_markdown(std::cout, e);
  std::vector<planning::OnlineDecision> online;
  if (a.online) {
    online = planning::decide_online(data, folds, labels, models, options, a.jobs);
    planning::write_online_markdown(std::cout, online);
  }
  if (!a.out.empty()) {
    const fs::path out(a.out);
    fs::create_directories(out);
    write_file(out / "planning.md", [&](std::ostream& f) {
      planning::write_markdown(f, e);
      if (a.online) planning::write_online_markdown(f, online);
    });
    write_file(out / "planning_instances.csv",
               [&](std::ostream& f) { planning::write_instances_csv(f, e); });
    write_file(out / "planning_videos.csv",
               [&](std::ostream& f) { planning::write_videos_csv(f, e); });
    std::cerr << "wrote " << (out / "planning.md").string()
              << ", planning_instances.csv, planning_videos.csv\n";
  }
}

void add_plan_eval(CLI::App& root) {
  auto a = std::make_shared<Args>();
  auto* cmd = root.add_subcommand(
      "plan-eval",
      "Reproduce the paper's 'Using Affordances' table on CAD-120's test subjects: each subject's\n"
      "videos labelled by the fold model that never saw that subject (MODELS_FOLDER/<row>_fold{1..4}\n"
      ".model, as `afford evaluate` writes them; fold k = the k-th of subjects 1,3,4,5). For every\n"
      "object instance (one object of one video): movable (inferred movable) and keep upright\n"
      "(inferred drinkable, pourable or pour-to) from that video alone and from all the subject's\n"
      "videos with an object of that type, against the true labels. Also the assistive task the\n"
      "planner picks on each video's last segment (having meal: clear the table; taking medicine:\n"
      "bring water; making cereal: put the milk away; others: none). Prints Markdown tables; with\n"
      "--out writes planning.md, planning_instances.csv and planning_videos.csv.");
  cmd->add_option("MODELS_FOLDER", a->models, "folder with <row>_fold1.model .. <row>_fold4.model")
      ->required();
  cmd->add_option("FEATURES_FOLDER", a->features, "folder with CAD120.mat the models fit")
      ->capture_default_str();
  cmd->add_option("--row", a->row, "model row to use (file name prefix)")->capture_default_str();
  cmd->add_option("--annotations", a->annotations,
                  "CAD-120 annotations (object types; default: FOLDS/../annotations)");
  cmd->add_option("--folds", a->folds,
                  "folder with fold1-4.txt, cvfold1-4.txt (default: FEATURES_FOLDER/../../folds)");
  cmd->add_option("--out", a->out, "folder for planning.md and the CSV files (default: none)");
  cmd->add_option("--min-margin", a->min_margin,
                  "act only when the top activity score beats the runner-up by this much")
      ->capture_default_str();
  cmd->add_option("--min-segments", a->min_segments, "act only after this many segments")
      ->capture_default_str();
  cmd->add_flag("--online", a->online,
               "also decide after every segment, as the pipeline does (each prefix labelled and\n"
               "classified on its own): when the expected task is first carried out, and whether a\n"
               "wrong one ever is (about 10x the labeling)");
  cmd->add_option("--jobs,-j", a->jobs, "threads for labeling (0 = all cores)")
      ->capture_default_str();
  cmd->callback([a] { run(*a); });
}

AFFORD_REGISTER_VERB("plan-eval", add_plan_eval);

}  // namespace plan_eval_verb
