// labeling.txt / activityLabel.txt readers (label_files.hpp). The quirks of the real files are
// handled and reported in LabelSet::notes; nothing is dropped: a segment with gaps or overlaps
// keeps its frames as written, an "eatable" object keeps its column (as kUnlabeled).
#include "afford_dataset/label_files.hpp"

#include <algorithm>
#include <fstream>
#include <map>

#include "afford_dataset/error.hpp"
#include "afford_dataset/labels.hpp"
#include "afford_dataset/video.hpp"
#include "text_util.hpp"

namespace afford::dataset {
namespace fs = std::filesystem;
using detail::split_fields;
using detail::trim;

int LabeledVideo::num_objects() const {
  std::size_t n = object_types.size();
  for (const auto& s : segments) n = std::max(n, s.affordances.size());
  return static_cast<int>(n);
}

const LabeledVideo* LabelSet::find(const std::string& id) const {
  for (const auto& v : videos) if (v.id == id) return &v;
  return nullptr;
}

std::size_t LabelSet::num_segments() const {
  std::size_t n = 0;
  for (const auto& v : videos) n += v.segments.size();
  return n;
}

namespace {

struct LineReader {
  std::string file;
  std::ifstream in;
  int line_no = 0;

  explicit LineReader(const fs::path& p) : file(p.string()), in(p) {
    if (!in) throw Error(file, "", "cannot open the file");
  }
  // Next non-empty line; false at the end or at an END line.
  bool next(std::string& line) {
    while (std::getline(in, line)) {
      ++line_no;
      const auto t = trim(line);
      if (t.empty()) continue;
      if (t == "END") return false;
      line = std::string(t);
      return true;
    }
    return false;
  }
  [[noreturn]] void fail(const std::string& video, const std::string& problem) const {
    throw Error(file, video, "line " + std::to_string(line_no) + ": " + problem);
  }
};

LabeledVideo* find_mut(LabelSet& set, const std::string& id) {
  for (auto& v : set.videos) if (v.id == id) return &v;
  return nullptr;
}

int subject_number(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (s.rfind("subject", 0) == 0) s = s.substr(7);
  int n = 0;
  return detail::parse_int(s, n) && n > 0 ? n : 0;
}

}  // namespace

void read_activity_labels(const fs::path& file, LabelSet& into) {
  LineReader r(file);
  std::string line;
  while (r.next(line)) {
    const auto f = split_fields(line);
    if (f.size() < 3) r.fail(f.empty() ? "" : f[0], "expected id,activity,subject,1:object,...; got '" + line + "'");
    LabeledVideo v;
    v.id = f[0];
    if (!detail::is_video_id(v.id)) r.fail("", "'" + v.id + "' is not a 10-digit video id");
    v.activity_name = f[1];
    const auto a = activity_index(f[1]);
    if (!a) r.fail(v.id, "unknown activity '" + f[1] + "'");
    v.activity = *a;
    v.subject = subject_number(f[2]);
    if (!v.subject) r.fail(v.id, "'" + f[2] + "' is not a subject (subjectN)");
    for (std::size_t k = 3; k < f.size(); ++k) {
      const auto colon = f[k].find(':');
      int slot = 0;
      if (colon == std::string::npos || !detail::parse_int(f[k].substr(0, colon), slot) ||
          slot != static_cast<int>(k - 2))
        r.fail(v.id, "object field '" + f[k] + "' is not '" + std::to_string(k - 2) + ":type'");
      v.object_types.push_back(std::string(trim(f[k].substr(colon + 1))));
    }
    if (LabeledVideo* old = find_mut(into, v.id)) {
      if (old->activity != v.activity || old->subject != v.subject ||
          (!old->object_types.empty() && old->object_types != v.object_types))
        r.fail(v.id, "listed again with a different activity, subject or objects");
      old->activity_name = v.activity_name;
      old->object_types = v.object_types;
      into.notes.push_back(r.file + ": video " + v.id + " listed again (same labels), kept once");
      continue;
    }
    into.videos.push_back(std::move(v));
  }
}

void read_labeling(const fs::path& file, LabelSet& into, bool create_missing) {
  LineReader r(file);
  std::string line;
  std::map<std::string, int> eatable_here;
  while (r.next(line)) {
    const auto f = split_fields(line);
    if (f.size() < 4) r.fail(f.empty() ? "" : f[0], "expected id,start,end,sub_activity,affordances...; got '" + line + "'");
    const std::string& id = f[0];
    if (!detail::is_video_id(id)) r.fail("", "'" + id + "' is not a 10-digit video id");
    LabeledSegment s;
    if (!detail::parse_int(f[1], s.start_frame) || !detail::parse_int(f[2], s.end_frame) || s.start_frame < 0)
      r.fail(id, "frames '" + f[1] + "," + f[2] + "' are not frame numbers");
    if (s.end_frame < s.start_frame)
      r.fail(id, "segment ends (frame " + f[2] + ") before it starts (frame " + f[1] + ")");
    const auto sub = sub_activity_index(f[3]);
    if (!sub) r.fail(id, "unknown sub-activity '" + f[3] + "'");
    s.sub_activity = *sub;
    for (std::size_t k = 4; k < f.size(); ++k) {
      s.affordance_names.push_back(f[k]);
      if (f[k] == kEatable) {
        s.affordances.push_back(kUnlabeled);
        ++into.eatable_count;
        ++eatable_here[id];
        continue;
      }
      const auto a = affordance_index(f[k]);
      if (!a) r.fail(id, "unknown affordance '" + f[k] + "' for object " + std::to_string(k - 3));
      s.affordances.push_back(*a);
    }
    LabeledVideo* v = find_mut(into, id);
    if (!v) {
      if (!create_missing) r.fail(id, "video not in activityLabel.txt");
      into.videos.push_back(LabeledVideo{});
      v = &into.videos.back();
      v->id = id;
      into.notes.push_back(r.file + ": video " + id + " has segments but no activityLabel.txt line");
    }
    if (!v->segments.empty()) {
      const LabeledSegment& prev = v->segments.back();
      const std::string where = r.file + ": video " + id + " segment " + std::to_string(v->segments.size() + 1);
      if (s.start_frame > prev.end_frame + 1) {
        ++into.gap_count;
        into.notes.push_back(where + " starts at frame " + std::to_string(s.start_frame) + ", frames " +
                             std::to_string(prev.end_frame + 1) + ".." + std::to_string(s.start_frame - 1) +
                             " are in no segment (kept as written)");
      } else if (s.start_frame <= prev.end_frame) {
        ++into.overlap_count;
        into.notes.push_back(where + " starts at frame " + std::to_string(s.start_frame) +
                             ", inside the previous segment (ends " + std::to_string(prev.end_frame) +
                             "; kept as written)");
      }
    }
    v->segments.push_back(std::move(s));
  }
  for (const auto& [id, n] : eatable_here)
    into.notes.push_back(r.file + ": video " + id + ": " + std::to_string(n) +
                         " object-segments labelled 'eatable' (no affmap index) read as unlabelled");
}

void read_label_folder(const fs::path& folder_or_file, LabelSet& into) {
  const fs::path folder = fs::is_directory(folder_or_file) ? folder_or_file : folder_or_file.parent_path();
  const fs::path act = folder / "activityLabel.txt", lab = folder / "labeling.txt";
  const bool has_act = fs::is_regular_file(act), has_lab = fs::is_regular_file(lab);
  if (!has_act && !has_lab) throw Error(folder.string(), "", "holds neither activityLabel.txt nor labeling.txt");
  std::vector<std::string> before;
  for (const auto& v : into.videos) before.push_back(v.id);
  if (has_act) read_activity_labels(act, into);
  else into.notes.push_back(folder.string() + ": no activityLabel.txt (activities and objects unknown)");
  if (has_lab) read_labeling(lab, into, true);
  else into.notes.push_back(folder.string() + ": no labeling.txt (no segments)");
  for (const auto& v : into.videos)
    if (v.segments.empty() && std::find(before.begin(), before.end(), v.id) == before.end())
      into.notes.push_back(folder.string() + ": video " + v.id + " has no segment in labeling.txt");
  // Fewer affordance columns than objects: pad, so every object has a label slot.
  for (auto& v : into.videos)
    for (auto& s : v.segments)
      if (s.affordances.size() < v.object_types.size()) {
        into.notes.push_back(folder.string() + ": video " + v.id + ": a segment labels " +
                             std::to_string(s.affordances.size()) + " of " + std::to_string(v.object_types.size()) +
                             " objects; the rest read as unlabelled");
        s.affordances.resize(v.object_types.size(), kUnlabeled);
        s.affordance_names.resize(v.object_types.size(), "");
      }
}

LabelSet read_label_files(const fs::path& root) {
  LabelSet set;
  if (!fs::exists(root)) throw Error(root.string(), "", "no such file or folder");
  if (!fs::is_directory(root) || fs::exists(root / "labeling.txt") || fs::exists(root / "activityLabel.txt")) {
    read_label_folder(root, set);
    return set;
  }
  std::vector<fs::path> folders;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_directory() && (fs::exists(e.path() / "labeling.txt") || fs::exists(e.path() / "activityLabel.txt")))
      folders.push_back(e.path());
  if (folders.empty()) throw Error(root.string(), "", "no folder below holds labeling.txt or activityLabel.txt");
  std::sort(folders.begin(), folders.end());
  for (const auto& f : folders) read_label_folder(f, set);
  return set;
}

}  // namespace afford::dataset
