// The dataset's own label files (data README "Label files"): labeling.txt
// (`id,start,end,sub_activity,aff_obj1,...`) and activityLabel.txt
// (`id,activity,subject,1:type,2:type,...`), with the quirks of the real files handled without
// losing a segment:
//  - consecutive segments with gaps or overlaps are kept as written, each reported in `notes`;
//  - activityLabel.txt has no END line (an END line is accepted and ends the file);
//  - the activity field holds short names (cereal, takeout, ...) or folder names;
//  - having_meal videos list one object; labeling.txt may hold more affordance columns than the
//    video has objects: the extra columns are kept (LabeledVideo::num_objects counts columns);
//  - "eatable" (no affmap index) becomes kUnlabeled and is counted in `eatable_count` and noted.
// Anything else unknown (a label, a subject, a line with too few fields) throws Error naming the
// file, the video, the line and the problem.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace afford::dataset {

struct LabeledSegment {
  int start_frame = 0;  // inclusive, as in the file
  int end_frame = 0;    // inclusive
  int sub_activity = -1;                     // 0-based (labels.hpp); never unknown here
  std::vector<int> affordances;              // per object column, 0-based, kUnlabeled for eatable
  std::vector<std::string> affordance_names; // as written, e.g. "eatable"
};

struct LabeledVideo {
  std::string id;                         // 10 digits
  int subject = 0;                        // 1, 3, 4, 5 (from "subjectN")
  int activity = -1;                      // 0-based, kActivityNames order
  std::string activity_name;              // as written (short name)
  std::vector<std::string> object_types;  // activityLabel.txt objects, slot order
  std::vector<LabeledSegment> segments;   // file order
  int num_objects() const;                // max(object_types, affordance columns)
};

struct LabelSet {
  std::vector<LabeledVideo> videos;  // in the order first seen
  std::vector<std::string> notes;    // quirks found and how they were handled, one line each
  int eatable_count = 0;             // object-segments labelled "eatable" (mapped to kUnlabeled)
  int gap_count = 0;                 // consecutive segments with frames left out between them
  int overlap_count = 0;             // consecutive segments sharing frames
  const LabeledVideo* find(const std::string& id) const;
  std::size_t num_segments() const;
};

// One activity folder: its activityLabel.txt and labeling.txt (either may be given; the other is
// looked up beside it). Appends to `into`.
void read_label_folder(const std::filesystem::path& folder, LabelSet& into);

// activityLabel.txt alone / labeling.txt alone (the latter needs the videos to exist in `into`
// unless `create_missing`, then a video seen only in labeling.txt is added and noted).
void read_activity_labels(const std::filesystem::path& activity_label_txt, LabelSet& into);
void read_labeling(const std::filesystem::path& labeling_txt, LabelSet& into,
                   bool create_missing = true);

// The annotations tree: every <root>/Subject*_annotations/<activity>/ folder, or a single folder.
LabelSet read_label_files(const std::filesystem::path& annotations_root);

}  // namespace afford::dataset
