#include "afford_segmentation/segment_recordings.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "afford_raw/recording_folders.hpp"
#include "afford_raw/segmentation_files.hpp"
#include "afford_raw/text_fields.hpp"
#include "afford_segmentation/person_pace.hpp"

namespace afford::segmentation {

namespace fs = std::filesystem;

namespace {

struct RecordingPace {
  std::string id;
  int subject = 0;
  double pace = 0;  // recording_body_pace: 0 when no hand moved
};

// Every recording's body pace, in video id order.
std::vector<RecordingPace> recording_paces(const fs::path& recordings) {
  std::vector<RecordingPace> out;
  for (const auto& e : raw::find_recordings(recordings))
    out.push_back({e.label.id, e.label.subject,
                   recording_body_pace(raw::read_skeleton(e.folder / (e.label.id + ".txt")))});
  std::sort(out.begin(), out.end(), [](const RecordingPace& a, const RecordingPace& b) { return a.id < b.id; });
  return out;
}

struct PaceSums {
  double sum = 0;
  int n = 0;
  void add(double pace) {
    if (pace <= 0) return;  // a recording in which no hand moves has no pace
    sum += pace;
    ++n;
  }
};

// subject -> the sum and count of its recordings' body paces (those in which a hand moves).
std::map<int, PaceSums> pace_sums(const std::vector<RecordingPace>& paces) {
  std::map<int, PaceSums> out;
  for (const auto& r : paces) out[r.subject].add(r.pace);
  return out;
}

std::map<int, double> subject_paces(const std::vector<RecordingPace>& paces) {
  std::map<int, double> out;
  for (const auto& [subject, s] : pace_sums(paces)) out[subject] = s.sum / s.n;
  return out;
}

std::map<std::string, double> earlier_paces(const std::vector<RecordingPace>& paces) {
  std::map<std::string, double> out;
  std::map<int, PaceSums> so_far;  // per subject, over the recordings before the current one
  for (const auto& r : paces) {  // in id order
    PaceSums& s = so_far[r.subject];
    if (s.n > 0) out[r.id] = s.sum / s.n;
    s.add(r.pace);
  }
  return out;
}

double fit_pace_reference(const std::vector<RecordingPace>& paces, const fs::path& recordings, int test_subject) {
  double sum = 0;
  int n = 0;
  for (const auto& [subject, s] : pace_sums(paces))
    if (test_subject == 0 || subject != test_subject) {
      sum += s.sum;
      n += s.n;
    }
  if (n == 0)
    throw std::runtime_error(recordings.string() + ": no recording" +
                             (test_subject ? " of a subject other than " + std::to_string(test_subject) : "") +
                             " in which a hand moves: no pace to follow");
  return sum / n;
}

}  // namespace

const char* pace_source_name(PaceSource source) {
  switch (source) {
    case PaceSource::Recording: return "recording";
    case PaceSource::Person: return "person";
    case PaceSource::Earlier: return "earlier";
  }
  return "?";
}

PaceSource parse_pace_source(const std::string& name) {
  for (PaceSource s : {PaceSource::Recording, PaceSource::Person, PaceSource::Earlier})
    if (name == pace_source_name(s)) return s;
  throw std::invalid_argument("unknown pace source '" + name + "' (recording, person or earlier)");
}

std::map<int, double> subject_paces(const fs::path& recordings) { return subject_paces(recording_paces(recordings)); }

std::map<std::string, double> earlier_paces(const fs::path& recordings) {
  return earlier_paces(recording_paces(recordings));
}

double fit_pace_reference(const fs::path& recordings, int test_subject) {
  return fit_pace_reference(recording_paces(recordings), recordings, test_subject);
}

SegmentResult segment_recordings(const fs::path& recordings, const fs::path& out, const SegmentOptions& o,
                                 const std::function<void(const std::string&)>& progress) {
  SegmentResult r;
  PaceOptions pace = o.pace;
  const bool paced = pace.follow && o.method != Method::GroundTruth;
  std::map<int, double> person;
  std::map<std::string, double> earlier;
  if (paced) {
    // Every skeleton is read once for the paces (the reference, the person's, the earlier ones).
    const auto paces = recording_paces(recordings);
    if (pace.reference == 0) pace.reference = fit_pace_reference(paces, recordings, o.pace_test_subject);
    check_pace_options(pace);
    r.pace_reference = pace.reference;
    if (o.pace_source == PaceSource::Person) person = subject_paces(paces);
    if (o.pace_source == PaceSource::Earlier) earlier = earlier_paces(paces);
  }
  std::vector<raw::VideoSegmentation> raw_records, sampled_records;
  std::vector<raw::SegmentLabel> labels;
  for (const auto& e : raw::find_recordings(recordings)) {
    Segments segs;
    if (o.method == Method::GroundTruth) {
      segs = ground_truth_segmentation(e.intervals);
    } else {
      const raw::Skeleton sk = raw::read_skeleton(e.folder / (e.label.id + ".txt"));
      if (paced && o.pace_source == PaceSource::Person) {
        const auto it = person.find(e.label.subject);
        pace.person_pace = it == person.end() ? 0 : it->second;  // never moved: lengths as given
      }
      // Earlier: a person met for the first time keeps the lengths as given (not the recording's
      // own pace so far, which a person_pace of 0 would mean).
      bool follow = paced;
      if (paced && o.pace_source == PaceSource::Earlier) {
        const auto it = earlier.find(e.label.id);
        follow = it != earlier.end();
        pace.person_pace = follow ? it->second : 0;
      }
      if (o.method == Method::Graph && follow) {
        GraphOptions uncapped = o.graph;
        uncapped.max_segment_length = 0;
        segs = paced_cap_segments(graph_segmentation(sk, uncapped), o.graph.max_segment_length, sk, pace);
      } else if (o.method == Method::Graph) {
        segs = graph_segmentation(sk, o.graph);
      } else if (follow) {
        segs = paced_uniform_segmentation(sk, o.uniform_size, o.uniform_offset, pace);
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
  if (paced) {
    std::ostringstream t;
    t << "reference_body_pace: " << pace.reference << "\n"
      << "fitted_on: "
      << (o.pace.reference != 0 ? std::string("given")
                                : o.pace_test_subject ? "subjects other than " + std::to_string(o.pace_test_subject)
                                                      : std::string("every recording"))
      << "\nfactor_range: " << pace.min_factor << " " << pace.max_factor << "\n"
      << "follows: " << pace_source_name(o.pace_source) << "\n";
    for (const auto& [subject, p] : person) t << "subject_" << subject << "_body_pace: " << p << "\n";
    for (const auto& [id, p] : earlier) t << "video_" << id << "_earlier_body_pace: " << p << "\n";
    raw::write_text_file(out / "pace.txt", t.str());
  } else {
    fs::remove(out / "pace.txt");  // an earlier run's record would describe other segments
  }
  return r;
}

}  // namespace afford::segmentation
