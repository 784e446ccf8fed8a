// Finding the recordings of a CAD-120 style tree: every folder holding an activityLabel.txt (the
// dataset's Subject<N>_annotations/<activity>/ folders, or a single activity folder), and in it
// the videos that activityLabel.txt lists, with their labeling.txt intervals.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "afford_raw/label_files.hpp"

namespace afford::raw {

struct RecordingEntry {
  std::filesystem::path folder;           // the activity folder holding <id>.txt etc.
  ActivityLabel label;                    // its activityLabel.txt line
  std::vector<LabeledInterval> intervals; // its labeling.txt lines (may be empty)
};

// All videos under `root`, sorted by id; ParseError for unreadable label files, a video listed
// twice, or a labeling.txt line for a video activityLabel.txt does not list.
std::vector<RecordingEntry> find_recordings(const std::filesystem::path& root);

}  // namespace afford::raw
