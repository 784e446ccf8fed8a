#include <algorithm>
#include <cmath>

#include "afford_segmentation/segmentation.hpp"

namespace afford::segmentation {

std::vector<Descriptor> skeleton_descriptors(const raw::Skeleton& s) {
  static constexpr int kJoints[8] = {raw::kNeck, raw::kTorso, raw::kLeftShoulder, raw::kLeftElbow,
                                     raw::kRightShoulder, raw::kRightElbow, raw::kLeftHand, raw::kRightHand};
  std::vector<Descriptor> out(s.frames.size());
  for (std::size_t t = 0; t < s.frames.size(); ++t) {
    const auto& j = s.frames[t].joints;
    const Eigen::Matrix3d rt = j[raw::kHead].orientation.transpose();
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d l = rt * (j[kJoints[k]].position - j[raw::kHead].position);
      for (int c = 0; c < 3; ++c) out[t][k * 3 + c] = l[c];
    }
  }
  return out;
}

void smooth(std::vector<Descriptor>& d, Filter filter) {
  if (filter == Filter::None || d.size() < 3) return;
  if (filter == Filter::SequentialMinimum) {
    // In place: frame t's window holds the already filtered frame t-1; sorted element 0.
    for (std::size_t t = 1; t + 1 < d.size(); ++t)
      for (int c = 0; c < 24; ++c) d[t][c] = std::min({d[t - 1][c], d[t][c], d[t + 1][c]});
    return;
  }
  const std::vector<Descriptor> in = d;
  for (std::size_t t = 1; t + 1 < d.size(); ++t)
    for (int c = 0; c < 24; ++c) {
      const double a = in[t - 1][c], b = in[t][c], e = in[t + 1][c];
      d[t][c] = std::max(std::min(a, b), std::min(std::max(a, b), e));  // median of three
    }
}

std::vector<double> chain_weights(const std::vector<Descriptor>& d, int method, Distance distance) {
  const std::size_t n = d.size();
  std::vector<double> w;
  if (n < 2) return w;
  auto finish = [&](double sq) { return distance == Distance::Squared ? sq : std::sqrt(sq); };
  if (method == 1) {
    for (std::size_t t = 0; t + 1 < n; ++t) {
      double sq = 0;
      for (int c = 0; c < 24; ++c) sq += (d[t][c] - d[t + 1][c]) * (d[t][c] - d[t + 1][c]);
      w.push_back(finish(sq));
    }
    return w;
  }
  // Method 2: edge (t, t+1) compares the step t->t+1 with the step t+1->t+2.
  for (std::size_t t = 0; t + 2 < n; ++t) {
    double sq = 0;
    for (int c = 0; c < 24; ++c) {
      const double a = d[t + 1][c] - d[t][c], b = d[t + 2][c] - d[t + 1][c];
      sq += (a - b) * (a - b);
    }
    w.push_back(finish(sq));
  }
  w.push_back(w.empty() ? 0.0 : w.back());  // the last edge has no next step: reuse the previous
  return w;
}

}  // namespace afford::segmentation
