#include "afford_segmentation/online_segmentation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace afford::segmentation {

std::string segmentation_name(const OnlineOptions& o) {
  if (!o.graph) {
    std::string name = "uniform_" + std::to_string(o.uniform_size);
    if (o.uniform_offset > 0) name += "_o" + std::to_string(o.uniform_offset);
    return name;
  }
  std::ostringstream k;
  k << o.graph_options.k;
  return "m" + std::to_string(o.graph_options.method) + "_k" + k.str();
}

// --- merging ---------------------------------------------------------------------------------

OnlineSegment OnlineMerger::emit(std::vector<int> frames, bool last) {
  OnlineSegment s;
  s.index = ++emitted_;
  s.sampled = sample_frames(frames);
  s.frames = std::move(frames);
  s.last_in_video = last;
  return s;
}

std::vector<OnlineSegment> OnlineMerger::push(std::vector<int> raw) {
  std::vector<OnlineSegment> out;
  const bool is_short = static_cast<int>(raw.size()) < min_length_;
  const int k = raw_count_++;
  if (k == 0 && is_short) {
    short_first_ = std::move(raw);   // prepended to the next one, whatever its length
    return out;
  }
  if (k == 1 && short_first_) {
    short_first_->insert(short_first_->end(), raw.begin(), raw.end());
    pending_ = std::move(*short_first_);
    short_first_.reset();
    return out;
  }
  if (is_short && pending_) {
    pending_->insert(pending_->end(), raw.begin(), raw.end());
    return out;
  }
  if (pending_) out.push_back(emit(std::move(*pending_), false));
  pending_ = std::move(raw);
  return out;
}

std::vector<OnlineSegment> OnlineMerger::finish() {
  std::vector<OnlineSegment> out;
  if (short_first_) pending_ = std::move(*short_first_);   // the only segment: kept, short or not
  short_first_.reset();
  if (pending_) out.push_back(emit(std::move(*pending_), true));
  pending_.reset();
  return out;
}

// --- segmenting ------------------------------------------------------------------------------

OnlineSegmenter::OnlineSegmenter(const OnlineOptions& o) : o_(o), merger_(o.min_length) {
  if (o_.graph) {
    if (o_.graph_options.method != 1 && o_.graph_options.method != 2)
      throw std::invalid_argument("graph segmentation method must be 1 or 2");
    if (o_.graph_options.k <= 0) throw std::invalid_argument("graph segmentation k must be > 0");
  } else {
    if (o_.uniform_size < 1) throw std::invalid_argument("uniform segment size must be >= 1");
    if (o_.uniform_offset < 0) throw std::invalid_argument("uniform offset must be >= 0");
  }
  if (o_.max_lookahead < 0) throw std::invalid_argument("max_lookahead must be >= 0");
}

std::vector<OnlineSegment> OnlineSegmenter::raw_out(std::vector<std::vector<int>> raw) {
  std::vector<OnlineSegment> out;
  for (auto& r : raw) {
    auto merged = merger_.push(std::move(r));
    out.insert(out.end(), std::make_move_iterator(merged.begin()), std::make_move_iterator(merged.end()));
  }
  return out;
}

namespace {

Descriptor median_of(const Descriptor& a, const Descriptor& b, const Descriptor& e) {
  Descriptor d;
  for (int c = 0; c < 24; ++c) d[c] = std::max(std::min(a[c], b[c]), std::min(std::max(a[c], b[c]), e[c]));
  return d;
}

Descriptor minimum_of(const Descriptor& a, const Descriptor& b, const Descriptor& e) {
  Descriptor d;
  for (int c = 0; c < 24; ++c) d[c] = std::min({a[c], b[c], e[c]});
  return d;
}

double finish_distance(double sq, Distance distance) { return distance == Distance::Squared ? sq : std::sqrt(sq); }

}  // namespace

