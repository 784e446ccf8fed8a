#include "afford_learning/ssvm/working_set_qp.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace afford::learning {

void WorkingSetQP::add(double b, std::vector<double> gram_row) {
  const std::size_t k = b_.size();
  if (gram_row.size() != k + 1) throw std::invalid_argument("WorkingSetQP::add: Gram row size");
  for (std::size_t j = 0; j < k; ++j) G_[j].push_back(gram_row[j]);
  G_.push_back(std::move(gram_row));
  b_.push_back(b);
  alpha_.push_back(0.0);
  // The new plane's gradient: b - sum_j alpha_j G[new][j].
  double g = b;
  for (std::size_t j = 0; j < k; ++j) g -= alpha_[j] * G_[k][j];
  grad_.push_back(g);
}

void WorkingSetQP::remove(int j) {
  if (alpha_[j] != 0.0) throw std::logic_error("WorkingSetQP::remove: plane is active");
  b_.erase(b_.begin() + j);
  alpha_.erase(alpha_.begin() + j);
  grad_.erase(grad_.begin() + j);
  G_.erase(G_.begin() + j);
  for (auto& row : G_) row.erase(row.begin() + j);
}

void WorkingSetQP::recompute_gradient() {
  const std::size_t k = b_.size();
  for (std::size_t j = 0; j < k; ++j) {
    double g = b_[j];
    for (std::size_t l = 0; l < k; ++l) g -= G_[j][l] * alpha_[l];
    grad_[j] = g;
  }
}

// Index -1 is the implicit zero plane (a = 0, b = 0): gradient 0, Gram entries 0, and
// alpha = C - sum(alpha). Each step moves mass t from the active variable with the lowest
// gradient to the variable with the highest, t from the exact line search, clipped to feasibility.
long WorkingSetQP::solve(double tolerance, long max_steps) {
  const int k = size();
  long steps = 0;
  // sum(alpha), kept up to date by the steps (recomputed where an alpha is snapped to 0).
  double mass = std::accumulate(alpha_.begin(), alpha_.end(), 0.0);
  for (; steps < max_steps; ++steps) {
    const double free_mass = std::max(0.0, C_ - mass);
    int up = -1;
    double g_up = 0.0;
    int down = -1;
    double g_down = free_mass > 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
    for (int j = 0; j < k; ++j) {
      if (grad_[j] > g_up) { up = j; g_up = grad_[j]; }
      if (alpha_[j] > 0.0 && grad_[j] < g_down) { down = j; g_down = grad_[j]; }
    }
    const double violation = g_up - g_down;
    if (!(violation * C_ > tolerance) || up == down) break;
    const auto G = [&](int a, int c) { return a < 0 || c < 0 ? 0.0 : G_[a][c]; };
    const double curvature = G(up, up) + G(down, down) - 2.0 * G(up, down);
    const double available = down < 0 ? free_mass : alpha_[down];
    double t = curvature > 0.0 ? violation / curvature : available;
    t = std::min(t, available);
    if (t <= 0.0) break;
    if (up >= 0) alpha_[up] += t;
    if (down >= 0) {
      alpha_[down] -= t;
      if (alpha_[down] < 1e-300 || t == available) alpha_[down] = 0.0;
    }
    if (up >= 0 && down >= 0) {
      const double* gu = G_[up].data();
      const double* gd = G_[down].data();
      for (int j = 0; j < k; ++j) grad_[j] -= t * (gu[j] - gd[j]);
    } else {
      const double* g1 = G_[up >= 0 ? up : down].data();
      const double s = up >= 0 ? t : -t;
      for (int j = 0; j < k; ++j) grad_[j] -= s * g1[j];
    }
    // Rounding drifts the incremental gradient and the mass; refresh them now and then.
    if (steps % 1000 == 999 || (down >= 0 && alpha_[down] == 0.0)) {
      mass = std::accumulate(alpha_.begin(), alpha_.end(), 0.0);
      if (steps % 1000 == 999) recompute_gradient();
    } else {
      mass += (up >= 0 ? t : 0.0) - (down >= 0 ? t : 0.0);
    }
  }
  recompute_gradient();
  return steps;
}

double WorkingSetQP::dual_objective() const {
  // D = b.alpha - 1/2 alpha' G alpha, and G alpha = b - grad.
  double d = 0.0;
  for (int j = 0; j < size(); ++j) d += 0.5 * alpha_[j] * (b_[j] + grad_[j]);
  return d;
}

double WorkingSetQP::linear_term() const {
  double s = 0.0;
  for (int j = 0; j < size(); ++j) s += alpha_[j] * b_[j];
  return s;
}

double WorkingSetQP::slack() const {
  double xi = 0.0;
  for (double g : grad_) xi = std::max(xi, g);
  return xi;
}

}  // namespace afford::learning
