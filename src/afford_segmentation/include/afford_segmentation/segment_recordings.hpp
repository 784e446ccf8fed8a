// `afford segment`: every recording under a folder -> Segmentation.txt (the raw segments),
// Segmentation_labeling.txt and Segmentation_sampled.txt (merged, labelled and sampled, no dummy
// segment) in an output folder.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "afford_segmentation/merge_and_sample.hpp"
#include "afford_segmentation/segmentation.hpp"

namespace afford::segmentation {

enum class Method { GroundTruth, Uniform, Graph };

struct SegmentOptions {
  Method method = Method::GroundTruth;
  GraphOptions graph;          // Graph
  int uniform_size = 20;       // Uniform
  int uniform_offset = 0;
  MergeOptions merge;
};

struct SegmentResult {
  int videos = 0, raw_segments = 0, segments = 0;
};

SegmentResult segment_recordings(const std::filesystem::path& recordings, const std::filesystem::path& out,
                                 const SegmentOptions& options,
                                 const std::function<void(const std::string&)>& progress = {});

}  // namespace afford::segmentation
