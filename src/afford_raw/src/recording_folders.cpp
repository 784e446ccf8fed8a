#include "afford_raw/recording_folders.hpp"

#include <algorithm>

#include "afford_raw/parse_error.hpp"

namespace afford::raw {

namespace fs = std::filesystem;

std::vector<RecordingEntry> find_recordings(const fs::path& root) {
  if (!fs::exists(root)) throw ParseError(root, 0, "", "no such folder");
  std::vector<fs::path> folders;
  if (fs::exists(root / "activityLabel.txt")) folders.push_back(root);
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it)
    if (it->is_directory() && fs::exists(it->path() / "activityLabel.txt")) folders.push_back(it->path());
  std::sort(folders.begin(), folders.end());
  folders.erase(std::unique(folders.begin(), folders.end()), folders.end());
  std::map<std::string, RecordingEntry> by_id;
  for (const auto& f : folders) {
    std::vector<std::string> here;
    for (auto& a : read_activity_labels(f / "activityLabel.txt")) {
      if (by_id.count(a.id))
        throw ParseError(f / "activityLabel.txt", 0, "id", "video " + a.id + " also listed in " +
                         by_id[a.id].folder.string());
      here.push_back(a.id);
      by_id[a.id] = {f, a, {}};
    }
    if (!fs::exists(f / "labeling.txt")) continue;
    for (auto& l : read_labeling(f / "labeling.txt")) {
      if (std::find(here.begin(), here.end(), l.id) == here.end())
        throw ParseError(f / "labeling.txt", 0, "id", "video " + l.id + " is not in this folder's activityLabel.txt");
      by_id[l.id].intervals.push_back(l);
    }
  }
  std::vector<RecordingEntry> out;
  for (auto& [id, e] : by_id) out.push_back(std::move(e));
  return out;
}

}  // namespace afford::raw
