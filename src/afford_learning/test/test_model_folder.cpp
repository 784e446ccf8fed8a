// Model folders: a saved folder reloads with its model, thresholds and manifest; every kind of
// damage (missing, truncated, edited files, missing manifest entries, a manifest that disagrees
// with its model, other label maps, another layout) is refused with the file and the problem.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>

#include "afford_dataset/body_units.hpp"
#include "afford_dataset/hand_frame.hpp"
#include "afford_learning/model/model_folder.hpp"
#include "afford_test_support/synthetic_videos.hpp"
#include "afford_mrf/feature_map.hpp"
#include "afford_test_support/mounts.hpp"
#include "afford_test_support/temp_dir.hpp"

using namespace afford;
using namespace afford::learning;
namespace fs = std::filesystem;

namespace {

using afford::testing::TempDir;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

// A model of the synthetic layout with a few weights and an activity classifier, "trained" on
// `features` (a folder that may hold bin thresholds).
MrfModel small_model(const fs::path& features) {
  MrfModel m;
  m.layout = synthetic::small_layout();
  m.options = mrf::ModelOptions::full();
  m.w.assign(mrf::FeatureMap(m.layout, m.options).dimension(), 0.0);
  m.w[0] = 0.25;
  m.w[7] = -1.5;
  m.segmentation = "synthetic";
  m.features_source = (features / "CAD120.mat").string();
  m.training_videos = {"0000000001", "0000000002"};
  std::vector<std::vector<double>> x;
  std::vector<int> y;
  for (int i = 0; i < 20; ++i) {
    x.push_back(std::vector<double>(activity_feature_count(), 0.0));
    x.back()[i % 10] = 1.0;
    y.push_back(i % 10);
  }
  ActivityTrainingOptions ao;
  ao.C_grid = {1.0};
  m.activity = train_activity_classifier(x, y, ao);
  return m;
}

TrainingRecord record() {
  TrainingRecord r;
  r.training_folds = {1, 2, 3};
  r.training_subjects = {3, 4, 5};
  r.options.ssvm.C = 0.5;
  return r;
}

// A features folder with two threshold files, and a model folder saved from it.
struct Saved {
  TempDir tmp;
  fs::path features = tmp.path / "features", folder = tmp.path / "model";
  MrfModel model;
  Saved() {
    fs::create_directories(features);
    write(features / "binStumpsObj.txt", "0.1\t0.2\t0.3\t0.4\t0.5\t0.6\t0.7\t0.8\t0.9\t1\n");
    write(features / "binStumpsSkel.txt", "1\t2\t3\t4\t5\t6\t7\t8\t9\t10\n");
    write(features / "CAD120.mat", "not read");
    model = small_model(features);
    save_model_folder(folder, model, record());
  }
  fs::path manifest() const { return folder / kManifestFile; }
  void edit(const fs::path& file, const std::function<void(std::string&)>& change) const {
    auto text = read(file);
    change(text);
    write(file, text);
  }
  // Replaces the manifest's fingerprint of `name` by the file's current one.
  void refingerprint(const std::string& name) const {
    edit(manifest(), [&](std::string& t) {
      const auto at = t.find("file: " + name + " ");
      const auto eol = t.find('\n', at);
      t.replace(at, eol - at, "file: " + name + " " + file_fingerprint(folder / name));
    });
  }
};

void replace_line(std::string& text, const std::string& starts_with, const std::string& by) {
  const auto at = text.find(starts_with);
  ASSERT_NE(at, std::string::npos) << starts_with;
  text.replace(at, text.find('\n', at) + 1 - at, by);
}

// Expects load_model_folder to throw a ModelError naming `file` and containing `what`.
void expect_refused(const fs::path& folder, const fs::path& file, const std::string& what) {
  try {
    load_model_folder(folder);
    ADD_FAILURE() << "accepted; expected: " << what;
  } catch (const ModelError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(file.string()), std::string::npos) << m;
    EXPECT_NE(m.find(what), std::string::npos) << m;
  }
}

}  // namespace

