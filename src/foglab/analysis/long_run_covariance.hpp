// Newey-West long-run covariance of a sequence of scores g_i (the rows of g), for a sandwich covariance
// A^-1 B A^-1 whose residuals are correlated: B = sum_i g_i g_i^T + sum_{l=1..L} (1 - l / (L + 1)) (C_l + C_l^T),
// C_l = sum_i g_i g_{i+l}^T (Bartlett weights, positive semi-definite).
#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace foglab {

// The lag L for residuals correlated over a time t_corr, in blocks of block_s: twice it, at least 5 blocks, at most
// half the n blocks.
inline Eigen::Index newey_west_lag(double t_corr, double block_s, Eigen::Index n) {
  return static_cast<Eigen::Index>(
      std::clamp(std::ceil(2.0 * t_corr / block_s), 5.0, std::max(5.0, 0.5 * static_cast<double>(n))));
}

template <int N>
Eigen::Matrix<double, N, N> long_run_covariance(const Eigen::Matrix<double, Eigen::Dynamic, N>& g, Eigen::Index lag) {
  using Mat = Eigen::Matrix<double, N, N>;
  const Eigen::Index n = g.rows();
  Mat b = g.transpose() * g;
  for (Eigen::Index l = 1; l <= lag && l < n; ++l) {
    const Mat c = g.topRows(n - l).transpose() * g.bottomRows(n - l);
    b += (1.0 - static_cast<double>(l) / static_cast<double>(lag + 1)) * (c + c.transpose());
  }
  return b;
}

}  // namespace foglab