void OnlineSegmenter::update_weights(bool at_end) {
  const auto& g = o_.graph_options;
  const std::size_t n = raw_.size();
  // Smoothed values (as smooth()): the video's first and last frame stay raw; frame t in between
  // is final once frame t+1 is there.
  while (smoothed_final_ < n) {
    const std::size_t i = smoothed_final_;
    const bool first_of_video = i == 0 && !before_raw_;
    const bool has_next = i + 1 < n;
    if (!has_next && !at_end) break;
    if (g.filter == Filter::None || first_of_video || !has_next) {
      smoothed_[i] = raw_[i];
    } else if (g.filter == Filter::Median) {
      smoothed_[i] = median_of(i ? raw_[i - 1] : *before_raw_, raw_[i], raw_[i + 1]);
    } else {
      smoothed_[i] = minimum_of(i ? smoothed_[i - 1] : *before_smoothed_, raw_[i], raw_[i + 1]);
    }
    ++smoothed_final_;
  }
  // Weights (as chain_weights): method 1 needs both ends smoothed, method 2 the frame after too.
  const std::size_t reach = g.method == 1 ? 1 : 2;
  while (weights_.size() + reach < smoothed_final_) {
    const std::size_t t = weights_.size();
    double sq = 0;
    for (int c = 0; c < 24; ++c) {
      const double x = g.method == 1 ? smoothed_[t][c] - smoothed_[t + 1][c]
                                     : (smoothed_[t + 1][c] - smoothed_[t][c]) - (smoothed_[t + 2][c] - smoothed_[t + 1][c]);
      sq += x * x;
    }
    weights_.push_back(finish_distance(sq, g.distance));
  }
  if (at_end && g.method == 2 && weights_.size() + 1 < n) {
    // The last edge has no next step: it reuses the previous edge's weight (0 for a 2-frame video).
    weights_.push_back(!weights_.empty() ? weights_.back() : before_weight_.value_or(0.0));
  }
}

bool OnlineSegmenter::cut_by_left(std::size_t e) const {
  // Felzenszwalb on the edges before e that are taken before it (lighter, or as heavy and to
  // its left), as felzenszwalb_chain takes them; then e against its left end's threshold.
  const auto& g = o_.graph_options;
  auto value = [&](std::size_t j) { return g.float_weights ? double(static_cast<float>(weights_[j])) : weights_[j]; };
  const double we = value(e);
  std::vector<int> order;
  for (std::size_t j = 0; j < e; ++j)
    if (value(j) <= we) order.push_back(static_cast<int>(j));
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return value(a) < value(b); });
  std::vector<int> parent(e + 1), size(e + 1, 1);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<double> thr(e + 1, g.k);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (int j : order) {
    int a = find(j), b = find(j + 1);
    const double w = value(j);
    if (a == b || w > thr[a] || w > thr[b]) continue;
    if (size[a] < size[b]) std::swap(a, b);
    parent[b] = a;
    size[a] += size[b];
    thr[a] = w + g.k / size[a];
  }
  return we > thr[find(static_cast<int>(e))];
}

