#include "afford_learning/model/model_folder.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "afford_dataset/error.hpp"
#include "afford_dataset/body_units.hpp"
#include "afford_dataset/hand_frame.hpp"
#include "afford_files/atomic_write.hpp"

namespace afford::learning {
namespace {

namespace fs = std::filesystem;

const char* const kMagic = "afford-model-folder";
// Every manifest names these (file: lines aside).
const std::vector<std::string> kRequired = {
    "model", "bin_stumps", "segmentation", "features_source", "variant", "training_folds",
    "training_subjects", "training_videos", "options"};

std::string join_numbers(const std::vector<int>& v, int plus = 0) {
  std::string s;
  for (int x : v) s += (s.empty() ? "" : " ") + std::to_string(x + plus);
  return s;
}

// The shortest of %.15g / %.17g that reads back as v (0.1, not 0.10000000000000001).
std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  if (std::strtod(buf, nullptr) != v) std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// The learner, only when it is not the default: folders written before there was a choice keep
// reading as the same settings.
std::string learner_text(const SsvmOptions& o) {
  const SsvmOptions defaults;
  if (o.learner == defaults.learner) return "";
  return " learner=" + o.learner + " bcfw_batch=" + std::to_string(o.bcfw_batch) +
         " bcfw_max_passes=" + std::to_string(o.bcfw_max_passes);
}

std::string options_text(const TrainOptions& o) {
  return "C=" + number(o.ssvm.C) + " epsilon=" + number(o.ssvm.epsilon) + " oracle=" + o.ssvm.oracle +
         " max_iterations=" + std::to_string(o.ssvm.max_iterations) +
         " cache_size=" + std::to_string(o.ssvm.cache_size) + learner_text(o.ssvm) +
         " activity_training=" + to_string(o.activity) +
         " include_cvfold=" + (o.include_cvfold ? "1" : "0") + " engine=" + o.engine;
}

// The file names of a "a b c" list; refuses names that leave the folder.
std::vector<std::string> names_in(const std::string& list, const fs::path& manifest) {
  std::istringstream is(list);
  std::vector<std::string> out;
  for (std::string n; is >> n;) {
    if (n.find('/') != std::string::npos || n == "." || n == "..")
      throw ModelError(manifest.string(), "file name '" + n + "' is not a plain name inside the folder");
    out.push_back(n);
  }
  return out;
}

// A convention the features were computed in that leaves their layout alone, recorded beside
// them by `afford featurize` and copied into the manifest: the hand frame, the body units.
struct Convention {
  const char* key;      // the record's and the manifest's key
  const char* file;     // the record beside the features
  std::optional<bool> (*read)(const fs::path&);
  std::string (*meaning)(std::optional<bool>);
  const char* flag;     // the featurize flag that switches from the default
  bool flag_gives;      // the value it gives
};
const Convention kHandFrame{"canonical_hand", dataset::kHandFrameFile, dataset::read_hand_frame,
                            dataset::hand_frame_meaning, "--recorded-hands", false};
const Convention kBodyUnits{"canonical_body", dataset::kBodyUnitsFile, dataset::read_body_units,
                            dataset::body_units_meaning, "--body-units", true};
const Convention* const kConventions[] = {&kHandFrame, &kBodyUnits};

// The features' record; a damaged one is a ModelError naming it.
std::optional<bool> recorded(const fs::path& features, const Convention& c) {
  try {
    return c.read(features);
  } catch (const dataset::Error& e) {
    throw ModelError(e.file(), e.problem());
  }
}

// The manifest's entry: "yes", "no", "unknown (why)"; absent in folders written before it
// existed (unknown).
std::optional<bool> parse_convention(const std::map<std::string, std::string>& manifest, const std::string& name,
                                     const Convention& c) {
  const auto it = manifest.find(c.key);
  if (it == manifest.end() || it->second.rfind("unknown", 0) == 0) return std::nullopt;
  if (it->second == "yes") return true;
  if (it->second == "no") return false;
  throw ModelError(name, std::string(c.key) + " must be yes, no or unknown, found '" + it->second.substr(0, 40) + "'");
}

void check_convention(const ModelFolder& f, std::optional<bool> features_value, const std::string& features,
                      const Convention& c) {
  const auto model_value = parse_convention(f.manifest, (f.path / kManifestFile).string(), c);
  if (!model_value || !features_value || *model_value == *features_value) return;
  const std::string key = c.key;
  throw ModelError(f.path.string(), "trained on features with " + key + ": " + dataset::hand_frame_word(model_value) +
                                        " (" + c.meaning(model_value) + "), but " + features + " has " + key + ": " +
                                        dataset::hand_frame_word(features_value) + " (" + c.meaning(features_value) +
                                        "): compute the features in the model's convention (afford featurize" +
                                        (*model_value == c.flag_gives ? " with " : " without ") + c.flag + ") or train on these");
}

}  // namespace

std::optional<bool> canonical_hand(const ModelFolder& f) {
  return parse_convention(f.manifest, (f.path / kManifestFile).string(), kHandFrame);
}
std::optional<bool> canonical_body(const ModelFolder& f) {
  return parse_convention(f.manifest, (f.path / kManifestFile).string(), kBodyUnits);
}

std::optional<bool> recorded_hand_frame_of(const fs::path& features) { return recorded(features, kHandFrame); }
std::optional<bool> recorded_body_units_of(const fs::path& features) { return recorded(features, kBodyUnits); }

void check_hand_frame(const ModelFolder& f, std::optional<bool> features_hand, const std::string& features) {
  check_convention(f, features_hand, features, kHandFrame);
}
void check_body_units(const ModelFolder& f, std::optional<bool> features_body, const std::string& features) {
  check_convention(f, features_body, features, kBodyUnits);
}

void ModelFolder::check_fits(const dataset::FeatureLayout& layout) const {
  check_layout(model, layout, model_file.string(), "the given features");
}

std::string file_fingerprint(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ModelError(file.string(), "cannot read the file");
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a 64 offset basis
  std::uintmax_t size = 0;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    const auto n = in.gcount();
    for (std::streamsize i = 0; i < n; ++i) {
      h ^= static_cast<unsigned char>(buf[i]);
      h *= 1099511628211ull;  // FNV prime
    }
    size += static_cast<std::uintmax_t>(n);
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return "size=" + std::to_string(size) + " fnv1a64=" + hex;
}

std::vector<fs::path> bin_stumps_beside(const fs::path& source) {
  std::error_code ec;
  const fs::path dir = fs::is_directory(source, ec) ? source : source.parent_path();
  std::vector<fs::path> out;
  if (dir.empty() || !fs::is_directory(dir, ec)) return out;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const auto name = e.path().filename().string();
    if (e.is_regular_file() && name.rfind("binStumps", 0) == 0 && e.path().extension() == ".txt")
      out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

void save_model_folder(const fs::path& dir, const MrfModel& model, const TrainingRecord& record) {
  const fs::path manifest = dir / kManifestFile;
  std::error_code ec;
  if (fs::exists(dir) && !fs::is_directory(dir))
    throw ModelError(dir.string(), "exists and is not a folder");
  if (fs::is_directory(dir) && !fs::is_empty(dir) && !fs::exists(manifest))
    throw ModelError(dir.string(), "is a folder with files but no " + std::string(kManifestFile) +
                                       ": not a model folder, refusing to write into it");
  fs::create_directories(dir, ec);
  if (ec) throw ModelError(dir.string(), "cannot create the model folder: " + ec.message());
  const auto source = fs::path(model.features_source);
  const auto source_dir = fs::is_directory(source, ec) ? source : source.parent_path();
  if (!source_dir.empty() && fs::equivalent(source_dir, dir, ec))
    throw ModelError(dir.string(), "is the features folder itself: write the model folder elsewhere");
  // An old manifest goes first (a half-written folder has none), then old thresholds, so none of
  // a previous model's files can pass for this one's.
  fs::remove(manifest, ec);
  for (const auto& old : bin_stumps_beside(dir)) fs::remove(old);

  save_model(model, dir / kModelFile);
  const auto stumps = bin_stumps_beside(model.features_source);
  std::vector<std::string> names;
  for (const auto& s : stumps) {
    fs::copy_file(s, dir / s.filename(), fs::copy_options::overwrite_existing, ec);
    if (ec) throw ModelError((dir / s.filename()).string(), "cannot copy " + s.string() + ": " + ec.message());
    names.push_back(s.filename().string());
  }

  {
    files::AtomicFile atomic(manifest);
    std::ostream& out = atomic.stream();
    out << kMagic << " " << kModelFolderVersion << "\n"
        << "# A trained CAD-120 labeling model; see afford_learning/README.md \"Model folders\"\n"
        << "model: " << kModelFile << "\n";
    if (names.empty()) {
      out << "bin_stumps: none (no binStumps*.txt beside " << model.features_source
          << ": features coded with thresholds that were not saved, e.g. the released CAD-120 features)\n";
    } else {
      out << "bin_stumps:";
      for (const auto& n : names) out << " " << n;
      out << "\n";
    }
    for (const Convention* c : kConventions) {
      const auto value = recorded(model.features_source, *c);
      out << c->key << ": " << dataset::hand_frame_word(value);
      if (!value) out << " (no " << c->file << " beside " << model.features_source << ")";
      out << "\n";
    }
    out << "segmentation: " << model.segmentation << "\n"
        << "features_source: " << model.features_source << "\n"
        << "variant: " << model.options.name() << "\n"
        << "training_folds: " << join_numbers(record.training_folds, 1) << "\n"
        << "training_subjects: " << join_numbers(record.training_subjects) << "\n"
        << "training_videos: " << model.training_videos.size() << " (ids in " << kModelFile << ")\n"
        << "options: " << options_text(record.options) << "\n"
        << "file: " << kModelFile << " " << file_fingerprint(dir / kModelFile) << "\n";
    for (const auto& n : names) out << "file: " << n << " " << file_fingerprint(dir / n) << "\n";
    out << "end\n";
    try {
      atomic.commit();  // last: a folder without its manifest is not a model folder
    } catch (const files::FileWriteError& e) {
      throw ModelError(manifest.string(), "cannot write the manifest: " + e.reason());
    }
  }
}

ModelFolder load_model_folder(const fs::path& path) {
  ModelFolder f;
  f.path = path;
  if (!fs::exists(path)) throw ModelError(path.string(), "no such model folder or file");
  if (!fs::is_directory(path)) {  // a plain model file, as `afford train -o model.txt` writes
    f.model_file = path;
    f.model = load_model(path);
    f.bin_stumps_note = "a plain model file: no manifest, no bin thresholds";
    return f;
  }
  const fs::path manifest = path / kManifestFile;
  const std::string name = manifest.string();
  std::ifstream in(manifest);
  if (!in) throw ModelError(name, "missing: " + path.string() + " is not a model folder");
  std::string line;
  int line_no = 0;
  const auto fail = [&](const std::string& problem) -> ModelError {
    return ModelError(name, (line_no ? "line " + std::to_string(line_no) + ": " : "") + problem);
  };
  if (!std::getline(in, line)) throw fail("empty manifest");
  ++line_no;
  if (line != std::string(kMagic) + " " + std::to_string(kModelFolderVersion))
    throw fail("expected '" + std::string(kMagic) + " " + std::to_string(kModelFolderVersion) +
               "', found '" + line.substr(0, 40) + "'");
  std::map<std::string, std::string> fingerprints;  // file name -> "size=.. fnv1a64=.."
  bool ended = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    if (line == "end") {
      ended = true;
      break;
    }
    const auto colon = line.find(": ");
    if (colon == std::string::npos) throw fail("expected 'key: value', found '" + line.substr(0, 40) + "'");
    const auto key = line.substr(0, colon), value = line.substr(colon + 2);
    if (key == "file") {
      const auto space = value.find(' ');
      const auto file = value.substr(0, space);
      names_in(file, manifest);
      if (space == std::string::npos) throw fail("file " + file + " has no size and checksum");
      if (!fingerprints.emplace(file, value.substr(space + 1)).second) throw fail("file " + file + " is listed twice");
    } else if (!f.manifest.emplace(key, value).second) {
      throw fail("'" + key + "' appears twice");
    }
  }
  if (!ended) throw ModelError(name, "no 'end' line (truncated?)");
  for (const auto& key : kRequired)
    if (!f.manifest.count(key)) throw ModelError(name, "no '" + key + "' entry");

  // Every file the manifest names must be there with its recorded size and checksum.
  const auto check_file = [&](const std::string& file) {
    const auto it = fingerprints.find(file);
    if (it == fingerprints.end()) throw ModelError(name, "no 'file: " + file + "' entry (size and checksum)");
    const fs::path p = path / file;
    if (!fs::is_regular_file(p)) throw ModelError(p.string(), "missing (listed in " + name + ")");
    const auto actual = file_fingerprint(p);
    if (actual != it->second)
      throw ModelError(p.string(), "differs from the manifest (" + it->second + ", the file has " + actual +
                                       "): damaged or edited after training");
  };
  const auto model_names = names_in(f.manifest["model"], manifest);
  if (model_names.size() != 1) throw ModelError(name, "'model' must name one file");
  check_file(model_names[0]);
  f.model_file = path / model_names[0];
  const auto& stumps = f.manifest["bin_stumps"];
  if (stumps.rfind("none", 0) == 0) {
    f.bin_stumps_note = stumps;
  } else {
    const auto stump_names = names_in(stumps, manifest);
    if (stump_names.empty()) throw ModelError(name, "'bin_stumps' names no file (write 'none (why)')");
    for (const auto& s : stump_names) {
      check_file(s);
      f.bin_stumps.push_back(path / s);
    }
  }
  f.model = load_model(f.model_file);

  // The manifest describes this model.
  const auto disagree = [&](const std::string& key, const std::string& model_value) {
    if (f.manifest[key] != model_value)
      throw ModelError(name, "'" + key + ": " + f.manifest[key] + "' disagrees with " + f.model_file.string() +
                                 " (" + model_value + ")");
  };
  for (const Convention* c : kConventions) parse_convention(f.manifest, name, *c);  // refused here, not at first use
  disagree("variant", f.model.options.name());
  disagree("segmentation", f.model.segmentation);
  disagree("features_source", f.model.features_source);
  const auto& videos = f.manifest["training_videos"];
  if (videos.substr(0, videos.find(' ')) != std::to_string(f.model.training_videos.size()))
    disagree("training_videos", std::to_string(f.model.training_videos.size()) + " videos");
  return f;
}

}  // namespace afford::learning
