// Where the offline verbs find the real data by default, and the one-line message for a user who
// cloned the project without it.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace afford::evaluation {

// ../shared/cad120/features/groundtruth, relative to the working directory (the workspace root).
std::filesystem::path default_features_folder();
// <features folder>/../../folds: the fold lists beside the features in the shared data layout.
std::filesystem::path default_folds_folder(const std::filesystem::path& features);
// nullopt when `features` holds CAD120.mat (or is a .mat or text-format list) and `folds` holds the
// eight lists; otherwise one line saying what is needed and where to put it.
std::optional<std::string> missing_data(const std::filesystem::path& features,
                                        const std::filesystem::path& folds);
// The segmentation a features folder (or its CAD120.mat) holds, as models and results name it:
// the folder's name, e.g. "groundtruth", "m1_100".
std::string segmentation_name(const std::filesystem::path& features);

}  // namespace afford::evaluation
