// `afford segment`: temporal segmentation of recordings (afford_segmentation).
#include <iostream>
#include <memory>

#include "afford_raw/parse_error.hpp"
#include "afford_segmentation/segment_recordings.hpp"
#include "verb_registry.hpp"

namespace segment_verb {

using namespace afford;

struct Args {
  std::string recordings, out, method = "gt", filter = "median", distance = "euclidean", pace_of = "recording";
  double k = 500;
  int size = 20, offset = 0, min_length = 4, cap = 50, test_subject = 0;
  double pace_reference = 0;
  bool released_code = false, shipped_sampling = false, quiet = false, follow_pace = false;
};

void run(const Args& a) {
  segmentation::SegmentOptions o;
  if (a.method == "gt") {
    o.method = segmentation::Method::GroundTruth;
  } else if (a.method == "uniform") {
    o.method = segmentation::Method::Uniform;
    if (a.size < 1 || a.offset < 0) throw cli::ExitError{2, "--size must be >= 1 and --offset >= 0"};
    o.uniform_size = a.size;   // they were checked and then dropped: every uniform run cut 20 frames
    o.uniform_offset = a.offset;
  } else if (a.method == "m1" || a.method == "m2") {
    o.method = segmentation::Method::Graph;
    const int m = a.method == "m1" ? 1 : 2;
    if (a.k <= 0) throw cli::ExitError{2, "--k must be > 0"};
    if (a.released_code) {
      o.graph = segmentation::GraphOptions::released_code(m, a.k);
    } else {
      o.graph.method = m;
      o.graph.k = a.k;
      if (a.filter == "median") o.graph.filter = segmentation::Filter::Median;
      else if (a.filter == "min") o.graph.filter = segmentation::Filter::SequentialMinimum;
      else if (a.filter == "none") o.graph.filter = segmentation::Filter::None;
      else throw cli::ExitError{2, "--filter must be median, min or none"};
      if (a.distance == "euclidean") o.graph.distance = segmentation::Distance::Euclidean;
      else if (a.distance == "squared") o.graph.distance = segmentation::Distance::Squared;
      else throw cli::ExitError{2, "--distance must be euclidean or squared"};
    }
    o.graph.max_segment_length = a.cap;
  } else {
    throw cli::ExitError{2, "--method must be gt, uniform, m1 or m2"};
  }
  if (a.follow_pace) {
    if (o.method == segmentation::Method::GroundTruth)
      throw cli::ExitError{2, "--follow-pace needs --method uniform, m1 or m2 (the ground truth has no lengths)"};
    if (a.pace_reference < 0 || a.test_subject < 0)
      throw cli::ExitError{2, "--pace-reference and --test-subject must be >= 0"};
    o.pace.follow = true;
    o.pace.reference = a.pace_reference;
    o.pace_test_subject = a.test_subject;
    try {
      o.pace_source = segmentation::parse_pace_source(a.pace_of);
    } catch (const std::invalid_argument&) {
      throw cli::ExitError{2, "--pace-of must be recording, person or earlier"};
    }
  } else if (a.pace_reference != 0 || a.test_subject != 0 || a.pace_of != "recording") {
    throw cli::ExitError{2, "--pace-reference, --test-subject and --pace-of go with --follow-pace"};
  }
  o.merge.min_length = a.min_length;
  o.merge.shipped_sampling = a.shipped_sampling;
  try {
    const auto r = segmentation::segment_recordings(a.recordings, a.out, o, [&](const std::string& id) {
      if (!a.quiet) std::cerr << "  segmented " << id << "\n";
    });
    std::cout << "segmented " << r.videos << " videos: " << r.raw_segments << " segments, " << r.segments
              << " after merging and dropping unlabelled ones; wrote " << a.out
              << "/Segmentation{,_labeling,_sampled}.txt";
    if (r.pace_reference > 0) std::cout << " and pace.txt (reference body pace " << r.pace_reference << " mm/frame)";
    std::cout << "\n";
  } catch (const raw::ParseError& e) {
    throw cli::ExitError{1, e.what()};
  } catch (const std::runtime_error& e) {
    throw cli::ExitError{1, e.what()};
  }
}

void add_segment(CLI::App& root) {
  auto a = std::make_shared<Args>();
  auto* cmd = root.add_subcommand("segment", "Temporally segment recordings: ground truth, uniform or graph-based (m1, m2)");
  cmd->footer(
      "Temporally segment CAD-120 recordings (every folder with an activityLabel.txt under\n"
      "RECORDINGS): ground truth (labeling.txt), uniform (--size, --offset) or graph-based\n"
      "(Felzenszwalb on the skeleton chain; m1: joint-position distance, m2: rate of change; --k).\n"
      "The graph method follows the paper by default (median filter, Euclidean distances, every\n"
      "frame); --released-code gives the authors' code (minimum filter, squared distances, last\n"
      "frame dropped). Segments are cut every 50 frames, short ones (< 4 frames) merged, labelled\n"
      "by the majority ground-truth interval and sampled as the authors' mergeAndSampleSegments.pl\n"
      "(without its dummy segment). Writes Segmentation.txt, Segmentation_labeling.txt and\n"
      "Segmentation_sampled.txt to --out.\n"
      "--follow-pace (beyond the paper): the uniform window and the graph cap are lengths at a\n"
      "reference pace, stretched to the person's pace so far (hand speed in body sizes per frame,\n"
      "afford_segmentation/paced_segmentation.hpp); the reference is --pace-reference, else the mean\n"
      "pace of the recordings of every subject but --test-subject (0: all). --pace-of person: each\n"
      "recording follows its subject's mean pace over all their recordings (skeletons only, no\n"
      "labels; offline that reads the test subject's unlabelled recordings). --pace-of earlier: the\n"
      "mean pace of the subject's recordings before this one (video id order), as a robot that met\n"
      "the person before knows it; a first recording keeps the lengths. Writes pace.txt too.");
  cmd->add_option("RECORDINGS", a->recordings, "recordings folder")->required();
  cmd->add_option("--out,-o", a->out, "output folder")->required();
  cmd->add_option("--method", a->method, "gt, uniform, m1 or m2")->capture_default_str();
  cmd->add_option("--k", a->k, "graph-based threshold constant k (the paper used 100, 500, 1000)")->capture_default_str();
  cmd->add_option("--size", a->size, "uniform segment size in frames")->capture_default_str();
  cmd->add_option("--offset", a->offset, "uniform: length of the first segment (0: none)")->capture_default_str();
  cmd->add_option("--filter", a->filter, "graph smoothing: median (paper), min (code), none")->capture_default_str();
  cmd->add_option("--distance", a->distance, "graph edge weights: euclidean (paper) or squared (code)")->capture_default_str();
  cmd->add_flag("--released-code", a->released_code, "graph-based exactly as the authors' code");
  cmd->add_option("--cap", a->cap, "cut graph segments every N frames (0: never)")->capture_default_str();
  cmd->add_option("--min-length", a->min_length, "merge segments shorter than this")->capture_default_str();
  cmd->add_flag("--shipped-sampling", a->shipped_sampling, "sample 0,1,1+s,... like the shipped example file");
  cmd->add_flag("--follow-pace", a->follow_pace, "uniform window / graph cap follow the person's pace (beyond the paper)");
  cmd->add_option("--pace-reference", a->pace_reference, "--follow-pace: reference body pace, mm/frame (0: fitted)")->capture_default_str();
  cmd->add_option("--test-subject", a->test_subject, "--follow-pace: fit the reference without this subject's recordings")->capture_default_str();
  cmd->add_option("--pace-of", a->pace_of, "--follow-pace: recording (its pace so far), person (their recordings' mean) or earlier (their earlier recordings' mean)")->capture_default_str();
  cmd->add_flag("--quiet,-q", a->quiet, "no progress lines");
  cmd->callback([a] { run(*a); });
}

AFFORD_REGISTER_VERB("segment", add_segment);

}  // namespace segment_verb
