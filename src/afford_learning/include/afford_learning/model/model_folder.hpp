// A model folder: everything the labeling pipeline loads for one trained model, with a manifest
// that names each file and what it was trained on (format in afford_learning/README.md):
//   manifest.txt      "afford-model-folder 1", then key: value lines, `end` last
//   model.txt         the model file (model_file.hpp): SSVM weights, feature layout, label maps,
//                     the high-level activity classifier
//   (manifest)        canonical_hand: yes / no / unknown, the features' hand frame;
//                     canonical_body: yes / no / unknown, their body units
//   binStumps*.txt    the bin thresholds the training features were coded with, copied from
//                     beside the features (afford featurize writes them); the released CAD-120
//                     features come without, and the manifest's bin_stumps line says so
// load_model_folder refuses, with a ModelError naming the file and the problem, a folder whose
// manifest lacks an entry or disagrees with its model, whose files are missing or differ from
// their recorded size and checksum, or whose model file is damaged (load_model's checks, among
// them the label maps against labels.hpp); ModelFolder::check_fits refuses other features.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "afford_dataset/feature_layout.hpp"
#include "afford_dataset/video.hpp"
#include "afford_learning/model/model_file.hpp"
#include "afford_learning/model/training_options.hpp"

namespace afford::learning {

inline constexpr int kModelFolderVersion = 1;
inline constexpr const char* kManifestFile = "manifest.txt";
inline constexpr const char* kModelFile = "model.txt";

// What the manifest records beyond the model file.
struct TrainingRecord {
  std::vector<int> training_folds;     // 0..3 (fold files fold1..4.txt)
  std::vector<int> training_subjects;  // the dataset's subject numbers of those folds
  TrainOptions options;
};

struct ModelFolder {
  std::filesystem::path path;        // the folder, or the plain model file it was given
  std::filesystem::path model_file;
  MrfModel model;
  // The bin-threshold files, in the folder (read them with afford_features' read_bin_stumps on
  // `path`); empty when the features had none (bin_stumps_note says so) or for a plain model file.
  std::vector<std::filesystem::path> bin_stumps;
  std::string bin_stumps_note;
  std::map<std::string, std::string> manifest;  // key -> value; empty for a plain model file
  bool has_manifest() const { return !manifest.empty(); }
  // Throws ModelError naming the model file when the model cannot label features of `layout`.
  void check_fits(const dataset::FeatureLayout& layout) const;
};

// Writes the folder (created if needed; a non-empty folder without a manifest is refused, so a
// mistyped -o does not write into someone's data). The bin thresholds are copied from beside
// model.features_source. The manifest is written last: a folder left by a crash has none.
void save_model_folder(const std::filesystem::path& dir, const MrfModel& model,
                       const TrainingRecord& record);

// A model folder, or a plain model file (no manifest, no bin thresholds). Throws ModelError.
ModelFolder load_model_folder(const std::filesystem::path& path);

// The hand frame the model's features were computed in (the manifest's canonical_hand line,
// copied from the features' hand_frame.txt: afford_dataset/hand_frame.hpp): true = canonical hand
// (right hand leading), false = as recorded; std::nullopt when unknown (a plain model file, the
// released features, a folder written before the line existed).
std::optional<bool> canonical_hand(const ModelFolder& folder);

// The recorded hand frame of a features folder (or of the folder of a file in it):
// afford_dataset's read_hand_frame, a damaged hand_frame.txt thrown as a ModelError.
std::optional<bool> recorded_hand_frame_of(const std::filesystem::path& features);

// Throws ModelError naming the model folder when the model's and the features' hand frames are
// both known and differ (`features` names them in the message): the bits would have the same
// layout, so nothing else would notice.
void check_hand_frame(const ModelFolder& folder, std::optional<bool> features_canonical_hand,
                      const std::string& features);

// The same for the body units (afford_dataset/body_units.hpp: the manifest's canonical_body line,
// copied from the features' body_units.txt): true = positions on the body in units of the
// person's size and motion in units of their pace, false = millimetres and frames as recorded.
std::optional<bool> canonical_body(const ModelFolder& folder);
std::optional<bool> recorded_body_units_of(const std::filesystem::path& features);
void check_body_units(const ModelFolder& folder, std::optional<bool> features_canonical_body,
                      const std::string& features);

// The binStumps*.txt files beside a features source (a folder, or a file in it), sorted.
std::vector<std::filesystem::path> bin_stumps_beside(const std::filesystem::path& features_source);

// Size and FNV-1a 64 of a file's bytes, as the manifest records them ("size=N fnv1a64=HEX"):
// against accidental damage (truncation, edits), not tampering. Throws ModelError if unreadable.
std::string file_fingerprint(const std::filesystem::path& file);

}  // namespace afford::learning
