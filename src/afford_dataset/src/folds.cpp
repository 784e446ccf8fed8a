// fold{k}.txt / cvfold{k}.txt (folds.hpp): the authors' lists of video-file paths, one subject
// per k. Ids are the file names' stems; the paths themselves are of the authors' machine.
#include "afford_dataset/folds.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>

#include "afford_dataset/error.hpp"
#include "text_util.hpp"

namespace afford::dataset {
namespace fs = std::filesystem;

std::vector<std::string> Fold::test() const {
  std::vector<std::string> t = fold;
  t.insert(t.end(), cvfold.begin(), cvfold.end());
  return t;
}

std::vector<std::string> Folds::all_ids() const {
  std::vector<std::string> ids;
  for (const auto& f : folds) {
    const auto t = f.test();
    ids.insert(ids.end(), t.begin(), t.end());
  }
  return ids;
}

bool Folds::contains(const std::string& id) const {
  const auto ids = all_ids();
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

std::vector<std::string> Folds::left_out(const Dataset& ds) const {
  std::vector<std::string> out;
  for (const auto& v : ds.videos) if (!contains(v.id)) out.push_back(v.id);
  return out;
}

namespace {

std::vector<std::string> read_list(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw Error(p.string(), "", "cannot open the fold list");
  std::vector<std::string> ids;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const auto t = detail::trim(line);
    if (t.empty()) continue;
    const std::string id = fs::path(std::string(t)).stem().string();
    if (!detail::is_video_id(id))
      throw Error(p.string(), "", "line " + std::to_string(n) + ": '" + std::string(t) + "' does not name a <10-digit id>.txt file");
    ids.push_back(id);
  }
  if (ids.empty()) throw Error(p.string(), "", "the fold list is empty");
  return ids;
}

}  // namespace

Folds read_folds(const fs::path& dir) {
  Folds f;
  std::map<std::string, std::string> where;  // id -> list file
  for (int k = 0; k < 4; ++k) {
    Fold& fold = f.folds[k];
    for (const bool cv : {false, true}) {
      const fs::path p = dir / ((cv ? "cvfold" : "fold") + std::to_string(k + 1) + ".txt");
      auto ids = read_list(p);
      for (const auto& id : ids) {
        const auto [it, fresh] = where.emplace(id, p.filename().string());
        if (!fresh) throw Error(p.string(), id, "also listed in " + it->second + ": a video belongs to one fold");
      }
      (cv ? fold.cvfold : fold.fold) = std::move(ids);
    }
  }
  for (int k = 0; k < 4; ++k)
    for (int o = 0; o < 4; ++o) {
      if (o == k) continue;
      auto& t = f.folds[k].train;
      t.insert(t.end(), f.folds[o].fold.begin(), f.folds[o].fold.end());
      auto& h = f.folds[k].held_out;
      h.insert(h.end(), f.folds[o].cvfold.begin(), f.folds[o].cvfold.end());
    }
  return f;
}

Folds read_folds(const fs::path& dir, const Dataset& ds) {
  Folds f = read_folds(dir);
  for (int k = 0; k < 4; ++k) {
    std::set<int> subjects;
    for (const auto& id : f.folds[k].test()) {
      const Video* v = ds.find(id);
      if (!v) {
        f.notes.push_back("fold " + std::to_string(k + 1) + ": video " + id + " is not in " + ds.source);
        continue;
      }
      if (v->subject) subjects.insert(v->subject);
    }
    if (subjects.size() > 1)
      throw Error((dir / ("fold" + std::to_string(k + 1) + ".txt")).string(), "",
                  "its videos belong to " + std::to_string(subjects.size()) + " subjects in " + ds.source +
                      "; a fold is one subject");
    if (subjects.empty()) f.notes.push_back("fold " + std::to_string(k + 1) + ": subject unknown");
    else f.folds[k].subject = *subjects.begin();
  }
  for (const auto& id : f.left_out(ds))
    f.notes.push_back("video " + id + " is in no fold: left out of the evaluation protocol");
  return f;
}

}  // namespace afford::dataset
