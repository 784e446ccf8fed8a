// The released CAD120.mat feature files (MATLAB v5, data README "Feature files"): read into the
// typed Dataset and written back with the same variables and layout, so files our featurizer
// writes are read by read_mat and by the authors' MATLAB tools.
#pragma once

#include <filesystem>

#include "afford_dataset/video.hpp"

namespace afford::dataset {

// Reads every variable of the data README: vid_id, X, Y, A, Xt, Yt, At, vid_id_t, subjects, Yhigh,
// occlusion_features, FEATURE_LENGTH, TEMPORAL_FEATURE_LENGTH. Labels become 0-based; subject and
// high-level activity come from `subjects` and `Yhigh` (kUnlabeled / 0 with a note in
// Dataset::notes for a video they do not list, e.g. 0505003751). Checks consistency (Xt's segment
// part equals X, Yt/At equal Y/A for segments 2..S, dimensions, one affordance per labelled
// object-segment, objects fill slots 0..n-1, features only in slots that hold an object) and
// throws Error naming the file, the video and the problem.
Dataset read_mat(const std::filesystem::path& cad120_mat);

// Writes all variables above (zlib-compressed MATLAB v5, values stored as double class like the
// released files). Videos without subject/activity/occlusion are left out of those variables.
// Throws Error for a dataset it cannot represent (more than layout.max_objects objects, a bit
// index outside its block, vectors not sized as video.hpp says). Any FeatureLayout is written
// (FEATURE_LENGTH / TEMPORAL_FEATURE_LENGTH follow it); read_mat infers the layout back only for
// the released block sizes and a changed sub-activity block (e.g. 1030), see mat_file.cpp.
void write_mat(const Dataset& dataset, const std::filesystem::path& cad120_mat);

// A features folder (holding CAD120.mat), a .mat file, or a text-format list / folder
// (text_format.hpp): whatever the user points at.
Dataset read_features(const std::filesystem::path& folder_or_file);

}  // namespace afford::dataset
