#include "afford_segmentation/segment_recordings.hpp"

#include "afford_raw/recording_folders.hpp"
#include "afford_raw/segmentation_files.hpp"

namespace afford::segmentation {

namespace fs = std::filesystem;

SegmentResult segment_recordings(const fs::path& recordings, const fs::path& out, const SegmentOptions& o,
                                 const std::function<void(const std::string&)>& progress) {
  SegmentResult r;
  std::vector<raw::VideoSegmentation> raw_records, sampled_records;
  std::vector<raw::SegmentLabel> labels;
  for (const auto& e : raw::find_recordings(recordings)) {
    Segments segs;
    if (o.method == Method::GroundTruth) {
      segs = ground_truth_segmentation(e.intervals);
    } else {
      const raw::Skeleton sk = raw::read_skeleton(e.folder / (e.label.id + ".txt"));
      if (o.method == Method::Graph) {
        segs = graph_segmentation(sk, o.graph);
      } else {
        std::vector<int> frames;
        for (const auto& f : sk.frames) frames.push_back(f.frame);
        segs = uniform_segmentation(frames, o.uniform_size, o.uniform_offset);
      }
    }
    const auto sampled = merge_and_sample(segs, e.intervals, o.merge);
    if (sampled.empty()) continue;  // no labelled frame at all: nothing to learn from
    raw_records.push_back(to_segmentation_record(e.label.id, segs));
    sampled_records.push_back(to_sampled_record(e.label.id, sampled));
    const auto l = to_label_records(e.label.id, sampled);
    labels.insert(labels.end(), l.begin(), l.end());
    ++r.videos;
    r.raw_segments += static_cast<int>(segs.size());
    r.segments += static_cast<int>(sampled.size());
    if (progress) progress(e.label.id);
  }
  fs::create_directories(out);
  raw::write_segmentation(raw_records, out / "Segmentation.txt");
  raw::write_segmentation(sampled_records, out / "Segmentation_sampled.txt");
  raw::write_segment_labels(labels, out / "Segmentation_labeling.txt");
  return r;
}

}  // namespace afford::segmentation
