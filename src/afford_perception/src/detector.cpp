// detect(): candidates near the hands, the RGB window search, the depth pyramid with VFH, the
// shrunk box (detector.hpp has the steps).
#include "afford_perception/detector.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "afford_raw/camera.hpp"
#include "candidates.hpp"
#include "features.hpp"

namespace afford::perception {

namespace detail {

std::vector<int> cluster_labels(const TabletopResult& table, int width, int height) {
  std::vector<int> labels(static_cast<std::size_t>(width) * height, -1);
  for (std::size_t c = 0; c < table.objects.size(); ++c)
    for (int i : table.objects[c].indices)
      if (i >= 0 && i < static_cast<int>(labels.size())) labels[i] = static_cast<int>(c);
  return labels;
}

std::vector<int> pixels_in(const std::vector<int>& labels, const ImageBox& b, int width, int height) {
  std::vector<int> out;
  const int x1 = std::max(0, static_cast<int>(std::floor(b.x1))), y1 = std::max(0, static_cast<int>(std::floor(b.y1)));
  const int x2 = std::min(width - 1, static_cast<int>(std::ceil(b.x2))), y2 = std::min(height - 1, static_cast<int>(std::ceil(b.y2)));
  for (int v = y1; v <= y2; ++v)
    for (int u = x1; u <= x2; ++u)
      if (labels[raw::pixel_index(u, v)] >= 0) out.push_back(raw::pixel_index(u, v));
  return out;
}

Eigen::Vector3d pixel_point(const raw::RgbdFrame& f, const Eigen::Matrix4d& t, int i) {
  return raw::to_world(t, raw::back_project(i % f.width, i / f.width, f.depth[i]));
}

Detection shrink_to_densest(const raw::RgbdFrame& f, const Eigen::Matrix4d& t, const std::vector<int>& pixels,
                            double keep) {
  Detection d;
  d.frame = f.frame;
  if (pixels.empty()) return d;
  std::vector<Eigen::Vector3d> p;
  p.reserve(pixels.size());
  for (int i : pixels) p.push_back(pixel_point(f, t, i));
  // Centre: the coordinate-wise median; scale: each axis's interquartile range.
  Eigen::Vector3d centre, spread;
  for (int a = 0; a < 3; ++a) {
    std::vector<double> c(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) c[i] = p[i][a];
    const auto at = [&](double q) {
      const std::size_t k = static_cast<std::size_t>(q * (c.size() - 1));
      std::nth_element(c.begin(), c.begin() + k, c.end());
      return c[k];
    };
    centre[a] = at(0.5);
    spread[a] = std::max(5.0, at(0.75) - at(0.25));
  }
  std::vector<std::pair<double, std::size_t>> dist(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    dist[i] = {((p[i] - centre).cwiseAbs().cwiseQuotient(spread)).maxCoeff(), i};
  const std::size_t n = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(keep * p.size())));
  std::nth_element(dist.begin(), dist.begin() + (n - 1), dist.end());
  d.image_box = {1e9, 1e9, -1e9, -1e9};
  d.world_box.min = Eigen::Vector3d::Constant(1e18);
  d.world_box.max = Eigen::Vector3d::Constant(-1e18);
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t i = dist[j].second;
    const int u = pixels[i] % f.width, v = pixels[i] / f.width;
    d.indices.push_back(pixels[i]);
    d.centroid += p[i];
    d.world_box.min = d.world_box.min.cwiseMin(p[i]);
    d.world_box.max = d.world_box.max.cwiseMax(p[i]);
    d.image_box = {std::min(d.image_box.x1, double(u)), std::min(d.image_box.y1, double(v)),
                   std::max(d.image_box.x2, double(u)), std::max(d.image_box.y2, double(v))};
  }
  std::sort(d.indices.begin(), d.indices.end());
  d.num_points = static_cast<int>(n);
  d.centroid /= double(n);
  return d;
}

}  // namespace detail

namespace {

double box_distance(const Eigen::Vector3d& p, const WorldBox& b) {
  return (b.min - p).cwiseMax(p - b.max).cwiseMax(0.0).norm();
}

std::vector<Eigen::Vector3d> tracked_hands(const raw::SkeletonFrame* s, const Eigen::Matrix4d& t) {
  std::vector<Eigen::Vector3d> hands;
  if (!s) return hands;
  for (int j : {raw::kLeftHand, raw::kRightHand})
    if (s->joints[j].position_confidence > 0) hands.push_back(raw::joint_to_world(t, s->joints[j].position));
  return hands;
}

// The depth pyramid's slabs, as fractions of the depth range: the whole, halves (and the middle
// half), quarters.
constexpr double kSlabs[][2] = {{0, 1}, {0, 0.5}, {0.25, 0.75}, {0.5, 1}, {0, 0.25}, {0.25, 0.5}, {0.5, 0.75}, {0.75, 1}};
constexpr int kMaxVfhPoints = 1200;  // the window's points are subsampled to this for normals and VFH

}  // namespace

DetectionResult detect(const DetectorModel& model, const raw::RgbdFrame& f, const Eigen::Matrix4d& t,
                       const raw::SkeletonFrame* skeleton, const DetectorOptions& o) {
  return detect(model, f, t, skeleton, segment_tabletop(f, t, skeleton, o.tabletop), o);
}

