#include "annotate/signal.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

namespace pairlab::annotate {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

std::vector<double> weighted_median(const std::vector<double>& values,
                                    const std::vector<double>& weights, int half_window) {
  const int n = static_cast<int>(values.size());
  std::vector<double> out(n, kNaN);
  std::vector<std::pair<double, double>> window;
  for (int i = 0; i < n; ++i) {
    window.clear();
    double total = 0.0;
    for (int k = std::max(0, i - half_window); k <= std::min(n - 1, i + half_window); ++k) {
      if (weights[k] > 0.0 && std::isfinite(values[k])) {
        window.emplace_back(values[k], weights[k]);
        total += weights[k];
      }
    }
    if (window.empty()) continue;
    std::sort(window.begin(), window.end());
    double seen = 0.0;
    for (const auto& [value, weight] : window) {
      seen += weight;
      if (seen >= 0.5 * total) {
        out[i] = value;
        break;
      }
    }
  }
  return out;
}

std::vector<double> local_polynomial(const std::vector<double>& values,
                                     const std::vector<double>& weights, int half_window,
                                     int order) {
  const int n = static_cast<int>(values.size());
  std::vector<double> out(n, kNaN);
  const int terms = order + 1;
  for (int i = 0; i < n; ++i) {
    Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(terms, terms);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(terms);
    int support = 0;
    bool before = false, at = false, after = false;
    double lowest = std::numeric_limits<double>::infinity(), highest = -lowest;
    for (int k = std::max(0, i - half_window); k <= std::min(n - 1, i + half_window); ++k) {
      if (!(weights[k] > 0.0) || !std::isfinite(values[k])) continue;
      ++support;
      (k < i ? before : k == i ? at : after) = true;
      lowest = std::min(lowest, values[k]);
      highest = std::max(highest, values[k]);
      Eigen::VectorXd basis(terms);
      const double t = static_cast<double>(k - i);
      double power = 1.0;
      for (int p = 0; p < terms; ++p, power *= t) basis[p] = power;
      normal += weights[k] * basis * basis.transpose();
      rhs += weights[k] * values[k] * basis;
    }
    if (support < terms) continue;
    // Evaluated at t = 0 the polynomial is its constant coefficient.
    const Eigen::VectorXd coefficients = normal.ldlt().solve(rhs);
    if (!coefficients.allFinite()) continue;
    out[i] = coefficients[0];
    // A missing sample with samples on one side only is extrapolated no further than they go: a
    // quadratic run past the end of a series' data (a fist hidden for the rest of a contact) went
    // on falling, and a hand distance came out at -25 cm, the take's minimum.
    if (!at && !(before && after)) out[i] = std::clamp(out[i], lowest, highest);
  }
  return out;
}

OneEuroFilter::OneEuroFilter(double min_cutoff_hz, double beta, double derivative_cutoff_hz)
    : min_cutoff_(min_cutoff_hz), beta_(beta), d_cutoff_(derivative_cutoff_hz) {}

double OneEuroFilter::operator()(double x, double dt_s) {
  auto alpha = [dt_s](double cutoff) {
    const double tau = 1.0 / (2.0 * std::numbers::pi * cutoff);
    return 1.0 / (1.0 + tau / dt_s);
  };
  if (!started_ || !(dt_s > 0.0)) {
    started_ = true;
    x_prev_ = x;
    dx_prev_ = 0.0;
    return x;
  }
  const double dx = (x - x_prev_) / dt_s;
  const double a_d = alpha(d_cutoff_);
  dx_prev_ = a_d * dx + (1.0 - a_d) * dx_prev_;
  const double cutoff = min_cutoff_ + beta_ * std::abs(dx_prev_);
  const double a = alpha(cutoff);
  x_prev_ = a * x + (1.0 - a) * x_prev_;
  return x_prev_;
}

}  // namespace pairlab::annotate
