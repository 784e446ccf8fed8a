// `afford featurize`: recordings + a segmentation folder -> a features folder in the released
// CAD120.mat layout (and optionally the authors' per-segment text format:
// afford_dataset/text_format.hpp).
//
// Bin thresholds (binning.hpp) are fitted, by default, on the training side of each
// leave-one-subject-out fold only: for fold k (the k-th subject in ascending order, as in the
// authors' fold files: 1, 3, 4, 5) on every video of the other subjects. Each fold then gets its
// own folder, <out>/fold<k>/ with CAD120.mat and the binStumps*.txt it was coded with, and the
// fold-k results of `afford evaluate <out>/fold<k>` are the honest ones. With a test subject
// given, only that fold is written, to <out>/. StumpFit::AllVideos is the original's choice
// (every video, test subjects included: leakage, kept for comparison); Given applies saved stumps.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "afford_dataset/video.hpp"
#include "afford_features/binning.hpp"
#include "afford_raw/segmentation_files.hpp"

namespace afford::features {

struct LabeledSegmentation {
  std::vector<std::vector<int>> sampled;  // per segment, the sampled frames
  std::vector<raw::SegmentLabel> labels;  // per segment
};

// Segmentation_sampled.txt + Segmentation_labeling.txt of `dir`; every video must have as many
// label lines as segments (a trailing one-frame dummy segment of the original tools is dropped).
std::map<std::string, LabeledSegmentation> read_segmentation_folder(const std::filesystem::path& dir);

// Occluded-object fraction in 10 uniform time chunks of the recording (<= 10 points = occluded).
std::vector<double> occlusion_chunks(const Recording& rec, int chunks = 10);

dataset::Video build_video(const raw::RecordingEntry& entry, const VideoRaw& raw,
                           const std::vector<raw::SegmentLabel>& labels, const BinStumps& stumps,
                           const dataset::FeatureLayout& layout, std::vector<std::string>& notes);

enum class StumpFit { TrainingSubjects, AllVideos, Given };

struct FeaturizeOptions {
  FeatureOptions features;
  StumpFit fit = StumpFit::TrainingSubjects;
  std::filesystem::path stumps;  // Given: folder with binStumps*.txt
  int test_subject = 0;          // TrainingSubjects: 0 = one folder per fold
  bool text_format = false;      // also write the text format (text_format.hpp) under <folder>/text
};

struct FeaturizeResult {
  int videos = 0, segments = 0;
  std::map<int, std::pair<int, int>> mirrored;  // subject -> segments seen in the mirror, segments
  std::vector<std::filesystem::path> written;  // the CAD120.mat files
  std::vector<std::string> notes;
};

FeaturizeResult featurize(const std::filesystem::path& recordings, const std::filesystem::path& segmentation,
                          const std::filesystem::path& out, const FeaturizeOptions& options,
                          const std::function<void(const std::string&)>& progress = {});

}  // namespace afford::features
