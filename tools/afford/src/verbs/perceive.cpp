// `afford perceive`: object tracks from the RGB-D frames of recordings (afford_perception's
// Perceiver), written as a recordings tree that the features stage and the tools read as they
// read annotations.
#include <filesystem>
#include <iostream>
#include <memory>
#include <set>

#include "afford_perception/perceive_video.hpp"
#include "afford_perception/tracking_eval.hpp"
#include "afford_raw/global_transform.hpp"
#include "afford_raw/parse_error.hpp"
#include "verbs/guarded.hpp"
#include "verbs/perception_args.hpp"

namespace perceive_verb {

using namespace afford;
namespace fs = std::filesystem;

struct Args {
  std::string recordings, out;
  cli::PerceptionArgs perception;
  bool quiet = false;
};

void run(const Args& a) {
  const auto options = a.perception.options();
  const auto detector = a.perception.load_detector();
  cli::guarded([&] {
    const fs::path root = fs::path(a.recordings);
    if (fs::exists(a.out) && fs::equivalent(a.out, root)) throw cli::ExitError{2, "--out must not be RECORDINGS itself"};
    const auto entries = raw::find_recordings(root);
    if (entries.empty()) throw cli::ExitError{1, a.recordings + ": no recordings (no activityLabel.txt below it)"};
    std::set<fs::path> folders;
    int videos = 0;
    for (const auto& e : entries) {
      const fs::path dir = fs::path(a.out) / fs::relative(e.folder, root);
      fs::create_directories(dir);
      if (folders.insert(dir).second)  // the folder's label files, once
        for (const char* f : {"activityLabel.txt", "labeling.txt"})
          if (fs::exists(e.folder / f)) fs::copy_file(e.folder / f, dir / f, fs::copy_options::overwrite_existing);
      for (const fs::path& f : {e.folder / (e.label.id + ".txt"), raw::global_transform_path(e.folder, e.label.id)})
        if (fs::exists(f)) fs::copy_file(f, dir / f.filename(), fs::copy_options::overwrite_existing);
      const auto v = perception::perceive_video(e, options, detector);
      // Object k of the annotation is the track overlapping its boxes most (the annotation gives
      // only the correspondence, so that labeling.txt's affordances name the right track).
      std::vector<raw::ObjectTrack> reference;
      for (std::size_t k = 0; k < e.label.object_types.size(); ++k) {
        const fs::path p = perception::reference_track_path(e.folder, e.label.id, static_cast<int>(k) + 1);
        reference.push_back(fs::exists(p) ? raw::read_object_track(p) : raw::ObjectTrack{});
      }
      std::vector<int> order = perception::match_tracks(perception::object_tracks(v.frames, v.tracks), reference);
      if (reference.empty()) order.clear();
      perception::write_perceived(v, dir, order);
      ++videos;
      if (!a.quiet)
        std::cerr << "  perceived " << e.label.id << ": " << v.frames.size() << " frames, " << v.tracks << " tracks, "
                  << (v.seconds > 0 ? v.frames.size() / v.seconds : 0.0) << " fps\n";
    }
    std::cout << "perceived " << videos << " videos (" << a.perception.mode << ", delay "
              << perception::Perceiver(options, nullptr, Eigen::Matrix4d::Identity()).delay_frames()
              << " frames); wrote " << a.out << "\n";
  });
}

void add_perceive(CLI::App& root) {
  auto a = std::make_shared<Args>();
  auto* cmd = root.add_subcommand("perceive", "Track the objects of recordings from their RGB-D frames");
  cmd->footer(
      "For every video under RECORDINGS with RGB-D frames (<id>_rgbd.txt or <id>/RGB_<f>.png +\n"
      "Depth_<f>.png): the table's objects start the tracks, a particle filter per object follows\n"
      "them, detections every --interval frames join them through the paper's detection-track\n"
      "graph, decided --delay frames later. Writes OUT as a recordings tree: <id>_obj<k>.txt (the\n"
      "tracked boxes), objects/<id>_obj<k>_centroids.txt, and copies of the skeleton, global\n"
      "transform and label files, so `afford featurize OUT ...` reads perception's tracks. Object k\n"
      "is the track that overlaps the annotated object k most, when there is an annotation.");
  cmd->add_option("RECORDINGS", a->recordings, "recordings folder")->required();
  cmd->add_option("--out,-o", a->out, "output folder")->required();
  a->perception.add_to(cmd);
  cmd->add_flag("--quiet,-q", a->quiet, "no progress lines");
  cmd->callback([a] { run(*a); });
}

AFFORD_REGISTER_VERB("perceive", add_perceive);

}  // namespace perceive_verb
