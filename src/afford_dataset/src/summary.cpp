// What `afford dataset info` prints: the numbers a person checks against the data README first.
#include "afford_dataset/summary.hpp"

#include <algorithm>
#include <iomanip>

namespace afford::dataset {

Summary summarize(const Dataset& ds) {
  Summary s;
  s.videos = static_cast<int>(ds.videos.size());
  long ones = 0;
  for (const auto& v : ds.videos) {
    const int S = static_cast<int>(v.segments.size());
    s.segments += S;
    s.temporal_links += static_cast<int>(v.temporal.size());
    s.min_segments = s.videos && (s.min_segments == 0 || S < s.min_segments) ? S : s.min_segments;
    s.max_segments = std::max(s.max_segments, S);
    ++s.objects_per_video[v.num_objects];
    ++s.videos_per_subject[v.subject];
    if (v.activity >= 0 && v.activity < kNumActivities) ++s.activity_histogram[v.activity];
    else ++s.videos_without_activity;
    for (const auto& seg : v.segments) {
      if (seg.sub_activity >= 0 && seg.sub_activity < kNumSubActivities) ++s.sub_activity_histogram[seg.sub_activity];
      else ++s.unlabeled_sub_activities;
      for (int a : seg.affordances) {
        ++s.object_segments;
        if (a >= 0 && a < kNumAffordances) ++s.affordance_histogram[a];
        else ++s.unlabeled_object_segments;
      }
      ones += static_cast<long>(seg.sub_activity_node.size());
      for (const auto& b : seg.object_node) ones += static_cast<long>(b.size());
      for (const auto& b : seg.object_sub_activity) ones += static_cast<long>(b.size());
      for (const auto& row : seg.object_object)
        for (const auto& b : row) ones += static_cast<long>(b.size());
    }
  }
  s.mean_ones_per_segment = s.segments ? static_cast<double>(ones) / s.segments : 0;
  return s;
}

namespace {

template <std::size_t N>
void histogram(std::ostream& out, const char* title, const std::array<std::string_view, N>& names,
               const std::vector<int>& counts, int unlabeled, const char* unit) {
  int total = unlabeled;
  for (int c : counts) total += c;
  out << title << " (" << total << " " << unit << ")\n";
  const int peak = std::max(1, *std::max_element(counts.begin(), counts.end()));
  for (std::size_t i = 0; i < N; ++i) {
    const double pct = total ? 100.0 * counts[i] / total : 0;
    out << "  " << std::left << std::setw(20) << names[i] << std::right << std::setw(6) << counts[i]
        << std::setw(7) << std::fixed << std::setprecision(1) << pct << "%  "
        << std::string(static_cast<std::size_t>(30.0 * counts[i] / peak + 0.5), '#') << "\n";
  }
  if (unlabeled) out << "  " << std::left << std::setw(20) << "(unlabelled)" << std::right << std::setw(6) << unlabeled << "\n";
}

}  // namespace

void print_summary(const Dataset& ds, const Summary& s, std::ostream& out) {
  const FeatureLayout& L = ds.layout;
  out << "features   " << ds.source << "\n"
      << "layout     " << L.segment_length() << " bits per segment (objects " << L.max_objects << " x "
      << L.object_node << ", skeleton " << L.sub_activity_node << ", object pairs "
      << L.ordered_pairs() << " x " << L.object_object << ", object-skeleton " << L.max_objects
      << " x " << L.object_sub_activity << "), " << L.temporal_length()
      << " temporal bits per link (objects " << L.max_objects << " x " << L.temporal_object
      << ", skeleton " << L.temporal_sub_activity << ")\n";
  out << "videos     " << s.videos << "\n"
      << "segments   " << s.segments << "  (per video: min " << s.min_segments << ", mean "
      << std::fixed << std::setprecision(1) << (s.videos ? static_cast<double>(s.segments) / s.videos : 0)
      << ", max " << s.max_segments << ")\n"
      << "temporal   " << s.temporal_links << " links\n"
      << "objects    " << s.object_segments << " object-segments";
  if (s.unlabeled_object_segments) out << " (" << s.unlabeled_object_segments << " unlabelled)";
  out << "; videos by object count:";
  for (const auto& [n, c] : s.objects_per_video) out << "  " << n << ": " << c;
  out << "\nsubjects  ";
  for (const auto& [subj, c] : s.videos_per_subject) if (subj) out << "  " << subj << ": " << c;
  if (s.videos_per_subject.count(0)) out << "  unknown: " << s.videos_per_subject.at(0);
  out << "\nbits       " << std::setprecision(1) << s.mean_ones_per_segment << " of "
      << L.segment_length() << " segment bits are 1 on average ("
      << (L.segment_length() ? 100.0 * s.mean_ones_per_segment / L.segment_length() : 0)
      << "%; thermometer codes, stored as index lists)\n\n";
  histogram(out, "sub-activities", kSubActivityNames, s.sub_activity_histogram, s.unlabeled_sub_activities, "segments");
  out << "\n";
  histogram(out, "affordances", kAffordanceNames, s.affordance_histogram, s.unlabeled_object_segments, "object-segments");
  out << "\n";
  histogram(out, "high-level activities", kActivityNames, s.activity_histogram, s.videos_without_activity, "videos");
  if (!ds.notes.empty()) {
    out << "\nnotes (" << ds.notes.size() << ")\n";
    for (const auto& n : ds.notes) out << "  " << n << "\n";
  }
}

}  // namespace afford::dataset
