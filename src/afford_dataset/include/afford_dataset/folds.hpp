// The authors' leave-one-subject-out split (their svm_struct_learning/foldfiles, combined by
// scripts/makefold.sh): fold{k}.txt (21 ids) and cvfold{k}.txt (10 ids) per subject, k = 1..4.
// The evaluation protocol per fold k (makefold.sh's test_k, train_k, cvtrain_k):
//   test      = fold_k + cvfold_k        (the 31 videos of one subject)
//   train     = the other subjects' fold files    (63 videos; what the SSVM is trained on)
//   held_out  = the other subjects' cvfold files  (30 videos; for θ / the high-level SVM)
// Ids are read from the file names in the lists ("/<path_to_files>/0510175829.txt" -> 0510175829).
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "afford_dataset/video.hpp"

namespace afford::dataset {

struct Fold {
  int subject = 0;                  // 1, 3, 4 or 5; 0 until known (see read_folds with a Dataset)
  std::vector<std::string> fold;    // fold{k}.txt ids, file order
  std::vector<std::string> cvfold;  // cvfold{k}.txt ids, file order
  std::vector<std::string> train;     // other subjects' fold ids (fold order 1..4)
  std::vector<std::string> held_out;  // other subjects' cvfold ids
  std::vector<std::string> test() const;  // fold + cvfold
};

struct Folds {
  std::array<Fold, 4> folds;           // folds[k] is fold k+1
  std::vector<std::string> notes;      // e.g. videos of a dataset that are in no fold
  std::vector<std::string> all_ids() const;  // the 124 ids, fold 1..4, fold then cvfold
  bool contains(const std::string& id) const;
  // Ids of `dataset` that are in no fold (0505003751 for the released features).
  std::vector<std::string> left_out(const Dataset& dataset) const;
};

// Reads the 8 list files; throws Error for a missing file, a bad id or an id in two folds.
Folds read_folds(const std::filesystem::path& folds_dir);
// Same, and sets each fold's subject from the videos' subjects in `dataset` (every fold video
// present there must have the same subject) and notes the dataset's videos that are in no fold.
Folds read_folds(const std::filesystem::path& folds_dir, const Dataset& dataset);

}  // namespace afford::dataset