TEST(ModelFolder, RoundTripKeepsModelThresholdsAndRecord) {
  Saved s;
  const auto f = load_model_folder(s.folder);
  EXPECT_TRUE(f.has_manifest());
  EXPECT_EQ(f.model_file, s.folder / kModelFile);
  EXPECT_EQ(f.model.w, s.model.w);
  EXPECT_EQ(f.model.training_videos, s.model.training_videos);
  ASSERT_TRUE(f.model.activity);
  EXPECT_EQ(f.model.activity->svm.weights(), s.model.activity->svm.weights());
  ASSERT_EQ(f.bin_stumps.size(), 2u);
  for (const auto& p : f.bin_stumps) EXPECT_EQ(read(p), read(s.features / p.filename())) << p;
  EXPECT_EQ(f.manifest.at("training_folds"), "2 3 4");
  EXPECT_EQ(f.manifest.at("training_subjects"), "3 4 5");
  EXPECT_EQ(f.manifest.at("segmentation"), "synthetic");
  EXPECT_NE(f.manifest.at("options").find("C=0.5 "), std::string::npos) << f.manifest.at("options");
  EXPECT_NE(f.manifest.at("options").find(" epsilon=0.01 "), std::string::npos) << f.manifest.at("options");
  EXPECT_NE(f.manifest.at("options").find("activity_training=cross-subject+cvfold"), std::string::npos);
  EXPECT_NO_THROW(f.check_fits(synthetic::small_layout()));
  // The model file in the folder is the one save_model writes.
  TempDir plain;
  save_model(s.model, plain.path / "m.txt");
  EXPECT_EQ(read(plain.path / "m.txt"), read(s.folder / kModelFile));
}

TEST(ModelFolder, FeaturesWithoutThresholdsAreRecordedAsNone) {
  TempDir tmp;
  const auto features = tmp.path / "released";
  fs::create_directories(features);
  save_model_folder(tmp.path / "model", small_model(features), record());
  const auto f = load_model_folder(tmp.path / "model");
  EXPECT_TRUE(f.bin_stumps.empty());
  EXPECT_EQ(f.bin_stumps_note.rfind("none", 0), 0u) << f.bin_stumps_note;
  EXPECT_NE(f.bin_stumps_note.find("released CAD-120"), std::string::npos) << f.bin_stumps_note;
}

TEST(ModelFolder, APlainModelFileStillLoads) {
  TempDir tmp;
  const auto m = small_model(tmp.path);
  save_model(m, tmp.path / "m.model");
  const auto f = load_model_folder(tmp.path / "m.model");
  EXPECT_FALSE(f.has_manifest());
  EXPECT_EQ(f.model.w, m.w);
  EXPECT_TRUE(f.bin_stumps.empty());
}

TEST(ModelFolder, RefusesAMissingOrIncompleteManifest) {
  {
    Saved s;
    fs::remove(s.manifest());
    expect_refused(s.folder, s.manifest(), "missing");
  }
  {
    Saved s;
    s.edit(s.manifest(), [](std::string& t) { t.resize(t.rfind('\n', t.size() / 2) + 1); });
    expect_refused(s.folder, s.manifest(), "no 'end' line");
  }
  {
    Saved s;  // cut inside a line
    s.edit(s.manifest(), [](std::string& t) { t.resize(t.find("options: ") + 3); });
    expect_refused(s.folder, s.manifest(), "expected 'key: value'");
  }
  for (const char* key : {"model: ", "bin_stumps: ", "training_subjects: ", "options: ", "variant: "}) {
    Saved s;
    s.edit(s.manifest(), [&](std::string& t) { replace_line(t, key, ""); });
    expect_refused(s.folder, s.manifest(), "no '" + std::string(key).substr(0, std::string(key).size() - 2) + "' entry");
  }
  {
    Saved s;
    s.edit(s.manifest(), [](std::string& t) { replace_line(t, "file: model.txt", ""); });
    expect_refused(s.folder, s.manifest(), "no 'file: model.txt' entry");
  }
  {
    Saved s;
    s.edit(s.manifest(), [](std::string& t) { t.replace(0, t.find('\n'), "afford-model-folder 2"); });
    expect_refused(s.folder, s.manifest(), "expected 'afford-model-folder 1'");
  }
  {
    Saved s;
    s.edit(s.manifest(), [](std::string& t) { t.insert(t.find("variant: "), "variant: full\n"); });
    expect_refused(s.folder, s.manifest(), "'variant' appears twice");
  }
  {
    Saved s;
    s.edit(s.manifest(), [](std::string& t) { t.insert(t.find("end\n"), "file: ../CAD120.mat size=8 fnv1a64=0\n"); });
    expect_refused(s.folder, s.manifest(), "not a plain name inside the folder");
  }
}

