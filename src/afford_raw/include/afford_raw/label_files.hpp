// The label files of a CAD-120 activity folder (the dataset's own format, as the authors' code and
// the dataset README describe it), as strings: this layer does not map names to indices (afford_dataset/labels.hpp does), so no label is lost or guessed here.
//   activityLabel.txt: `id,activity,subject,1:objType,2:objType,...` (trailing comma, no END)
//   labeling.txt:      `id,startFrame,endFrame,subactivity,aff_obj1,aff_obj2,...` (inclusive
//                      ranges, several videos per file; gaps and overlaps between consecutive
//                      segments exist in the real files and are kept as they are)
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "afford_raw/text_fields.hpp"

namespace afford::raw {

struct ActivityLabel {
  std::string id;                         // 10 digits, leading zeros kept
  std::string activity;                   // as written: short names (cereal, takeout, ...)
  int subject = 0;                        // from "subject<N>"
  std::vector<std::string> object_types;  // object k (1-based in the file) at index k-1
};

struct LabeledInterval {
  std::string id;
  int start_frame = 0, end_frame = 0;     // inclusive
  std::string sub_activity;
  std::vector<std::string> affordances;   // per object, in object order
};

std::vector<ActivityLabel> read_activity_labels(const std::filesystem::path& file);
std::vector<ActivityLabel> parse_activity_labels(std::string_view text, const std::filesystem::path& name);
std::string format_activity_labels(const std::vector<ActivityLabel>& labels);
void write_activity_labels(const std::vector<ActivityLabel>& labels, const std::filesystem::path& file);

std::vector<LabeledInterval> read_labeling(const std::filesystem::path& file);
std::vector<LabeledInterval> parse_labeling(std::string_view text, const std::filesystem::path& name);
std::string format_labeling(const std::vector<LabeledInterval>& intervals);
void write_labeling(const std::vector<LabeledInterval>& intervals, const std::filesystem::path& file);

// The 10-digit check the original code makes on video ids.
bool is_video_id(std::string_view id);
// ParseError at `at` (field "id") unless `id` is a video id.
void require_video_id(std::string_view id, const TextPosition& at);

}  // namespace afford::raw
