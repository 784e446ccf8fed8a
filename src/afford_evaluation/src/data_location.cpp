#include "afford_evaluation/data_location.hpp"

namespace afford::evaluation {

namespace fs = std::filesystem;

fs::path default_features_folder() { return fs::path("..") / "shared" / "cad120" / "features" / "groundtruth"; }

fs::path default_folds_folder(const fs::path& features) {
  fs::path f = features;
  if (fs::is_regular_file(f)) f = f.parent_path();
  return fs::weakly_canonical(fs::absolute(f)).parent_path().parent_path() / "folds";
}

std::optional<std::string> missing_data(const fs::path& features, const fs::path& folds) {
  const std::string need =
      " (needs the released CAD-120 features: a folder with CAD120.mat, e.g. "
      "../shared/cad120/features/groundtruth, and the authors' fold lists fold1-4.txt, "
      "cvfold1-4.txt in ../shared/cad120/folds; see README.md \"Data\")";
  if (!fs::exists(features)) return "no CAD-120 features at " + features.string() + need;
  if (fs::is_directory(features) && !fs::exists(features / "CAD120.mat") &&
      fs::is_empty(features))
    return "the features folder " + features.string() + " is empty" + need;
  if (!fs::exists(folds / "fold1.txt") || !fs::exists(folds / "cvfold1.txt"))
    return "no fold lists (fold1.txt, cvfold1.txt, ...) in " + folds.string() + need +
           "; or pass --folds DIR";
  return std::nullopt;
}

std::string segmentation_name(const fs::path& features) {
  if (fs::is_regular_file(features)) return fs::absolute(features).parent_path().filename().string();
  return fs::weakly_canonical(fs::absolute(features)).filename().string();
}

}  // namespace afford::evaluation