TEST(ModelFolder, RefusesMissingTruncatedAndEditedFiles) {
  {
    Saved s;
    fs::remove(s.folder / "binStumpsSkel.txt");
    expect_refused(s.folder, s.folder / "binStumpsSkel.txt", "missing (listed in");
  }
  {
    Saved s;
    fs::remove(s.folder / kModelFile);
    expect_refused(s.folder, s.folder / kModelFile, "missing (listed in");
  }
  {
    Saved s;
    s.edit(s.folder / kModelFile, [](std::string& t) { t.resize(t.size() - 10); });
    expect_refused(s.folder, s.folder / kModelFile, "differs from the manifest");
  }
  {
    Saved s;  // same size, one weight changed
    s.edit(s.folder / kModelFile, [](std::string& t) {
      const auto at = t.find("\n7 -1.5\n");
      ASSERT_NE(at, std::string::npos);
      t.replace(at, 8, "\n7 -1.6\n");
    });
    expect_refused(s.folder, s.folder / kModelFile, "differs from the manifest");
  }
  {
    Saved s;
    s.edit(s.folder / "binStumpsObj.txt", [](std::string& t) { t[0] = '9'; });
    expect_refused(s.folder, s.folder / "binStumpsObj.txt", "differs from the manifest");
  }
}

TEST(ModelFolder, RefusesOtherLabelMapsAndAManifestThatDisagrees) {
  {
    Saved s;  // the model's affordance map differs from labels.hpp (and its checksum is updated)
    s.edit(s.folder / kModelFile, [](std::string& t) {
      const auto at = t.find("affordances movable");
      ASSERT_NE(at, std::string::npos);
      t.replace(at, 19, "affordances placeable");
    });
    s.refingerprint(kModelFile);
    expect_refused(s.folder, s.folder / kModelFile, "affordance label map differs");
  }
  {
    Saved s;
    s.edit(s.manifest(), [](std::string& t) { replace_line(t, "variant: ", "variant: nodes_only\n"); });
    expect_refused(s.folder, s.manifest(), "disagrees with");
  }
  {
    Saved s;
    s.edit(s.manifest(), [](std::string& t) { replace_line(t, "training_videos: ", "training_videos: 63\n"); });
    expect_refused(s.folder, s.manifest(), "disagrees with");
  }
}

TEST(ModelFolder, RefusesFeaturesOfAnotherLayout) {
  Saved s;
  const auto f = load_model_folder(s.folder);
  auto other = synthetic::small_layout();
  other.object_node += 10;
  try {
    f.check_fits(other);
    ADD_FAILURE() << "another layout accepted";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find((s.folder / kModelFile).string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("does not fit the given features"), std::string::npos) << e.what();
  }
}

