// DetectorTrainer: samples from labelled frames, one-vs-all linear SVMs (Pegasos) and the kNN set.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

#include "afford_perception/detector.hpp"
#include "candidates.hpp"
#include "features.hpp"

namespace afford::perception {

namespace {

ImageBox scaled(const ImageBox& b, double dx, double dy, double s) {
  const double w = b.x2 - b.x1 + 1, h = b.y2 - b.y1 + 1, cx = (b.x1 + b.x2) / 2 + dx * w, cy = (b.y1 + b.y2) / 2 + dy * h;
  return {cx - s * w / 2, cy - s * h / 2, cx + s * w / 2, cy + s * h / 2};
}

// Pegasos (Shalev-Shwartz et al. 2007) on the hinge loss with a regularised bias feature; positives
// and negatives weighted so each side counts half. w is kept as scale * v for O(nnz) shrinking.
void pegasos(const std::vector<std::vector<float>>& x, const std::vector<int>& y, double lambda, int epochs,
             std::mt19937_64& rng, std::vector<float>& weights, float& bias) {
  const std::size_t n = x.size(), dims = x.front().size();
  const double n_pos = std::count(y.begin(), y.end(), 1), n_neg = double(n) - n_pos;
  const double w_pos = n_pos > 0 ? n / (2 * n_pos) : 0, w_neg = n_neg > 0 ? n / (2 * n_neg) : 0;
  std::vector<double> v(dims + 1, 0.0);
  double scale = 1;
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  double t = 1;
  for (int e = 0; e < epochs; ++e) {
    std::shuffle(order.begin(), order.end(), rng);
    for (std::size_t idx : order) {
      ++t;
      const auto& xi = x[idx];
      double m = v[dims];
      for (std::size_t d = 0; d < dims; ++d) m += v[d] * xi[d];
      m *= scale;
      const double eta = 1.0 / (lambda * t);
      scale *= 1.0 - 1.0 / t;
      if (y[idx] * m < 1) {
        const double step = eta * (y[idx] > 0 ? w_pos : w_neg) * y[idx] / scale;
        for (std::size_t d = 0; d < dims; ++d) v[d] += step * xi[d];
        v[dims] += step;
      }
      if (scale < 1e-6) {
        for (double& vd : v) vd *= scale;
        scale = 1;
      }
    }
  }
  weights.resize(dims);
  for (std::size_t d = 0; d < dims; ++d) weights[d] = static_cast<float>(v[d] * scale);
  bias = static_cast<float>(v[dims] * scale);
}

}  // namespace

DetectorTrainer::DetectorTrainer(TrainerOptions options, DetectorOptions detector)
    : options_(options), detector_(detector), rng_state_(options.seed) {}

void DetectorTrainer::add_frame(const raw::RgbdFrame& f, const Eigen::Matrix4d& t, const raw::SkeletonFrame* skeleton,
                                const std::vector<LabelledBox>& objects) {
  const TabletopResult table = segment_tabletop(f, t, skeleton, detector_.tabletop);
  if (!table.problem.empty()) return;
  const std::vector<int> labels = detail::cluster_labels(table, f.width, f.height);
  std::mt19937_64 rng(rng_state_++ * 0x9E3779B97F4A7C15ULL);
  std::uniform_real_distribution<double> unit(0, 1);
  const Eigen::Vector3f viewpoint = t.topRightCorner<3, 1>().cast<float>();
  auto add_appearance = [&](const ImageBox& b, int label) {
    appearance_.push_back(detail::appearance_features(f, b));
    labels_.push_back(label);
    negatives_ += label < 0;
  };
  for (const auto& o : objects) {
    // The object's points: the tabletop cluster with most pixels in its box, those pixels.
    const std::vector<int> in_box = detail::pixels_in(labels, o.box, f.width, f.height);
    std::vector<int> count(table.objects.size(), 0);
    for (int i : in_box) ++count[labels[i]];
    if (count.empty()) continue;
    const int cluster = static_cast<int>(std::max_element(count.begin(), count.end()) - count.begin());
    if (count[cluster] < detector_.min_points) continue;
    std::vector<Eigen::Vector3f> points;
    for (int i : in_box)
      if (labels[i] == cluster) points.push_back(detail::pixel_point(f, t, i).cast<float>());
    const auto it = std::find(classes_.begin(), classes_.end(), o.object_type);
    const int c = static_cast<int>(it - classes_.begin());
    if (it == classes_.end()) classes_.push_back(o.object_type);
    add_appearance(o.box, c);
    for (int j = 0; j < options_.jitter_copies; ++j)
      add_appearance(scaled(o.box, 0.12 * (unit(rng) - 0.5), 0.12 * (unit(rng) - 0.5), 0.94 + 0.12 * unit(rng)), c);
    // VFH on at most 1200 points, as detection does.
    const std::size_t step = (points.size() + 1199) / 1200;
    std::vector<Eigen::Vector3f> sample;
    for (std::size_t i = 0; i < points.size(); i += step) sample.push_back(points[i]);
    std::vector<int> all(sample.size());
    std::iota(all.begin(), all.end(), 0);
    auto h = detail::VfhCloud(sample, viewpoint).vfh(all);
    if (!h.empty()) {
      vfh_class_.push_back(c);
      vfh_.push_back(std::move(h));
    }
  }
  auto far_from_objects = [&](const ImageBox& b, double limit) {
    for (const auto& o : objects)
      if (overlap(o.box, b) > limit) return false;
    return true;
  };
  // Background: random windows, half-object windows, and clusters that are no object (hands, arms).
  for (int k = 0; k < options_.background_windows; ++k) {
    const double w = 30 + 150 * unit(rng), h = 30 + 150 * unit(rng);
    const double x = unit(rng) * (f.width - w), y = 120 + unit(rng) * std::max(1.0, f.height - 120 - h);
    const ImageBox b{x, y, x + w, y + h};
    if (far_from_objects(b, 0.1)) add_appearance(b, -1);
  }
  for (const auto& o : objects) {
    const ImageBox b = scaled(o.box, unit(rng) < 0.5 ? -0.65 : 0.65, 0.3 * (unit(rng) - 0.5), 1.0);
    if (far_from_objects(b, 0.25)) add_appearance(b, -1);
  }
  for (const auto& cl : table.objects)
    if (far_from_objects(cl.image_box, 0.2)) add_appearance(cl.image_box, -1);
}

DetectorModel DetectorTrainer::train(const std::function<void(const std::string&)>& progress) const {
  if (classes_.empty() || positives() == 0)
    throw std::invalid_argument("detector training: no labelled object with enough points was added");
  DetectorModel m;
  m.classes_ = classes_;
  const std::size_t n = appearance_.size(), dims = detail::kAppearanceDims;
  m.mean_.assign(dims, 0.f);
  m.inv_scale_.assign(dims, 1.f);
  std::vector<double> sum(dims, 0), sum2(dims, 0);
  for (const auto& x : appearance_)
    for (std::size_t d = 0; d < dims; ++d) { sum[d] += x[d]; sum2[d] += double(x[d]) * x[d]; }
  for (std::size_t d = 0; d < dims; ++d) {
    const double mean = sum[d] / n, var = std::max(0.0, sum2[d] / n - mean * mean);
    m.mean_[d] = static_cast<float>(mean);
    m.inv_scale_[d] = static_cast<float>(1.0 / std::sqrt(var + 1e-4));
  }
  std::vector<std::vector<float>> z(n, std::vector<float>(dims));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t d = 0; d < dims; ++d) z[i][d] = (appearance_[i][d] - m.mean_[d]) * m.inv_scale_[d];
  std::mt19937_64 rng(options_.seed);
  for (std::size_t c = 0; c < classes_.size(); ++c) {
    if (progress) progress(classes_[c]);
    std::vector<int> y(n);
    for (std::size_t i = 0; i < n; ++i) y[i] = labels_[i] == static_cast<int>(c) ? 1 : -1;
    m.weights_.emplace_back();
    m.bias_.push_back(0);
    pegasos(z, y, options_.lambda, options_.epochs, rng, m.weights_.back(), m.bias_.back());
  }
  m.knn_k_ = options_.knn_k;
  m.vfh_class_ = vfh_class_;
  m.vfh_ = vfh_;
  // d0: the median over samples of the mean distance to the k nearest others of the same class.
  std::vector<double> typical;
  for (std::size_t s = 0; s < vfh_.size(); ++s) {
    std::vector<double> d;
    for (std::size_t r = 0; r < vfh_.size(); ++r) {
      if (r == s || vfh_class_[r] != vfh_class_[s]) continue;
      double dist = 0;
      for (int i = 0; i < detail::kVfhDims; ++i) dist += std::abs(double(vfh_[r][i]) - vfh_[s][i]);
      d.push_back(dist);
    }
    if (d.empty()) continue;
    const std::size_t k = std::min<std::size_t>(options_.knn_k, d.size());
    std::partial_sort(d.begin(), d.begin() + k, d.end());
    typical.push_back(std::accumulate(d.begin(), d.begin() + k, 0.0) / k);
  }
  if (!typical.empty()) {
    std::nth_element(typical.begin(), typical.begin() + typical.size() / 2, typical.end());
    m.knn_d0_ = std::max(1e-3, typical[typical.size() / 2]);
  }
  return m;
}

}  // namespace afford::perception