std::vector<std::vector<int>> OnlineSegmenter::graph_step(bool at_end) {
  const auto& g = o_.graph_options;
  update_weights(at_end);
  if (at_end && g.drop_last_frame && frames_seen_ > 1 && !numbers_.empty()) {
    // The released code never assigns the video's last frame.
    numbers_.pop_back();
    if (!weights_.empty() && weights_.size() >= numbers_.size()) weights_.pop_back();
  }
  std::vector<std::vector<int>> out;
  if (numbers_.empty()) return out;
  const std::size_t m = weights_.size();   // edges with final weights: vertices 0..m
  const auto starts = felzenszwalb_chain(weights_, g.k, g.float_weights);
  const std::size_t cap = g.max_segment_length > 0 ? static_cast<std::size_t>(g.max_segment_length) : 0;
  std::size_t cut = 0;                     // frames [0, cut) go out
  std::size_t undecided = m;               // the first edge whose decision may still change
  if (at_end) {
    cut = numbers_.size();
  } else {
    // Edge e is decided once a later edge r has w[r] >= w[e] (compared as the chain compares),
    // or once it is cut whatever comes after it: heavier than the threshold of its left component
    // as it stands when e is taken (that component is made of earlier, lighter edges only).
    auto value = [&](std::size_t e) { return g.float_weights ? double(static_cast<float>(weights_[e])) : weights_[e]; };
    std::vector<double> suffix_max(m + 1, -INFINITY);   // max over edges e.. m-1
    for (std::size_t e = m; e-- > 0;) suffix_max[e] = std::max(suffix_max[e + 1], value(e));
    undecided = 0;
    while (undecided < m && (suffix_max[undecided + 1] >= value(undecided) || cut_by_left(undecided))) ++undecided;
    for (const int s : starts)
      if (s > 0 && static_cast<std::size_t>(s) <= undecided) cut = static_cast<std::size_t>(s);
    // The bound: frames waiting (cap pieces already out do not wait), and the window itself.
    const auto bound = static_cast<std::size_t>(o_.max_lookahead);
    if (cut == 0 && bound > 0 && (numbers_.size() - open_emitted_ > bound || numbers_.size() > 4 * bound)) {
      ++forced_cuts_;
      cut = starts.size() > 1 ? static_cast<std::size_t>(starts.back()) : m;
    }
  }
  for (std::size_t s = 0; s < starts.size() && static_cast<std::size_t>(starts[s]) < cut; ++s) {
    // The window's first segment may have had cap pieces out already.
    const std::size_t begin = starts[s] + (s == 0 ? open_emitted_ : 0);
    const std::size_t end = s + 1 < starts.size() ? std::min<std::size_t>(starts[s + 1], cut) : cut;
    if (begin >= end) continue;
    std::vector<int> frames(numbers_.begin() + begin, numbers_.begin() + end);
    for (auto& piece : cap_segments({frames}, g.max_segment_length)) out.push_back(std::move(piece));
  }
  if (cut > 0) {
    // Everything after a final boundary is computed afresh from it.
    if (cut < numbers_.size()) {
      before_raw_ = raw_[cut - 1];
      before_smoothed_ = smoothed_[cut - 1];
      if (cut - 1 < weights_.size()) before_weight_ = weights_[cut - 1];
    }
    numbers_.erase(numbers_.begin(), numbers_.begin() + std::min(cut, numbers_.size()));
    raw_.erase(raw_.begin(), raw_.begin() + std::min(cut, raw_.size()));
    smoothed_.erase(smoothed_.begin(), smoothed_.begin() + std::min(cut, smoothed_.size()));
    weights_.erase(weights_.begin(), weights_.begin() + std::min(cut, weights_.size()));
    smoothed_final_ -= std::min(cut, smoothed_final_);
    open_emitted_ = 0;
  }
  // The open segment (from the window start): a cap piece is final once its frames are one
  // component for good (every edge inside decided, no boundary inside), since the cap cuts after
  // it whatever comes. The window keeps the whole segment: its threshold carries on.
  if (!at_end && cap > 0 && undecided >= cut) {
    const std::size_t decided_edges = undecided - cut;   // edges [0, decided_edges) are decided
    std::size_t next_start = numbers_.size();
    for (const int s : starts)
      if (static_cast<std::size_t>(s) > cut) {
        next_start = static_cast<std::size_t>(s) - cut;
        break;
      }
    while (open_emitted_ + cap <= std::min(next_start, numbers_.size()) && decided_edges + 1 >= open_emitted_ + cap) {
      out.emplace_back(numbers_.begin() + open_emitted_, numbers_.begin() + open_emitted_ + cap);
      open_emitted_ += cap;
    }
  }
  return out;
}

std::vector<OnlineSegment> OnlineSegmenter::push(const raw::SkeletonFrame& frame) {
  if (finished_) throw std::invalid_argument("frame " + std::to_string(frame.frame) + " after the video was finished");
  if (frame.frame <= last_frame_)
    throw std::invalid_argument("frame " + std::to_string(frame.frame) + " is not after frame " + std::to_string(last_frame_));
  last_frame_ = frame.frame;
  ++frames_seen_;
  if (!o_.graph) {
    uniform_.push_back(frame.frame);
    const bool first = frames_seen_ == static_cast<int>(uniform_.size());
    const int want = first && o_.uniform_offset > 0 ? o_.uniform_offset : o_.uniform_size;
    if (static_cast<int>(uniform_.size()) < want) return {};
    return raw_out({std::exchange(uniform_, {})});
  }
  raw::Skeleton one;
  one.frames.push_back(frame);
  numbers_.push_back(frame.frame);
  raw_.push_back(skeleton_descriptors(one).front());
  smoothed_.emplace_back();
  return raw_out(graph_step(false));
}

std::vector<OnlineSegment> OnlineSegmenter::finish() {
  std::vector<OnlineSegment> out;
  if (finished_) return out;
  finished_ = true;
  if (!o_.graph) {
    if (!uniform_.empty()) out = raw_out({std::exchange(uniform_, {})});
  } else if (frames_seen_ > 0) {
    out = raw_out(graph_step(true));
  }
  auto rest = merger_.finish();
  out.insert(out.end(), std::make_move_iterator(rest.begin()), std::make_move_iterator(rest.end()));
  return out;
}

}  // namespace afford::segmentation