TEST(ModelFolder, WritesOnlyIntoModelFoldersAndReplacesOldThresholds) {
  Saved s;
  // A folder with files but no manifest (a mistyped -o) is not written into.
  try {
    save_model_folder(s.features, s.model, record());
    ADD_FAILURE() << "wrote into a features folder";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("not a model folder"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(s.features / kModelFile));
  // Overwriting a model folder with a model of features without thresholds removes the old ones.
  const auto released = s.tmp.path / "released";
  fs::create_directories(released);
  save_model_folder(s.folder, small_model(released), record());
  EXPECT_FALSE(fs::exists(s.folder / "binStumpsObj.txt"));
  EXPECT_TRUE(load_model_folder(s.folder).bin_stumps.empty());
  EXPECT_THROW(load_model_folder(s.tmp.path / "nothing"), ModelError);
}

TEST(ModelFolder, RecordsTheFeaturesHandFrameAndRefusesFeaturesOfTheOther) {
  Saved s;  // features without hand_frame.txt
  EXPECT_EQ(canonical_hand(load_model_folder(s.folder)), std::nullopt);
  EXPECT_EQ(load_model_folder(s.folder).manifest.at("canonical_hand").rfind("unknown (no hand_frame.txt beside ", 0), 0u);
  EXPECT_NO_THROW(check_hand_frame(load_model_folder(s.folder), false, "x"));  // unknown refuses nothing

  dataset::write_hand_frame(s.features, true);
  const fs::path canonical = s.tmp.path / "canonical";
  save_model_folder(canonical, s.model, record());
  const auto f = load_model_folder(canonical);
  EXPECT_EQ(f.manifest.at("canonical_hand"), "yes");
  EXPECT_EQ(canonical_hand(f), std::optional<bool>(true));
  EXPECT_EQ(recorded_hand_frame_of(s.features / "CAD120.mat"), std::optional<bool>(true));
  EXPECT_NO_THROW(check_hand_frame(f, true, "the same features"));
  EXPECT_NO_THROW(check_hand_frame(f, std::nullopt, "features without a record"));
  try {
    check_hand_frame(f, false, "features folder F");
    ADD_FAILURE() << "a model of the canonical hand accepted features as recorded";
  } catch (const ModelError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(canonical.string()), std::string::npos) << m;
    EXPECT_NE(m.find("canonical_hand: yes"), std::string::npos) << m;
    EXPECT_NE(m.find("features folder F has canonical_hand: no"), std::string::npos) << m;
  }
  dataset::write_hand_frame(s.features, false);
  const fs::path recorded = s.tmp.path / "recorded";
  save_model_folder(recorded, s.model, record());
  EXPECT_EQ(canonical_hand(load_model_folder(recorded)), std::optional<bool>(false));
  EXPECT_THROW(check_hand_frame(load_model_folder(recorded), true, "canonical features"), ModelError);

  // A damaged hand_frame.txt beside the features is refused at training, naming it.
  write(s.features / dataset::kHandFrameFile, "afford-hand-frame 1\ncanonical_hand: both\n");
  try {
    save_model_folder(s.tmp.path / "damaged", s.model, record());
    ADD_FAILURE() << "a damaged hand_frame.txt was accepted";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find((s.features / dataset::kHandFrameFile).string()), std::string::npos) << e.what();
  }
  // A manifest entry other than yes / no / unknown is refused; a folder written before the entry
  // existed (none) loads with the frame unknown.
  const fs::path manifest = canonical / kManifestFile;
  auto text = read(manifest);
  replace_line(text, "canonical_hand: ", "canonical_hand: left\n");
  write(manifest, text);
  expect_refused(canonical, manifest, "canonical_hand must be yes, no or unknown");
  replace_line(text, "canonical_hand: ", "");
  write(manifest, text);
  EXPECT_EQ(canonical_hand(load_model_folder(canonical)), std::nullopt);
}

