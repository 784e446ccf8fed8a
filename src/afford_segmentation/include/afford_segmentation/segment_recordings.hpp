// `afford segment`: every recording under a folder -> Segmentation.txt (the raw segments),
// Segmentation_labeling.txt and Segmentation_sampled.txt (merged, labelled and sampled, no dummy
// segment) in an output folder; pace-following, also pace.txt (the reference and what it was fitted
// on, read back by nothing: a record of the run).
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <string>

#include "afford_segmentation/merge_and_sample.hpp"
#include "afford_segmentation/paced_segmentation.hpp"
#include "afford_segmentation/segmentation.hpp"

namespace afford::segmentation {

enum class Method { GroundTruth, Uniform, Graph };
// Whose pace a pace-following segmentation follows:
//   Recording  each recording's own pace so far (causal within the video);
//   Person     the mean body pace of all that subject's recordings, measured on their skeletons
//              alone (no labels), the current one included: offline this reads the test
//              subject's unlabelled recordings (transductive);
//   Earlier    the mean body pace of that subject's recordings that come before this one (video
//              id order: CAD-120's ids are the recording's date and time), as a robot that met
//              the person before keeps it: causal across recordings. A person's first recording
//              (or one whose earlier recordings never moved a hand) keeps the lengths as given.
enum class PaceSource { Recording, Person, Earlier };
// "recording", "person", "earlier" (the CLI's --pace-of and pace.txt's names) and back; the parse
// throws std::invalid_argument naming the three for another name.
const char* pace_source_name(PaceSource source);
PaceSource parse_pace_source(const std::string& name);

struct SegmentOptions {
  Method method = Method::GroundTruth;
  GraphOptions graph;          // Graph
  int uniform_size = 20;       // Uniform
  int uniform_offset = 0;
  // Uniform windows and the graph cap follow the person's pace (paced_segmentation.hpp); with
  // pace.reference 0 it is fitted: fit_pace_reference(recordings, pace_test_subject).
  PaceOptions pace;
  PaceSource pace_source = PaceSource::Recording;
  int pace_test_subject = 0;
  MergeOptions merge;
};

struct SegmentResult {
  int videos = 0, raw_segments = 0, segments = 0;
  double pace_reference = 0;  // the reference used (0: not pace-following)
};

// The mean body pace (person_pace.hpp, over each whole recording) of the recordings under
// `recordings` whose subject is not `test_subject` (0: all) and whose hands moved;
// std::runtime_error naming the folder when there is none.
double fit_pace_reference(const std::filesystem::path& recordings, int test_subject);
// Each subject's mean body pace over their recordings in which a hand moves.
std::map<int, double> subject_paces(const std::filesystem::path& recordings);
// Per video id: the mean body pace of the same subject's recordings with a smaller id in which a
// hand moves (PaceSource::Earlier); a video with no such recording is absent.
std::map<std::string, double> earlier_paces(const std::filesystem::path& recordings);

SegmentResult segment_recordings(const std::filesystem::path& recordings, const std::filesystem::path& out,
                                 const SegmentOptions& options,
                                 const std::function<void(const std::string&)>& progress = {});

}  // namespace afford::segmentation
