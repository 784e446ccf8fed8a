// Synthetic multiclass problems for the learners' tests (test_cutting_plane.cpp,
// test_block_coordinate_fw.cpp): separable ones, and noisy ones made from them.
#pragma once

#include <algorithm>
#include <random>
#include <vector>

namespace afford::learning::testing {

// Points labelled by known weights W* (argmax_y W*_y . x) with a margin of at least 0.2, so a
// separating w exists: with a large C the learner must reach zero training loss.
struct Separable {
  std::vector<std::vector<double>> x;
  std::vector<int> y;
};

inline Separable make_separable(int n, int d, int k, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss;
  std::vector<std::vector<double>> W(k, std::vector<double>(d));
  for (auto& row : W) for (auto& v : row) v = gauss(rng);
  Separable s;
  while (static_cast<int>(s.x.size()) < n) {
    std::vector<double> x(d);
    for (auto& v : x) v = gauss(rng);
    std::vector<double> score(k, 0.0);
    for (int c = 0; c < k; ++c) for (int f = 0; f < d; ++f) score[c] += W[c][f] * x[f];
    int best = 0;
    for (int c = 1; c < k; ++c) if (score[c] > score[best]) best = c;
    double second = -1e300;
    for (int c = 0; c < k; ++c) if (c != best) second = std::max(second, score[c]);
    if (score[best] - second < 0.2) continue;
    s.x.push_back(x);
    s.y.push_back(best);
  }
  return s;
}

// The same with about one label in `one_in` redrawn at random: not separable, so the slack and C
// matter.
inline Separable make_noisy(int n, int d, int k, unsigned seed, int one_in = 4) {
  Separable s = make_separable(n, d, k, seed);
  std::mt19937 rng(seed + 1000);
  for (auto& y : s.y)
    if (rng() % one_in == 0) y = static_cast<int>(rng() % k);
  return s;
}

}  // namespace afford::learning::testing