// A full disk while saving (a filled 8 KiB tmpfs): an error naming the file and the
// reason, and no manifest: the half-written folder is refused as a model folder. A read-only
// folder likewise. Mounts of a private namespace in a child process (afford_test_support/mounts.hpp).
TEST(ModelFolder, AFullDiskOrReadOnlyFolderLeavesNoManifest) {
  const auto why = afford::testing::why_no_private_mounts();
  if (!why.empty()) GTEST_SKIP() << why;
  Saved s;  // features and a model to save
  const auto disk = s.tmp.path / "disk";
  fs::create_directories(disk);
  for (const bool read_only : {false, true}) {
    const int status = afford::testing::in_private_mount(disk, "size=8k", read_only, [&] {
      const auto folder = disk / "model";
      if (!read_only) {  // fill the 8 KiB
        std::ofstream fill(disk / "fill", std::ios::binary);
        fill << std::string(16384, 'x');
      }
      try {
        save_model_folder(folder, s.model, record());
        return 10;
      } catch (const ModelError& e) {
        const std::string m = e.what();
        if (m.find(disk.string()) == std::string::npos) return 11;
        if (m.find(read_only ? "Read-only file system" : "No space left on device") == std::string::npos) return 12;
      }
      if (fs::exists(folder / kManifestFile)) return 13;
      if (fs::exists(folder / kModelFile)) return 14;  // the model file is written whole or not at all
      try {
        load_model_folder(folder);
        return 15;
      } catch (const ModelError&) {
      }
      return 0;
    });
    EXPECT_EQ(status, 0) << (read_only ? "read-only: " : "full: ")
                         << "10 saved, 11 path not named, 12 wrong reason, 13 manifest left, "
                            "14 model file left, 15 folder loads, 9x mount failed";
  }
}

// The body units are recorded and checked as the hand frame, each on its own: a model of one
// record refuses features whose other record differs only where that record differs.
TEST(ModelFolder, RecordsTheFeaturesBodyUnitsAndRefusesFeaturesOfTheOther) {
  Saved s;  // features without body_units.txt
  EXPECT_EQ(canonical_body(load_model_folder(s.folder)), std::nullopt);
  EXPECT_EQ(load_model_folder(s.folder).manifest.at("canonical_body").rfind("unknown (no body_units.txt beside ", 0), 0u);
  EXPECT_NO_THROW(check_body_units(load_model_folder(s.folder), false, "x"));  // unknown refuses nothing

  dataset::write_hand_frame(s.features, true);
  dataset::write_body_units(s.features, true);
  const fs::path body = s.tmp.path / "body";
  save_model_folder(body, s.model, record());
  const auto f = load_model_folder(body);
  EXPECT_EQ(f.manifest.at("canonical_body"), "yes");
  EXPECT_EQ(canonical_body(f), std::optional<bool>(true));
  EXPECT_EQ(recorded_body_units_of(s.features / "CAD120.mat"), std::optional<bool>(true));
  EXPECT_NO_THROW(check_body_units(f, true, "the same features"));
  EXPECT_NO_THROW(check_hand_frame(f, true, "the same features"));
  try {
    check_body_units(f, false, "features folder F");
    ADD_FAILURE() << "a model in body units accepted features in millimetres";
  } catch (const ModelError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(body.string()), std::string::npos) << m;
    EXPECT_NE(m.find("canonical_body: yes"), std::string::npos) << m;
    EXPECT_NE(m.find("features folder F has canonical_body: no"), std::string::npos) << m;
    EXPECT_NE(m.find("afford featurize with --body-units"), std::string::npos) << m;
  }
  dataset::write_body_units(s.features, false);
  const fs::path mm = s.tmp.path / "mm";
  save_model_folder(mm, s.model, record());
  EXPECT_EQ(canonical_body(load_model_folder(mm)), std::optional<bool>(false));
  EXPECT_EQ(canonical_hand(load_model_folder(mm)), std::optional<bool>(true));  // its own record
  EXPECT_THROW(check_body_units(load_model_folder(mm), true, "features in body units"), ModelError);

  write(s.features / dataset::kBodyUnitsFile, "afford-body-units 1\ncanonical_body: tall\n");
  try {
    save_model_folder(s.tmp.path / "damaged", s.model, record());
    ADD_FAILURE() << "a damaged body_units.txt was accepted";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find((s.features / dataset::kBodyUnitsFile).string()), std::string::npos) << e.what();
  }
  const fs::path manifest = body / kManifestFile;
  auto text = read(manifest);
  replace_line(text, "canonical_body: ", "canonical_body: metres\n");
  write(manifest, text);
  expect_refused(body, manifest, "canonical_body must be yes, no or unknown");
}
