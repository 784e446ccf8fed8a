// The segmentation files of the authors' code: their `segment` tool (get_skel_segments.cpp with
// segmentation_skel.cpp) writes Segmentation.txt, mergeAndSampleSegments.pl the other two:
//   Segmentation.txt / Segmentation_sampled.txt: one line per video, `id;1:f,f,...;2:f,...;`
//     (frame numbers as written: 1-based; segments numbered 1,2,... in order)
//   Segmentation_labeling.txt: `id,seg,subactivity,aff_obj1,aff_obj2,...`
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace afford::raw {

struct VideoSegmentation {
  std::string id;
  std::vector<std::vector<int>> segments;  // segment s (1-based in the file) at index s-1
};

struct SegmentLabel {
  std::string id;
  int segment = 0;  // 1-based
  std::string sub_activity;
  std::vector<std::string> affordances;
};

std::vector<VideoSegmentation> read_segmentation(const std::filesystem::path& file);
std::vector<VideoSegmentation> parse_segmentation(std::string_view text, const std::filesystem::path& name);
std::string format_segmentation(const std::vector<VideoSegmentation>& videos);
void write_segmentation(const std::vector<VideoSegmentation>& videos, const std::filesystem::path& file);

std::vector<SegmentLabel> read_segment_labels(const std::filesystem::path& file);
std::vector<SegmentLabel> parse_segment_labels(std::string_view text, const std::filesystem::path& name);
std::string format_segment_labels(const std::vector<SegmentLabel>& labels);
void write_segment_labels(const std::vector<SegmentLabel>& labels, const std::filesystem::path& file);

}  // namespace afford::raw
