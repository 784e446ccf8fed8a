#include "afford_streaming/online_labeler.hpp"

#include <algorithm>
#include <stdexcept>

#include "afford_dataset/labels.hpp"
#include "afford_mrf/graph.hpp"
#include "afford_streaming/node_scores.hpp"
#include "afford_streaming/window_potentials.hpp"

namespace afford::streaming {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string layout_text(const dataset::FeatureLayout& l) {
  return std::to_string(l.object_node) + "/" + std::to_string(l.sub_activity_node) + "/" +
         std::to_string(l.object_object) + "/" + std::to_string(l.object_sub_activity) + "/" +
         std::to_string(l.temporal_object) + "/" + std::to_string(l.temporal_sub_activity) +
         " bits, " + std::to_string(l.max_objects) + " object slots";
}

bool same_labels(const mrf::Labeling& a, int sa, const mrf::Labeling& b, int sb) {
  return a.sub_activity[sa] == b.sub_activity[sb] && a.affordance[sa] == b.affordance[sb];
}

// The labels and scores of window segment `ws` (= video segment `s`).
SegmentResult segment_result(const mrf::Potentials& p, const std::vector<std::vector<double>>& scores,
                             const mrf::Labeling& y, int ws, int s) {
  SegmentResult r;
  r.segment = s;
  r.sub_activity = y.sub_activity[ws];
  r.affordances = y.affordance[ws];
  if (const int node = p.graph.sub_activity_node[ws]; node >= 0) r.sub_activity_scores = scores[node];
  for (const int node : p.graph.object_node[ws])
    if (node >= 0) r.affordance_scores.push_back(scores[node]);
  return r;
}

}  // namespace

// --- LabelingModel ------------------------------------------------------------------------------

LabelingModel::LabelingModel(learning::MrfModel model, LabelerOptions options)
    : model_(std::move(model)), options_(std::move(options)),
      feature_map_(model_.layout, model_.options) {
  if (options_.window < 0)
    throw std::invalid_argument("window must be 0 (whole video) or a number of segments, not " +
                                std::to_string(options_.window));
  if (static_cast<int>(model_.w.size()) != feature_map_.dimension())
    throw learning::ModelError("model", "has " + std::to_string(model_.w.size()) +
                                            " weights, its layout and variant need " +
                                            std::to_string(feature_map_.dimension()));
  weights_ = std::make_unique<mrf::TransposedWeights>(feature_map_, model_.w);
  engine_ = inference::make_engine(options_.engine, options_.engine_options);
}

mrf::Potentials LabelingModel::potentials(const dataset::Video& video) const {
  return mrf::build_potentials(video, *weights_);
}

// --- VideoLabeler -------------------------------------------------------------------------------

VideoLabeler::VideoLabeler(std::shared_ptr<const LabelingModel> model, std::string video_id,
                           int num_objects)
    : model_(std::move(model)) {
  video_.id = std::move(video_id);
  video_.num_objects = num_objects;
}

mrf::Potentials VideoLabeler::window_potentials(int first) const {
  const int n = segments_observed();
  if (first == 0) return model_->potentials(video_);
  mrf::Labeling fixed;
  fixed.sub_activity = {labels_.sub_activity[first - 1]};
  fixed.affordance = {labels_.affordance[first - 1]};
  return condition_on_first_segment(model_->potentials(sub_video(video_, first - 1, n)), fixed,
                                    sub_video(video_, first, n), model_->model().options);
}

