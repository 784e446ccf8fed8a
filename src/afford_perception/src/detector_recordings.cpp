#include "afford_perception/detector_recordings.hpp"

#include <algorithm>
#include <ctime>
#include <regex>
#include <set>

#include "afford_raw/camera.hpp"
#include "afford_raw/global_transform.hpp"
#include "afford_raw/object_track.hpp"
#include "afford_raw/parse_error.hpp"
#include "afford_raw/recording_folders.hpp"
#include "afford_raw/skeleton.hpp"

namespace afford::perception {

namespace fs = std::filesystem;

namespace {

// Process CPU time: the time on one core, whatever else the machine runs.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

struct BoxSource {
  raw::ObjectTrack track;
  bool truth = false;
};

std::vector<LabelledBox> boxes_at(const std::vector<BoxSource>& sources, const std::vector<std::string>& types, int frame,
                                  const RecordingFrames& w) {
  std::vector<LabelledBox> out;
  for (std::size_t k = 0; k < sources.size(); ++k) {
    const int i = sources[k].track.index_of(frame);
    if (i < 0) continue;
    const auto& f = sources[k].track.frames[i];
    if (sources[k].truth) {
      const double visible = f.transform[0], unoccluded = f.transform[1];
      if (visible < w.min_visible_pixels || (unoccluded > 0 && 1 - visible / unoccluded > w.max_hand_occlusion)) continue;
    } else if (f.box[2] <= f.box[0] || f.box[3] <= f.box[1]) {
      continue;
    }
    out.push_back({types[k], {f.box[0], f.box[1], f.box[2], f.box[3]}});
  }
  return out;
}

}  // namespace

int for_each_labelled_frame(const fs::path& root, const RecordingFrames& w,
                            const std::function<void(const LabelledFrame&)>& on_frame) {
  if (w.every < 1) throw std::invalid_argument("frame step must be >= 1");
  int frames = 0, videos_with_rgbd = 0;
  for (const auto& e : raw::find_recordings(root)) {
    const auto& label = e.label;
    if (!w.subjects.empty() && std::find(w.subjects.begin(), w.subjects.end(), label.subject) == w.subjects.end()) continue;
    const fs::path text = raw::rgbd_text_path(e.folder, label.id), pngs = e.folder / label.id;
    const bool has_text = fs::exists(text), has_png = fs::is_directory(pngs);
    if (!has_text && !has_png) continue;
    ++videos_with_rgbd;
    const raw::Skeleton skeleton = raw::read_skeleton(e.folder / (label.id + ".txt"));
    const fs::path gt = raw::global_transform_path(e.folder, label.id);
    const Eigen::Matrix4d t = fs::exists(gt) ? raw::read_global_transform(gt) : Eigen::Matrix4d::Identity();
    std::vector<BoxSource> sources;
    for (std::size_t k = 0; k < label.object_types.size(); ++k) {
      const int n = static_cast<int>(k) + 1;
      const fs::path truth = raw::truth_track_path(e.folder, label.id, n);
      if (fs::exists(truth)) sources.push_back({raw::read_object_track(truth), true});
      else sources.push_back({raw::read_object_track(raw::object_track_path(e.folder, label.id, n)), false});
    }
    auto process = [&](const raw::RgbdFrame& f) {
      LabelledFrame lf;
      lf.video_id = label.id;
      lf.rgbd = &f;
      lf.camera_to_world = t;
      const int si = skeleton.index_of(f.frame);
      lf.skeleton = si >= 0 ? &skeleton.frames[si] : nullptr;
      lf.objects = boxes_at(sources, label.object_types, f.frame, w);
      on_frame(lf);
      ++frames;
    };
    if (has_text) {
      raw::RgbdTextReader reader(text);
      raw::RgbdFrame f;
      for (int i = 0; reader.next(f); ++i)
        if (i % w.every == 0) process(f);
    } else {
      std::set<int> numbers;
      const std::regex name(R"(RGB_(\d+)\.png)");
      for (const auto& p : fs::directory_iterator(pngs)) {
        std::smatch m;
        const std::string file = p.path().filename().string();
        if (std::regex_match(file, m, name)) numbers.insert(std::stoi(m[1]));
      }
      int i = 0;
      for (int n : numbers)
        if (i++ % w.every == 0) process(raw::read_png_pair(pngs, n));
    }
  }
  if (videos_with_rgbd == 0)
    throw raw::ParseError(root, 0, "", "no recording of the chosen subjects has RGB-D frames (<id>_rgbd.txt or "
                                       "<id>/RGB_<f>.png; afford simulate --rgbd png writes them)");
  return frames;
}

DetectorModel train_detector(const fs::path& root, const RecordingFrames& w, const TrainerOptions& to,
                             const DetectorOptions& d, const std::function<void(const std::string&)>& progress) {
  DetectorTrainer trainer(to, d);
  std::string last;
  const int frames = for_each_labelled_frame(root, w, [&](const LabelledFrame& f) {
    trainer.add_frame(*f.rgbd, f.camera_to_world, f.skeleton, f.objects);
    if (progress && f.video_id != last) {
      last = f.video_id;
      progress("video " + f.video_id + ": " + std::to_string(trainer.positives()) + " object and " +
               std::to_string(trainer.negatives()) + " background samples so far");
    }
  });
  if (progress) progress(std::to_string(frames) + " frames; training " + std::to_string(trainer.positives()) +
                         " object and " + std::to_string(trainer.negatives()) + " background samples");
  return trainer.train([&](const std::string& cls) {
    if (progress) progress("SVM for " + cls);
  });
}

DetectionScores evaluate_detector(const DetectorModel& model, const fs::path& root, const RecordingFrames& w, double iou,
                                  bool use_skeleton, const DetectorOptions& d,
                                  const std::function<void(const std::string&)>& progress) {
  DetectionScores scores;
  scores.classes = model.classes();
  scores.counts.assign(scores.classes.size(), {});
  std::string last;
  for_each_labelled_frame(root, w, [&](const LabelledFrame& f) {
    const raw::SkeletonFrame* s = use_skeleton ? f.skeleton : nullptr;
    const double start = cpu_seconds();
    const DetectionResult r = detect(model, *f.rgbd, f.camera_to_world, s, d);
    scores.seconds += cpu_seconds() - start;
    std::vector<LabelledBox> targets = f.objects;
    if (s && !r.whole_table) {  // only objects near a hand are searched: only they count
      std::vector<LabelledBox> near;
      for (const auto& box : targets)
        for (const auto& c : r.tabletop.objects)
          if (overlap(c.image_box, box.box) > 0.3) {
            // The candidate that detection would search: close enough to a hand.
            bool close = false;
            for (int j : {raw::kLeftHand, raw::kRightHand}) {
              if (s->joints[j].position_confidence <= 0) continue;
              const Eigen::Vector3d h = raw::joint_to_world(f.camera_to_world, s->joints[j].position);
              close = close || (c.world_box.min - h).cwiseMax(h - c.world_box.max).cwiseMax(0.0).norm() <= d.hand_radius_mm;
            }
            if (close) { near.push_back(box); break; }
          }
      targets = near;
    }
    score_detections(r.detections, targets, iou, scores);
    if (progress && f.video_id != last) {
      last = f.video_id;
      progress("video " + f.video_id);
    }
  });
  return scores;
}

}  // namespace afford::perception
