// `afford perception-eval`: the paper's tracking table (the share of frames whose tracked box
// overlaps the reference box by >= 40 / 20 / 10 %) for tabletop-only, tracking-only and the
// combined method, per object and overall, on recordings with RGB-D frames.
#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "afford_perception/perceive_video.hpp"
#include "afford_perception/tracking_eval.hpp"
#include "verbs/guarded.hpp"
#include "verbs/perception_args.hpp"

namespace perception_eval_verb {

using namespace afford;
namespace fs = std::filesystem;

struct Args {
  std::string recordings;
  std::vector<std::string> modes = {"tabletop", "tracking", "combined"};
  cli::PerceptionArgs perception;
  int max_videos = -1;
  bool quiet = false;
  bool misses = false;
};

std::string miss_row(const std::string& name, const perception::MissCounts& m, int frames) {
  auto pct = [&](int n) { return frames ? 100.0 * n / frames : 0.0; };
  std::ostringstream s;
  s << "  " << std::left << std::setw(26) << name << std::right << std::fixed << std::setprecision(1);
  for (int n : {m.not_visible, m.no_track, m.wrong_object, m.too_big, m.too_small, m.off, m.occluded, m.lost})
    s << std::setw(8) << pct(n);
  s << "\n";
  return s.str();
}

std::string row(const std::string& name, const perception::OverlapCounts& c) {
  auto pct = [&](int n) { return c.frames ? 100.0 * n / c.frames : 0.0; };
  std::ostringstream s;
  s << "  " << std::left << std::setw(26) << name << std::right << std::fixed << std::setprecision(1) << std::setw(8)
    << pct(c.at40) << std::setw(8) << pct(c.at20) << std::setw(8) << pct(c.at10) << std::setw(9) << c.frames << "\n";
  return s.str();
}

void run(const Args& a) {
  cli::guarded([&] {
    auto entries = raw::find_recordings(a.recordings);
    std::vector<raw::RecordingEntry> with_rgbd;
    for (const auto& e : entries)
      if (fs::exists(raw::rgbd_text_path(e.folder, e.label.id)) || fs::is_directory(e.folder / e.label.id)) with_rgbd.push_back(e);
    if (a.max_videos >= 0 && static_cast<int>(with_rgbd.size()) > a.max_videos) with_rgbd.resize(static_cast<std::size_t>(a.max_videos));
    if (with_rgbd.empty()) throw cli::ExitError{1, a.recordings + ": no recording with RGB-D frames"};
    const auto detector = a.perception.load_detector();
    bool truth = true;
    std::ostringstream report;
    for (const std::string& mode : a.modes) {
      const auto options = a.perception.options(mode);
      perception::OverlapCounts all;
      std::map<std::string, perception::OverlapCounts> per_type;
      perception::MissCounts all_misses;
      std::map<std::string, perception::MissCounts> misses;
      double seconds = 0;
      std::size_t frames = 0;
      for (const auto& e : with_rgbd) {
        const auto v = perception::perceive_video(e, options, detector);
        seconds += v.seconds;
        frames += v.frames.size();
        const auto tracked = perception::object_tracks(v.frames, v.tracks);
        std::vector<raw::ObjectTrack> reference;
        for (std::size_t k = 0; k < e.label.object_types.size(); ++k) {
          const fs::path p = perception::reference_track_path(e.folder, e.label.id, static_cast<int>(k) + 1);
          truth = truth && p.filename().string().find("_truth") != std::string::npos;
          raw::ObjectTrack r = raw::read_object_track(p);
          // Only the frames perception saw (RGB-D may cover the first frames only).
          r.frames.erase(std::remove_if(r.frames.begin(), r.frames.end(),
                                        [&](const raw::ObjectFrame& f) { return f.frame > v.frames.back().frame; }),
                         r.frames.end());
          reference.push_back(std::move(r));
        }
        const auto match = perception::match_tracks(tracked, reference);
        for (std::size_t k = 0; k < reference.size(); ++k) {
          const raw::ObjectTrack* mine = match[k] < 0 ? nullptr : &tracked[static_cast<std::size_t>(match[k])];
          const auto c = perception::overlap_counts(mine ? *mine : raw::ObjectTrack{}, reference[k]);
          all += c;
          per_type[e.label.object_types[k]] += c;
          if (!a.misses) continue;
          std::vector<const raw::ObjectTrack*> others;
          for (std::size_t j = 0; j < reference.size(); ++j) if (j != k) others.push_back(&reference[j]);
          std::vector<int> lost;
          for (const auto& f : v.frames)
            for (const auto& o : f.objects)
              if (match[k] >= 0 && o.track_id == match[k] + 1 && o.lost != perception::LostReason::None) lost.push_back(f.frame);
          const auto m = perception::classify_misses(mine, reference[k], others, lost);
          all_misses += m;
          misses[e.label.object_types[k]] += m;
        }
        if (!a.quiet) std::cerr << "  " << mode << ": " << e.label.id << " (" << v.frames.size() << " frames, " << v.tracks << " tracks)\n";
      }
      report << mode << " (" << (frames / std::max(seconds, 1e-9)) << " fps in the Perceiver, one core):\n"
             << "  object                      >=40%   >=20%   >=10%   frames\n";
      for (const auto& [type, c] : per_type) report << row(type, c);
      report << row("all", all);
      if (a.misses) {
        report << "  misses at 40 %, % of the frames: hidden (no true box), no track, on the wrong object, box too big,\n"
                  "  too small, off to a side; and of those: during hand occlusion (>= 30 %), with the track lost\n"
               << "  " << std::left << std::setw(26) << "object" << std::right;
        for (const char* h : {"hidden", "notrack", "wrong", "big", "small", "off", "occl", "lost"}) report << std::setw(8) << h;
        report << "\n";
        for (const auto& [type, m] : misses) report << miss_row(type, m, per_type[type].frames);
        report << miss_row("all", all_misses, all.frames);
      }
    }
    std::cout << "tracking evaluation on " << with_rgbd.size() << " videos, reference: "
              << (truth ? "the simulator's true boxes (objects/<id>_obj<k>_truth.txt)" : "the annotated boxes <id>_obj<k>.txt")
              << ", interval " << a.perception.interval << ", delay " << a.perception.delay
              << (a.perception.fast ? ", fast tracker" : "") << ", seed " << a.perception.seed
              << (a.perception.no_hand_motion ? ", no hand motion" : "")
              << (a.perception.no_new_objects ? ", no new objects" : "") << (a.perception.plain_join ? ", plain join" : "")
              << (detector ? ", detectors of " + a.perception.detector : ", no detectors") << "\n"
              << report.str()
              << "paper (CAD-120, other data): tracking w/o detection 49.2 / 65.7 / 75.0 %, tracking + detection "
                 "53.5 / 69.4 / 77.8 %; goal here >= 90 % at 40 %\n";
  });
}

void add_perception_eval(CLI::App& root) {
  auto a = std::make_shared<Args>();
  auto* cmd = root.add_subcommand("perception-eval", "Tracking table: frames whose tracked box overlaps the true box by >= 40/20/10 %");
  cmd->footer(
      "Runs the Perceiver on every recording under RECORDINGS with RGB-D frames (e.g. from\n"
      "`afford simulate OUT --rgbd png`) in each --modes (tabletop: tabletop segmentation every\n"
      "frame, no tracking; tracking: tracking from the first frame's tabletop objects; combined:\n"
      "tracking + detections joined by the detection-track graph) and prints the share of frames\n"
      "whose box overlaps the reference by >= 40, 20 and 10 % (intersection over union), per object\n"
      "type and overall, beside the paper's table. The reference is the simulator's true boxes\n"
      "(objects/<id>_obj<k>_truth.txt) when present, else the annotation <id>_obj<k>.txt; each annotated\n"
      "object is scored against the track that overlaps it most (a missing one scores 0).");
  cmd->add_option("RECORDINGS", a->recordings, "recordings folder")->required();
  cmd->add_option("--modes", a->modes, "modes to run: tabletop, tracking, combined")->delimiter(',')->capture_default_str();
  a->perception.add_to(cmd, false);
  cmd->add_option("--max-videos", a->max_videos, "at most this many videos (-1: all)")->capture_default_str();
  cmd->add_flag("--quiet,-q", a->quiet, "no progress lines");
  cmd->add_flag("--misses", a->misses,
                "also why the frames below 40 % miss, per object type: not visible, no track, wrong object, box too big, "
                "too small, off to a side; and how many of them are during hand occlusion or with the track lost");
  cmd->callback([a] { run(*a); });
}

AFFORD_REGISTER_VERB("perception-eval", add_perception_eval);

}  // namespace perception_eval_verb
