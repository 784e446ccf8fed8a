#include "afford_features/pipeline.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

#include "afford_dataset/body_units.hpp"
#include "afford_dataset/hand_frame.hpp"
#include "afford_dataset/mat_file.hpp"
#include "afford_dataset/text_format.hpp"
#include "afford_raw/parse_error.hpp"

namespace afford::features {

namespace fs = std::filesystem;

std::map<std::string, LabeledSegmentation> read_segmentation_folder(const fs::path& dir) {
  const fs::path sampled_file = dir / "Segmentation_sampled.txt", label_file = dir / "Segmentation_labeling.txt";
  std::map<std::string, LabeledSegmentation> out;
  for (auto& v : raw::read_segmentation(sampled_file)) out[v.id].sampled = std::move(v.segments);
  for (auto& l : raw::read_segment_labels(label_file)) {
    auto it = out.find(l.id);
    if (it == out.end()) throw raw::ParseError(label_file, 0, "id", "video " + l.id + " is not in " + sampled_file.string());
    if (l.segment != static_cast<int>(it->second.labels.size()) + 1)
      throw raw::ParseError(label_file, 0, "seg", "video " + l.id + ": segments must be listed 1, 2, ... (got " +
                            std::to_string(l.segment) + ")");
    it->second.labels.push_back(std::move(l));
  }
  for (auto& [id, s] : out) {
    // The original tools append a one-frame dummy segment without a label; drop it.
    if (s.sampled.size() == s.labels.size() + 1 && s.sampled.back().size() == 1) s.sampled.pop_back();
    if (s.sampled.size() != s.labels.size())
      throw raw::ParseError(label_file, 0, "", "video " + id + ": " + std::to_string(s.labels.size()) +
                            " labelled segments for " + std::to_string(s.sampled.size()) + " sampled segments");
  }
  return out;
}

namespace {
struct Item {
  raw::RecordingEntry entry;
  VideoRaw raw;
  std::vector<raw::SegmentLabel> labels;
  std::vector<double> occlusion;
};

void write_folder(const std::vector<Item>& items, const std::vector<const Item*>& fit_on, const BinStumps* given,
                  const FeaturizeOptions& o, const fs::path& folder, FeaturizeResult& res) {
  std::vector<const VideoRaw*> rows;
  for (const auto* i : fit_on) rows.push_back(&i->raw);
  const BinStumps stumps = given ? *given : fit_bin_stumps(rows);
  dataset::Dataset ds;
  if (o.features.body_pose_quaternions) ds.layout.sub_activity_node = kSkeletonRawWithPose * kBins;
  if (stumps.skeleton.size() * kBins != static_cast<std::size_t>(ds.layout.sub_activity_node))
    throw std::invalid_argument("the bin stumps have " + std::to_string(stumps.skeleton.size()) +
                                " sub-activity rows; the features have " + std::to_string(ds.layout.sub_activity_node / kBins));
  ds.source = folder.string();
  for (const auto& i : items) {
    ds.videos.push_back(build_video(i.entry, i.raw, i.labels, stumps, ds.layout, res.notes));
    ds.videos.back().occlusion = i.occlusion;
  }
  fs::create_directories(folder);
  write_bin_stumps(stumps, folder);
  dataset::write_hand_frame(folder, o.features.canonical_hand);  // the model folder records both
  dataset::write_body_units(folder, o.features.canonical_body);
  dataset::write_mat(ds, folder / "CAD120.mat");
  if (o.text_format) dataset::write_text_format(ds, folder / "text");
  res.written.push_back(folder / "CAD120.mat");
}
}  // namespace

FeaturizeResult featurize(const fs::path& recordings, const fs::path& segmentation, const fs::path& out,
                          const FeaturizeOptions& o, const std::function<void(const std::string&)>& progress) {
  const auto entries = raw::find_recordings(recordings);
  const auto segs = read_segmentation_folder(segmentation);
  FeaturizeResult res;
  std::vector<Item> items;
  for (const auto& e : entries) {
    const auto it = segs.find(e.label.id);
    if (it == segs.end()) {
      res.notes.push_back("video " + e.label.id + " has no segmentation in " + segmentation.string() + ": skipped");
      continue;
    }
    if (it->second.sampled.empty()) {
      res.notes.push_back("video " + e.label.id + " has no labelled segment: skipped");
      continue;
    }
    const Recording rec = load_recording(e);
    Item item{e, video_features(rec, it->second.sampled, o.features), it->second.labels, occlusion_chunks(rec)};
    res.segments += static_cast<int>(item.raw.segments.size());
    auto& [mirrored, segments] = res.mirrored[e.label.subject];
    mirrored += static_cast<int>(std::count(item.raw.mirrored.begin(), item.raw.mirrored.end(), true));
    segments += static_cast<int>(item.raw.segments.size());
    items.push_back(std::move(item));
    if (progress) progress(e.label.id);
  }
  res.videos = static_cast<int>(items.size());
  if (items.empty()) throw std::invalid_argument("no video of " + recordings.string() + " has a segmentation in " + segmentation.string());

  std::vector<const Item*> all;
  for (const auto& i : items) all.push_back(&i);
  switch (o.fit) {
    case StumpFit::AllVideos:
      res.notes.push_back("bin thresholds fitted on every video, test subjects included (the original's leakage)");
      write_folder(items, all, nullptr, o, out, res);
      break;
    case StumpFit::Given: {
      const BinStumps given = read_bin_stumps(o.stumps);
      write_folder(items, all, &given, o, out, res);
      break;
    }
    case StumpFit::TrainingSubjects: {
      std::set<int> subjects;
      for (const auto& i : items) subjects.insert(i.entry.label.subject);
      if (o.test_subject != 0 && !subjects.count(o.test_subject))
        throw std::invalid_argument("test subject " + std::to_string(o.test_subject) + " has no video");
      if (subjects.size() < 2) throw std::invalid_argument("fitting on training subjects needs videos of at least 2 subjects");
      int k = 0;
      for (int s : subjects) {
        ++k;
        if (o.test_subject != 0 && s != o.test_subject) continue;
        std::vector<const Item*> train;
        for (const auto* i : all) if (i->entry.label.subject != s) train.push_back(i);
        write_folder(items, train, nullptr, o, o.test_subject ? out : out / ("fold" + std::to_string(k)), res);
      }
      break;
    }
  }
  return res;
}

}  // namespace afford::features
