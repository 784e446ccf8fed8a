#include "afford_learning/model/activity_classifier.hpp"

#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "afford_dataset/labels.hpp"

namespace afford::learning {
namespace {

constexpr int kSub = dataset::kNumSubActivities;
constexpr int kAff = dataset::kNumAffordances;

void check(const ActivityFeatureOptions& o) {
  if (o.chunks < 1)
    throw std::invalid_argument("activity features: chunks must be >= 1, got " +
                                std::to_string(o.chunks));
  if (o.occlusion_chunks < 0 || (o.occlusion_chunks > 0 && kOcclusionChunks % o.occlusion_chunks))
    throw std::invalid_argument("activity features: occlusion chunks must be 0 or divide " +
                                std::to_string(kOcclusionChunks) + ", got " +
                                std::to_string(o.occlusion_chunks));
  if (!o.fractions && !o.counts && o.chunks > 1)
    throw std::invalid_argument("activity features: chunks > 1 needs fractions");
}

bool valid(int label, int classes) { return label >= 0 && label < classes; }

// Sub-activity then affordance histogram of segments [begin, end), divided by their number of
// (object-)segments when `normalise`, appended to f.
void append_histograms(std::vector<double>& f, const std::vector<int>& sub,
                       const std::vector<std::vector<int>>& aff, std::size_t begin,
                       std::size_t end, bool normalise) {
  std::vector<double> h(kSub + kAff, 0.0);
  std::size_t object_segments = 0;
  for (std::size_t s = begin; s < end; ++s) {
    if (s < sub.size() && valid(sub[s], kSub)) h[sub[s]] += 1;
    if (s < aff.size()) {
      object_segments += aff[s].size();
      for (int a : aff[s])
        if (valid(a, kAff)) h[kSub + a] += 1;
    }
  }
  if (normalise) {
    const double segments = static_cast<double>(end - begin);
    for (int i = 0; i < kSub && segments > 0; ++i) h[i] /= segments;
    for (int i = 0; i < kAff && object_segments > 0; ++i) h[kSub + i] /= object_segments;
  }
  f.insert(f.end(), h.begin(), h.end());
}

}  // namespace

std::string ActivityFeatureOptions::describe() const {
  std::ostringstream s;
  const char* sep = "";
  auto item = [&](const std::string& t) { s << sep << t; sep = ","; };
  if (fractions) item("frac");
  if (counts) item("counts");
  if (chunks > 1) item("chunks=" + std::to_string(chunks));
  if (bigrams) item("bigrams");
  if (object_presence) item("presence");
  item("occ=" + std::to_string(occlusion_chunks));
  if (sizes) item("sizes");
  return s.str();
}

ActivityFeatureOptions ActivityFeatureOptions::parse(const std::string& text) {
  ActivityFeatureOptions o;  // only what the text names
  o.fractions = false;
  o.chunks = 1;
  o.occlusion_chunks = 0;
  std::istringstream in(text);
  std::string item;
  auto number = [&](const std::string& value) {
    std::size_t used = 0;
    int v = -1;
    try {
      v = std::stoi(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != value.size() || value.empty())
      throw std::invalid_argument("activity features '" + text + "': '" + item +
                                  "' needs an integer");
    return v;
  };
  while (std::getline(in, item, ',')) {
    const auto eq = item.find('=');
    const auto key = item.substr(0, eq), value = eq == std::string::npos ? "" : item.substr(eq + 1);
    if (item == "frac") o.fractions = true;
    else if (item == "counts") o.counts = true;
    else if (item == "bigrams") o.bigrams = true;
    else if (item == "presence") o.object_presence = true;
    else if (item == "sizes") o.sizes = true;
    else if (key == "chunks") o.chunks = number(value);
    else if (key == "occ") o.occlusion_chunks = number(value);
    else
      throw std::invalid_argument("activity features '" + text + "': unknown item '" + item +
                                  "' (known: frac, counts, chunks=N, bigrams, presence, occ=N, sizes)");
  }
  check(o);
  return o;
}

int activity_feature_count(const ActivityFeatureOptions& o) {
  check(o);
  int n = 0;
  if (o.fractions) n += (kSub + kAff) * (o.chunks > 1 ? 1 + o.chunks : 1);
  if (o.counts) n += kSub + kAff;
  if (o.bigrams) n += kSub * kSub;
  if (o.object_presence) n += kAff;
  n += o.occlusion_chunks;
  if (o.sizes) n += 2;
  return n;
}

std::vector<double> activity_features(const std::vector<int>& sub,
                                      const std::vector<std::vector<int>>& aff,
                                      const std::vector<double>& occlusion,
                                      const ActivityFeatureOptions& o) {
  check(o);
  const std::size_t S = std::max(sub.size(), aff.size());
  std::vector<double> f;
  f.reserve(activity_feature_count(o));
  if (o.fractions) {
    append_histograms(f, sub, aff, 0, S, true);
    for (int c = 0; c < o.chunks && o.chunks > 1; ++c)
      append_histograms(f, sub, aff, S * c / o.chunks, S * (c + 1) / o.chunks, true);
  }
  if (o.counts) append_histograms(f, sub, aff, 0, S, false);
  if (o.bigrams) {
    std::vector<double> b(kSub * kSub, 0.0);
    for (std::size_t s = 1; s < sub.size(); ++s)
      if (valid(sub[s - 1], kSub) && valid(sub[s], kSub))
        b[sub[s - 1] * kSub + sub[s]] += 1.0 / (sub.size() - 1);
    f.insert(f.end(), b.begin(), b.end());
  }
  if (o.object_presence) {
    // Objects are slots 0..n-1 of every segment; an object counts once per affordance it takes.
    std::size_t objects = 0;
    for (const auto& seg : aff) objects = std::max(objects, seg.size());
    std::vector<double> p(kAff, 0.0);
    for (std::size_t obj = 0; obj < objects; ++obj) {
      std::vector<bool> seen(kAff, false);
      for (const auto& seg : aff)
        if (obj < seg.size() && valid(seg[obj], kAff)) seen[seg[obj]] = true;
      for (int a = 0; a < kAff; ++a) p[a] += seen[a] ? 1.0 / objects : 0.0;
    }
    f.insert(f.end(), p.begin(), p.end());
  }
  // The given 10 chunks averaged in runs of 10 / n (n = 10: as given).
  const int per = o.occlusion_chunks > 0 ? kOcclusionChunks / o.occlusion_chunks : 0;
  for (int c = 0; c < o.occlusion_chunks; ++c) {
    double sum = 0;
    for (int i = c * per; i < (c + 1) * per; ++i)
      if (i < static_cast<int>(occlusion.size())) sum += occlusion[i];
    f.push_back(sum / per);
  }
  if (o.sizes) {
    std::size_t objects = 0;
    for (const auto& seg : aff) objects = std::max(objects, seg.size());
    f.push_back(static_cast<double>(S) / 10.0);
    f.push_back(static_cast<double>(objects) / 5.0);
  }
  return f;
}

LinearMulticlass train_activity_svm(const std::vector<std::vector<double>>& x0,
                                    const std::vector<int>& y, double C,
                                    const ActivityTrainingOptions& options) {
  if (x0.empty()) throw std::invalid_argument("train_activity_svm: no training videos");
  const int d = static_cast<int>(x0[0].size());
  // Standardisation: z = (x - mean) / sd; folded back below.
  std::vector<double> mean(d, 0.0), sd(d, 1.0);
  auto x = x0;
  if (options.standardize) {
    const double n = static_cast<double>(x.size());
    for (const auto& r : x)
      for (int f = 0; f < d; ++f) mean[f] += r.at(f) / n;
    std::vector<double> var(d, 0.0);
    for (const auto& r : x)
      for (int f = 0; f < d; ++f) var[f] += (r[f] - mean[f]) * (r[f] - mean[f]) / n;
    for (int f = 0; f < d; ++f) sd[f] = var[f] > 1e-18 ? std::sqrt(var[f]) : 1.0;
    for (auto& r : x)
      for (int f = 0; f < d; ++f) r[f] = (r[f] - mean[f]) / sd[f];
  }
  CuttingPlaneOptions cp;
  cp.C = C;
  cp.epsilon = options.epsilon;
  cp.jobs = 1;  // tiny problems: threads cost more than they bring
  const int K = dataset::kNumActivities, block = d + 1;
  std::vector<double> w(K * block, 0.0);  // per class: weights on z, bias
  if (options.multiclass == Multiclass::CrammerSinger) {
    w = train_multiclass(x, y, K, cp).weights();
  } else {
    for (int c = 0; c < K; ++c) {
      std::vector<int> yc(y.size());
      for (std::size_t i = 0; i < y.size(); ++i) yc[i] = y[i] == c ? 1 : 0;
      // A 2-class Crammer-Singer problem is a binary SVM on w1 - w0.
      const std::vector<double> b = train_multiclass(x, yc, 2, cp).weights();
      for (int f = 0; f < block; ++f) w[c * block + f] = b[block + f] - b[f];
    }
  }
  for (int c = 0; c < K; ++c) {
    double bias = w[c * block + d];
    for (int f = 0; f < d; ++f) {
      w[c * block + f] /= sd[f];
      bias -= w[c * block + f] * mean[f];
    }
    w[c * block + d] = bias;
  }
  return LinearMulticlass(std::move(w), K, d, true);
}

ActivityClassifier train_activity_classifier(const ActivitySet& train, const ActivitySet& validation,
                                             const ActivityTrainingOptions& options) {
  for (const auto* set : {&train, &validation})
    if (set->x.size() != set->y.size() || set->x.size() != set->group.size())
      throw std::invalid_argument("train_activity_classifier: " + std::to_string(set->x.size()) +
                                  " feature rows, " + std::to_string(set->y.size()) +
                                  " labels, " + std::to_string(set->group.size()) + " groups");
  if (train.x.empty()) throw std::invalid_argument("train_activity_classifier: no training videos");
  if (options.C_grid.empty()) throw std::invalid_argument("train_activity_classifier: empty C grid");
  std::map<int, std::vector<int>> held;  // group -> validation rows
  for (std::size_t i = 0; i < validation.x.size(); ++i) held[validation.group[i]].push_back(i);

  ActivityClassifier best;
  best.loo_accuracy = -1;
  for (double C : options.C_grid) {
    int correct = 0, scored = 0;
    for (const auto& [group, rows] : held) {
      std::vector<std::vector<double>> xs;
      std::vector<int> ys;
      for (std::size_t i = 0; i < train.x.size(); ++i)
        if (train.group[i] != group) {
          xs.push_back(train.x[i]);
          ys.push_back(train.y[i]);
        }
      if (xs.empty()) continue;
      const auto svm = train_activity_svm(xs, ys, C, options);
      for (int i : rows) {
        ++scored;
        correct += svm.predict(validation.x[i]) == validation.y[i];
      }
    }
    const double acc = scored ? static_cast<double>(correct) / scored : 0.0;
    if (acc > best.loo_accuracy) {
      best.loo_accuracy = acc;
      best.C = C;
    }
  }
  best.svm = train_activity_svm(train.x, train.y, best.C, options);
  return best;
}

ActivityClassifier train_activity_classifier(const std::vector<ActivityExample>& train,
                                             const std::vector<ActivityExample>& validation,
                                             const ActivityTrainingOptions& options) {
  if (options.feature_candidates.empty())
    throw std::invalid_argument("train_activity_classifier: no feature set to try");
  ActivityClassifier best;
  best.loo_accuracy = -1;
  for (const auto& fo : options.feature_candidates) {
    ActivitySet t, v;
    for (const auto& e : train)
      t.add(activity_features(e.sub_activity, e.affordance, e.occlusion, fo), e.activity, e.group);
    for (const auto& e : validation)
      v.add(activity_features(e.sub_activity, e.affordance, e.occlusion, fo), e.activity, e.group);
    auto clf = train_activity_classifier(t, v, options);
    if (clf.loo_accuracy > best.loo_accuracy) {
      best = std::move(clf);
      best.features = fo;
    }
  }
  return best;
}

ActivityClassifier train_activity_classifier(const std::vector<std::vector<double>>& x,
                                             const std::vector<int>& y,
                                             const ActivityTrainingOptions& options,
                                             const std::vector<int>& groups) {
  if (!groups.empty() && groups.size() != x.size())
    throw std::invalid_argument("train_activity_classifier: " + std::to_string(x.size()) +
                                " feature rows but " + std::to_string(groups.size()) + " groups");
  ActivitySet set;
  set.x = x;
  set.y = y;
  for (std::size_t i = 0; i < x.size(); ++i) set.group.push_back(groups.empty() ? static_cast<int>(i) : groups[i]);
  return train_activity_classifier(set, set, options);
}

}  // namespace afford::learning
