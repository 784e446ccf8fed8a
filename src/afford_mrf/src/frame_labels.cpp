#include "afford_mrf/frame_labels.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace afford::mrf {
namespace {

void check(const SegmentFrames& f) {
  if (f.first.size() != f.last.size())
    throw std::invalid_argument("segment frames: " + std::to_string(f.first.size()) + " first frames but " +
                                std::to_string(f.last.size()) + " last frames");
  if (f.first.empty()) throw std::invalid_argument("segment frames: no segments");
  for (int s = 0; s < f.size(); ++s)
    if (f.last[s] < f.first[s])
      throw std::invalid_argument("segment frames: segment " + std::to_string(s + 1) + " ends (frame " +
                                  std::to_string(f.last[s]) + ") before it starts (frame " +
                                  std::to_string(f.first[s]) + ")");
}

int at(const std::vector<int>& v, int begin, int frame) {
  const int i = frame - begin;
  return i >= 0 && i < static_cast<int>(v.size()) ? v[i] : -1;
}

// The most frequent label >= 0 of labels[lo - begin .. hi - begin] (frames outside count as
// none); ties to the smallest class, -1 when no frame has one.
int majority(const std::vector<int>& labels, int begin, int lo, int hi) {
  std::vector<int> count;
  for (int f = lo; f <= hi; ++f) {
    const int k = at(labels, begin, f);
    if (k < 0) continue;
    if (k >= static_cast<int>(count.size())) count.resize(k + 1, 0);
    ++count[k];
  }
  int best = -1;
  for (int k = 0; k < static_cast<int>(count.size()); ++k)
    if (count[k] > 0 && (best < 0 || count[k] > count[best])) best = k;
  return best;
}

}  // namespace

std::pair<int, int> frame_span(const SegmentFrames& f) {
  check(f);
  return {*std::min_element(f.first.begin(), f.first.end()), *std::max_element(f.last.begin(), f.last.end()) + 1};
}

std::vector<int> frame_owners(const SegmentFrames& f, int begin, int end) {
  check(f);
  std::vector<int> owner(std::max(0, end - begin), -1);
  for (int s = 0; s < f.size(); ++s)
    for (int frame = std::max(begin, f.first[s]); frame <= f.last[s] && frame < end; ++frame)
      owner[frame - begin] = s;
  return owner;
}

int FrameLabels::sub_activity_at(int frame) const { return at(sub_activity, begin, frame); }

int FrameLabels::affordance_at(int slot, int frame) const {
  return slot >= 0 && slot < static_cast<int>(affordance.size()) ? at(affordance[slot], begin, frame) : -1;
}

FrameLabels to_frames(const Labeling& l, const SegmentFrames& f, int begin, int end, int num_objects) {
  if (static_cast<int>(l.sub_activity.size()) != f.size() || static_cast<int>(l.affordance.size()) != f.size())
    throw std::invalid_argument("to_frames: " + std::to_string(l.sub_activity.size()) + " labelled segments but " +
                                std::to_string(f.size()) + " frame ranges");
  return to_frames(l, frame_owners(f, begin, end), begin, num_objects);
}

FrameLabels to_frames(const Labeling& l, const std::vector<int>& owner, int begin, int num_objects) {
  FrameLabels out;
  out.begin = begin;
  out.end = begin + static_cast<int>(owner.size());
  out.sub_activity.assign(owner.size(), -1);
  out.affordance.assign(num_objects, std::vector<int>(owner.size(), -1));
  const int segments = static_cast<int>(std::min(l.sub_activity.size(), l.affordance.size()));
  for (std::size_t i = 0; i < owner.size(); ++i) {
    const int s = owner[i];
    if (s < 0) continue;
    if (s >= segments)
      throw std::invalid_argument("to_frames: frame " + std::to_string(begin + static_cast<int>(i)) +
                                  " belongs to segment " + std::to_string(s + 1) + " of a labeling with " +
                                  std::to_string(segments));
    out.sub_activity[i] = l.sub_activity[s];
    for (int o = 0; o < num_objects && o < static_cast<int>(l.affordance[s].size()); ++o)
      out.affordance[o][i] = l.affordance[s][o];
  }
  return out;
}

Labeling majority_per_segment(const FrameLabels& labels, const SegmentFrames& f, int num_objects) {
  check(f);
  Labeling l;
  l.sub_activity.resize(f.size());
  l.affordance.assign(f.size(), std::vector<int>(num_objects, -1));
  for (int s = 0; s < f.size(); ++s) {
    l.sub_activity[s] = majority(labels.sub_activity, labels.begin, f.first[s], f.last[s]);
    for (int o = 0; o < num_objects && o < static_cast<int>(labels.affordance.size()); ++o)
      l.affordance[s][o] = majority(labels.affordance[o], labels.begin, f.first[s], f.last[s]);
  }
  return l;
}

}  // namespace afford::mrf