DetectionResult detect(const DetectorModel& model, const raw::RgbdFrame& f, const Eigen::Matrix4d& t,
                       const raw::SkeletonFrame* skeleton, const TabletopResult& table, const DetectorOptions& o) {
  check_frame(f);
  if (model.empty()) throw std::invalid_argument("detector model has no classes (not trained or not loaded)");
  DetectionResult res;
  res.tabletop = table;
  if (!table.problem.empty()) {
    res.problem = table.problem;
    return res;
  }
  const auto hands = tracked_hands(skeleton, t);
  res.whole_table = hands.empty();
  const Eigen::Vector3f viewpoint = t.topRightCorner<3, 1>().cast<float>();
  const std::vector<int> labels = detail::cluster_labels(table, f.width, f.height);
  std::vector<Detection> found;
  for (const Detection& cand : table.objects) {
    if (!res.whole_table) {
      double nearest = 1e18;
      for (const auto& h : hands) nearest = std::min(nearest, box_distance(h, cand.world_box));
      if (nearest > o.hand_radius_mm) continue;
    }
    // x, y: the window search on the colour image.
    const ImageBox& b = cand.image_box;
    const double w = b.x2 - b.x1 + 1, h = b.y2 - b.y1 + 1, cx = (b.x1 + b.x2) / 2, cy = (b.y1 + b.y2) / 2;
    double best_svm = -1;
    ImageBox window;
    std::vector<double> window_svm;
    for (double s : {0.85, 1.0, 1.2})
      for (double dx : {-0.15, 0.0, 0.15})
        for (double dy : {-0.15, 0.0, 0.15}) {
          const ImageBox wb{cx + dx * w - s * w / 2, cy + dy * h - s * h / 2, cx + dx * w + s * w / 2, cy + dy * h + s * h / 2};
          const auto scores = model.svm_scores(detail::appearance_features(f, wb));
          const double m = *std::max_element(scores.begin(), scores.end());
          if (m > best_svm) { best_svm = m; window = wb; window_svm = scores; }
        }
    if (best_svm < o.svm_threshold) continue;
    // Depth: the pyramid of slabs over the window's points, each scored by VFH kNN.
    const std::vector<int> pixels = detail::pixels_in(labels, window, f.width, f.height);
    if (static_cast<int>(pixels.size()) < o.min_points) continue;
    const std::size_t step = (pixels.size() + kMaxVfhPoints - 1) / kMaxVfhPoints;
    std::vector<int> sample;
    std::vector<Eigen::Vector3f> points;
    for (std::size_t i = 0; i < pixels.size(); i += step) {
      sample.push_back(pixels[i]);
      points.push_back(detail::pixel_point(f, t, pixels[i]).cast<float>());
    }
    int dmin = 1 << 30, dmax = 0;
    for (int i : pixels) { dmin = std::min<int>(dmin, f.depth[i]); dmax = std::max<int>(dmax, f.depth[i]); }
    const detail::VfhCloud cloud(points, viewpoint);
    double best = -1;
    int best_class = -1;
    double lo_best = dmin, hi_best = dmax;
    const int min_sample = std::max(3, o.min_points / static_cast<int>(step));
    for (const auto& slab : kSlabs) {
      const double lo = dmin + slab[0] * (dmax - dmin), hi = dmin + slab[1] * (dmax - dmin);
      std::vector<int> subset;
      for (std::size_t i = 0; i < sample.size(); ++i)
        if (f.depth[sample[i]] >= lo && f.depth[sample[i]] <= hi) subset.push_back(static_cast<int>(i));
      if (static_cast<int>(subset.size()) < min_sample) continue;
      const auto knn = model.knn_scores(cloud.vfh(subset));
      for (std::size_t c = 0; c < knn.size(); ++c)
        if (window_svm[c] + knn[c] > best) {
          best = window_svm[c] + knn[c];
          best_class = static_cast<int>(c);
          lo_best = lo;
          hi_best = hi;
        }
    }
    if (best_class < 0 || best < o.min_score) continue;
    std::vector<int> slab_pixels;
    for (int i : pixels)
      if (f.depth[i] >= lo_best && f.depth[i] <= hi_best) slab_pixels.push_back(i);
    Detection d = detail::shrink_to_densest(f, t, slab_pixels, o.keep_fraction);
    d.object_type = model.classes()[best_class];
    d.score = best;
    found.push_back(std::move(d));
  }
  std::sort(found.begin(), found.end(), [](const Detection& a, const Detection& b) { return a.score > b.score; });
  // Two candidates whose windows found the same object: keep the better.
  for (auto& d : found) {
    bool duplicate = false;
    for (const auto& kept : res.detections) duplicate = duplicate || overlap(kept.image_box, d.image_box) > 0.5;
    if (!duplicate) res.detections.push_back(std::move(d));
  }
  return res;
}

void score_detections(const std::vector<Detection>& detections, const std::vector<LabelledBox>& truth, double iou,
                      DetectionScores& s) {
  auto index = [&](const std::string& c) {
    const auto it = std::find(s.classes.begin(), s.classes.end(), c);
    if (it != s.classes.end()) return static_cast<std::size_t>(it - s.classes.begin());
    s.classes.push_back(c);
    s.counts.emplace_back();
    return s.classes.size() - 1;
  };
  std::vector<bool> matched(truth.size(), false);
  for (const auto& d : detections) {  // best first
    int best = -1;
    double best_iou = iou;
    for (std::size_t k = 0; k < truth.size(); ++k) {
      if (matched[k] || truth[k].object_type != d.object_type) continue;
      const double o = overlap(truth[k].box, d.image_box);
      if (o >= best_iou) { best_iou = o; best = static_cast<int>(k); }
    }
    if (best >= 0) {
      matched[best] = true;
      ++s.counts[index(d.object_type)].true_positives;
    } else {
      ++s.counts[index(d.object_type)].false_positives;
    }
  }
  for (std::size_t k = 0; k < truth.size(); ++k)
    if (!matched[k]) ++s.counts[index(truth[k].object_type)].missed;
  ++s.frames;
}

}  // namespace afford::perception
