#include "afford_learning/model/segmentation_combination.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

#include "afford_dataset/labels.hpp"

namespace afford::learning {
namespace {

using mrf::FrameLabels;

void check_weights(const CombinationWeights& theta, int n) {
  if (theta.hypotheses() != n || static_cast<int>(theta.affordance.size()) != n)
    throw std::invalid_argument("combine_segmentations: weights for " + std::to_string(theta.hypotheses()) +
                                " hypotheses, " + std::to_string(n) + " given");
  for (int h = 0; h < n; ++h)
    if (static_cast<int>(theta.sub_activity[h].size()) != dataset::kNumSubActivities ||
        static_cast<int>(theta.affordance[h].size()) != dataset::kNumAffordances)
      throw std::invalid_argument("combine_segmentations: hypothesis " + std::to_string(h + 1) +
                                  "'s weights do not have one entry per class");
}

// The theta-weighted vote on one frame track; ties keep `previous` (when it scores as well as
// the best, voted for or not), then take the smallest class; -1 where no hypothesis votes.
void vote_track(const std::vector<const std::vector<int>*>& tracks, const std::vector<const std::vector<double>*>& theta,
                int classes, const std::vector<int>& previous, std::vector<int>& out) {
  const std::size_t frames = out.size();
  std::vector<double> score(classes);
  std::vector<char> voted(classes);
  for (std::size_t i = 0; i < frames; ++i) {
    std::fill(score.begin(), score.end(), 0.0);
    std::fill(voted.begin(), voted.end(), 0);
    bool any = false;
    for (std::size_t n = 0; n < tracks.size(); ++n) {
      const int k = (*tracks[n])[i];
      if (k < 0 || k >= classes) continue;
      score[k] += (*theta[n])[k];
      voted[k] = any = true;
    }
    if (!any) { out[i] = -1; continue; }
    int best = -1;
    for (int k = 0; k < classes; ++k)
      if (voted[k] && (best < 0 || score[k] > score[best])) best = k;
    const int prev = previous.empty() ? -1 : previous[i];
    out[i] = prev >= 0 && prev < classes && score[prev] >= score[best] ? prev : best;
  }
}

// y from the hypotheses' frame labels (all on frames [begin, end)).
FrameLabels vote(const std::vector<FrameLabels>& placed, const CombinationWeights& theta, int num_objects,
                 const FrameLabels& previous, int begin, int end) {
  FrameLabels y;
  y.begin = begin;
  y.end = end;
  y.sub_activity.assign(end - begin, -1);
  y.affordance.assign(num_objects, std::vector<int>(end - begin, -1));
  std::vector<const std::vector<int>*> tracks(placed.size());
  std::vector<const std::vector<double>*> weights(placed.size());
  for (std::size_t n = 0; n < placed.size(); ++n) {
    tracks[n] = &placed[n].sub_activity;
    weights[n] = &theta.sub_activity[n];
  }
  vote_track(tracks, weights, dataset::kNumSubActivities, previous.sub_activity, y.sub_activity);
  static const std::vector<int> none;
  for (int o = 0; o < num_objects; ++o) {
    for (std::size_t n = 0; n < placed.size(); ++n) {
      tracks[n] = &placed[n].affordance[o];
      weights[n] = &theta.affordance[n];
    }
    vote_track(tracks, weights, dataset::kNumAffordances,
               o < static_cast<int>(previous.affordance.size()) ? previous.affordance[o] : none, y.affordance[o]);
  }
  return y;
}

// g(y^n, y; theta_n) for one hypothesis.
double agreement(const FrameLabels& yn, const FrameLabels& y, const CombinationWeights& theta, int n,
                 int num_objects, double lambda) {
  double g = 0;
  for (int i = 0; i < y.num_frames(); ++i) {
    const int f = y.begin + i, k = y.sub_activity[i];
    if (k >= 0 && yn.sub_activity_at(f) == k) g += theta.sub_activity[n][k];
    for (int o = 0; o < num_objects; ++o) {
      const int a = y.affordance[o][i];
      if (a >= 0 && yn.affordance_at(o, f) == a) g += theta.affordance[n][a];
    }
  }
  return lambda * g;
}

// J from the hypotheses' labelings and the same labels on y's frames.
double objective(const std::vector<Hypothesis>& hyps, const CombinationWeights& theta,
                 const std::vector<mrf::Labeling>& labelings, const std::vector<FrameLabels>& placed,
                 const FrameLabels& y, int num_objects, double lambda) {
  double j = 0;
  for (std::size_t n = 0; n < hyps.size(); ++n)
    j += mrf::score(*hyps[n].potentials, labelings[n]) +
         agreement(placed[n], y, theta, static_cast<int>(n), num_objects, lambda);
  return j;
}

// Hypothesis n's MRF with g added: each frame's label in y raises the score of that label at
// the node of the segment that owns the frame.
mrf::Potentials with_agreement(const mrf::Potentials& p, const std::vector<int>& owner, const FrameLabels& y,
                               const CombinationWeights& theta, int n, int num_objects, double lambda) {
  mrf::Potentials q = p;
  const auto& g = q.graph;
  for (std::size_t i = 0; i < owner.size(); ++i) {
    const int s = owner[i];
    if (s < 0) continue;
    const int k = y.sub_activity[i];
    const int u = g.sub_activity_node[s];  // s < num_segments: combine_segmentations checked the ranges
    if (k >= 0 && u >= 0) q.unary[u][k] += lambda * theta.sub_activity[n][k];
    for (int o = 0; o < num_objects; ++o) {
      const int a = y.affordance[o][i];
      const int v = o < static_cast<int>(g.object_node[s].size()) ? g.object_node[s][o] : -1;
      if (a >= 0 && v >= 0) q.unary[v][a] += lambda * theta.affordance[n][a];
    }
  }
  return q;
}

}  // namespace

CombinationWeights uniform_combination_weights(int hypotheses) {
  if (hypotheses <= 0) throw std::invalid_argument("uniform_combination_weights: no hypotheses");
  CombinationWeights t;
  t.sub_activity.assign(hypotheses, std::vector<double>(dataset::kNumSubActivities, 1.0 / hypotheses));
  t.affordance.assign(hypotheses, std::vector<double>(dataset::kNumAffordances, 1.0 / hypotheses));
  return t;
}

std::vector<double> project_to_simplex(const std::vector<double>& c) {
  if (c.empty()) throw std::invalid_argument("project_to_simplex: empty vector");
  std::vector<double> u(c);
  std::sort(u.begin(), u.end(), std::greater<>());
  double sum = 0, tau = 0;
  for (std::size_t j = 0; j < u.size(); ++j) {
    sum += u[j];
    const double t = (sum - 1.0) / static_cast<double>(j + 1);
    if (u[j] - t > 0) tau = t;  // the largest j with u_j > (sum_{i <= j} u_i - 1) / j
  }
  std::vector<double> x(c.size());
  for (std::size_t j = 0; j < c.size(); ++j) x[j] = std::max(0.0, c[j] - tau);
  return x;
}

CombinationWeights learn_combination_weights(const std::vector<HeldOutVideo>& videos, int hypotheses) {
  if (hypotheses <= 0) throw std::invalid_argument("learn_combination_weights: no hypotheses");
  // Per task: tp[n][k] frames hypothesis n labels k correctly, truth[k] frames truly k.
  struct Counts {
    std::vector<std::vector<double>> tp;
    std::vector<double> truth;
  };
  auto zero = [&](int classes) { return Counts{std::vector<std::vector<double>>(hypotheses, std::vector<double>(classes, 0.0)), std::vector<double>(classes, 0.0)}; };
  Counts sub = zero(dataset::kNumSubActivities), aff = zero(dataset::kNumAffordances);
  for (std::size_t v = 0; v < videos.size(); ++v) {
    const auto& hv = videos[v];
    if (static_cast<int>(hv.predicted.size()) != hypotheses)
      throw std::invalid_argument("learn_combination_weights: held-out video " + std::to_string(v + 1) + " has " +
                                  std::to_string(hv.predicted.size()) + " hypotheses' labels, expected " +
                                  std::to_string(hypotheses));
    const auto& t = hv.truth;
    for (int i = 0; i < t.num_frames(); ++i) {
      const int f = t.begin + i, k = t.sub_activity[i];
      if (k >= 0 && k < dataset::kNumSubActivities) {
        sub.truth[k] += 1;
        for (int n = 0; n < hypotheses; ++n)
          if (hv.predicted[n].sub_activity_at(f) == k) sub.tp[n][k] += 1;
      }
      for (std::size_t o = 0; o < t.affordance.size(); ++o) {
        const int a = t.affordance[o][i];
        if (a < 0 || a >= dataset::kNumAffordances) continue;
        aff.truth[a] += 1;
        for (int n = 0; n < hypotheses; ++n)
          if (hv.predicted[n].affordance_at(static_cast<int>(o), f) == a) aff.tp[n][a] += 1;
      }
    }
  }
  auto solve = [&](const Counts& c, std::vector<std::vector<double>>& theta) {
    const int classes = static_cast<int>(c.truth.size());
    theta.assign(hypotheses, std::vector<double>(classes, 0.0));
    for (int k = 0; k < classes; ++k) {
      std::vector<double> recall(hypotheses, 0.0);
      for (int n = 0; n < hypotheses; ++n) recall[n] = c.truth[k] > 0 ? c.tp[n][k] / c.truth[k] : 0.0;
      const auto x = project_to_simplex(recall);
      for (int n = 0; n < hypotheses; ++n) theta[n][k] = x[n];
    }
  };
  CombinationWeights w;
  solve(sub, w.sub_activity);
  solve(aff, w.affordance);
  return w;
}

double joint_objective(const std::vector<Hypothesis>& hyps, const CombinationWeights& theta,
                       const std::vector<mrf::Labeling>& labelings, const FrameLabels& y, int num_objects,
                       double lambda) {
  std::vector<FrameLabels> placed;
  for (std::size_t n = 0; n < hyps.size(); ++n)
    placed.push_back(mrf::to_frames(labelings[n], hyps[n].frames, y.begin, y.end, num_objects));
  return objective(hyps, theta, labelings, placed, y, num_objects, lambda);
}

CombinationResult combine_segmentations(const std::vector<Hypothesis>& hyps, const CombinationWeights& theta,
                                        const inference::Engine& engine, int num_objects,
                                        const CombinationOptions& opt) {
  const int n_hyp = static_cast<int>(hyps.size());
  if (n_hyp == 0) throw std::invalid_argument("combine_segmentations: no hypotheses");
  check_weights(theta, n_hyp);
  int begin = 0, end = 0;
  double frames = 0, segments = 0;
  for (int n = 0; n < n_hyp; ++n) {
    const auto& h = hyps[n];
    if (!h.potentials) throw std::invalid_argument("combine_segmentations: hypothesis " + std::to_string(n + 1) + " has no MRF");
    if (h.frames.size() != h.potentials->graph.num_segments)
      throw std::invalid_argument("combine_segmentations: hypothesis " + std::to_string(n + 1) + " has " +
                                  std::to_string(h.frames.size()) + " frame ranges for " +
                                  std::to_string(h.potentials->graph.num_segments) + " segments");
    const auto [b, e] = mrf::frame_span(h.frames);
    begin = n == 0 ? b : std::min(begin, b);
    end = n == 0 ? e : std::max(end, e);
    for (int s = 0; s < h.frames.size(); ++s) frames += h.frames.last[s] - h.frames.first[s] + 1;
    segments += h.frames.size();
  }
  CombinationResult r;
  r.lambda = opt.agreement_weight * segments / frames;
  // Per hypothesis: the segment that owns each frame of [begin, end), and its labels there.
  std::vector<std::vector<int>> owner(n_hyp);
  std::vector<FrameLabels> placed(n_hyp);
  r.hypotheses.resize(n_hyp);
  auto solve = [&](int n, const mrf::Potentials& p) {
    r.hypotheses[n] = engine.solve(p).labeling;
    placed[n] = mrf::to_frames(r.hypotheses[n], owner[n], begin, num_objects);
  };
  for (int n = 0; n < n_hyp; ++n) {
    owner[n] = mrf::frame_owners(hyps[n].frames, begin, end);
    solve(n, *hyps[n].potentials);
  }
  auto j = [&] { return objective(hyps, theta, r.hypotheses, placed, r.labels, num_objects, r.lambda); };
  r.labels = vote(placed, theta, num_objects, FrameLabels{}, begin, end);
  r.objective.push_back(j());
  for (int it = 1; it <= opt.max_iterations; ++it) {
    for (int n = 0; n < n_hyp; ++n)  // inference1
      solve(n, with_agreement(*hyps[n].potentials, owner[n], r.labels, theta, n, num_objects, r.lambda));
    r.objective.push_back(j());
    auto y = vote(placed, theta, num_objects, r.labels, begin, end);  // inference2
    const bool changed = y.sub_activity != r.labels.sub_activity || y.affordance != r.labels.affordance;
    r.labels = std::move(y);
    r.objective.push_back(j());
    r.iterations = it;
    if (!changed) {
      r.converged = true;
      break;
    }
  }
  return r;
}

}  // namespace afford::learning