Update VideoLabeler::add(dataset::Segment segment, std::optional<dataset::TemporalLink> link, bool last) {
  const int number = segments_observed() + 1;
  if (finished_)
    throw StreamError(Problem::Duplicate, video_.id, number,
                      "the video ended with segment " + std::to_string(number - 1));
  check_segment(segment, link, number == 1, video_.num_objects, model_->layout(), video_.id, number);
  const auto t0 = std::chrono::steady_clock::now();

  // The grown video; restored if inference fails.
  video_.segments.push_back(std::move(segment));
  if (link) video_.temporal.push_back(std::move(*link));
  const auto undo = [&] {
    video_.segments.pop_back();
    if (number > 1) video_.temporal.pop_back();
  };

  const int n = number;
  const int window = model_->options().window;
  const int first = window > 0 ? std::max(0, n - window) : 0;
  Update u;
  u.video_id = video_.id;
  u.new_segment = n - 1;
  u.segments_observed = n;
  u.is_final = last;
  u.window_first = first;
  try {
    const mrf::Potentials p = window_potentials(first);
    const auto t_solve = std::chrono::steady_clock::now();
    const auto result = model_->engine().solve(p);
    u.inference_seconds = seconds_since(t_solve);
    u.score = result.score;
    u.bound = result.bound;
    u.certified = result.certified;
    u.status = result.status;

    const auto& y = result.labeling;   // window segments, -1 for nodes the model lacks
    const auto node_y = mrf::node_labels(p.graph, y);
    const auto scores = conditional_scores(p, node_y);
    mrf::Labeling next = labels_;
    next.sub_activity.push_back(dataset::kUnlabeled);
    next.affordance.emplace_back(video_.num_objects, dataset::kUnlabeled);
    for (int s = first; s < n; ++s) {
      const int ws = s - first;
      const bool is_new = s == n - 1;
      if (!is_new && same_labels(y, ws, labels_, s)) continue;
      next.sub_activity[s] = y.sub_activity[ws];
      next.affordance[s] = y.affordance[ws];
      u.segments.push_back(segment_result(p, scores, y, ws, s));
    }
    labels_ = std::move(next);
  } catch (...) {
    undo();
    throw;
  }
  finished_ = last;
  u.total_seconds = seconds_since(t0);
  return u;
}

// --- StreamLabeler ------------------------------------------------------------------------------

StreamLabeler::StreamLabeler(std::shared_ptr<const LabelingModel> model) : model_(std::move(model)) {}

const VideoLabeler* StreamLabeler::find(const std::string& id) const {
  const auto it = videos_.find(id);
  return it == videos_.end() ? nullptr : &it->second.labeler;
}

Update StreamLabeler::add(const std::string& id, int number, int num_objects,
                          const dataset::FeatureLayout& layout, dataset::Segment segment,
                          std::optional<dataset::TemporalLink> link, bool last, Clock::time_point now) {
  if (layout != model_->layout())
    throw StreamError(Problem::LayoutMismatch, id, number,
                      "features of " + layout_text(layout) + ", the model's are " +
                          layout_text(model_->layout()));
  // Segment 1 of a finished video starts it again (a source replaying its plan); any other
  // segment of it is a late copy.
  if (const auto done = finished_.find(id); done != finished_.end() && number == 1)
    finished_.erase(done);
  else if (done != finished_.end())
    throw StreamError(Problem::Duplicate, id, number,
                      "the video ended with segment " + std::to_string(done->second));
  auto it = videos_.find(id);
  if (it == videos_.end()) {
    if (number != 1)
      throw StreamError(Problem::OutOfOrder, id, number,
                        "the first segment seen of the video; segments 1-" + std::to_string(number - 1) +
                            " missing");
    VideoLabeler fresh(model_, id, num_objects);
    auto update = fresh.add(std::move(segment), std::move(link), last);
    if (last)
      finished_[id] = 1;
    else
      videos_.emplace(id, Open{std::move(fresh), now});
    return update;
  }
  auto& open = it->second;
  const int observed = open.labeler.segments_observed();
  if (number <= observed)
    throw StreamError(Problem::Duplicate, id, number,
                      "already labeled (" + std::to_string(observed) + " segments so far)");
  if (number > observed + 1)
    throw StreamError(Problem::OutOfOrder, id, number,
                      "expected segment " + std::to_string(observed + 1) + "; " +
                          (number - 1 == observed + 1
                               ? "segment " + std::to_string(observed + 1)
                               : "segments " + std::to_string(observed + 1) + "-" + std::to_string(number - 1)) +
                          " missing");
  if (num_objects != open.labeler.video().num_objects)
    throw StreamError(Problem::Malformed, id, number,
                      std::to_string(num_objects) + " objects, the video's earlier segments have " +
                          std::to_string(open.labeler.video().num_objects));
  auto update = open.labeler.add(std::move(segment), std::move(link), last);
  open.last_seen = now;
  if (last) {
    finished_[id] = number;
    videos_.erase(it);
  }
  return update;
}

std::vector<StreamLabeler::Abandoned> StreamLabeler::drop_idle(Clock::time_point now,
                                                               Clock::duration timeout) {
  std::vector<Abandoned> dropped;
  for (auto it = videos_.begin(); it != videos_.end();) {
    const auto idle = now - it->second.last_seen;
    if (idle < timeout) {
      ++it;
      continue;
    }
    dropped.push_back({it->first, it->second.labeler.segments_observed(),
                       std::chrono::duration<double>(idle).count()});
    it = videos_.erase(it);
  }
  return dropped;
}

}  // namespace afford::streaming
