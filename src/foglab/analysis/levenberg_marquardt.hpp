// The pieces of the swept-loop model's fit (procedures/swept_fit.cpp): the numerical Jacobian and Marquardt's damped
// step.
//   jacobian():    J_ij = (f_i(x + h_j e_j) - f_i(x - h_j e_j)) / (2 h_j), or forward differences
//                  (f_i(x + h_j e_j) - f_i(x)) / h_j when f(x) is given (for a model that costs much per call);
//                  false when f leaves its domain within a step (f returns false there).
//   damped_step(): delta solving (J^T J + lambda diag(J^T J)) delta = J^T r (Marquardt's scaling, so the step does
//                  not depend on the parameters' units); a parameter nothing depends on (zero diagonal) gets no step.
#pragma once

#include <array>
#include <cstddef>

#include <Eigen/Dense>

namespace foglab::lm {

template <int N, class F>
bool jacobian(F&& f, const Eigen::Matrix<double, N, 1>& x, const std::array<double, N>& h,
              const Eigen::VectorXd* f_at_x, Eigen::MatrixXd& jac) {
  Eigen::VectorXd plus, minus;
  for (int j = 0; j < N; ++j) {
    const double hj = h[static_cast<std::size_t>(j)];
    Eigen::Matrix<double, N, 1> xp = x, xm = x;
    xp[j] += hj;
    xm[j] -= hj;
    if (!f(xp, plus)) return false;
    if (f_at_x) {
      if (j == 0) jac.resize(plus.size(), N);
      jac.col(j) = (plus - *f_at_x) / hj;
      continue;
    }
    if (!f(xm, minus)) return false;
    if (j == 0) jac.resize(plus.size(), N);
    jac.col(j) = (plus - minus) / (2.0 * hj);
  }
  return true;
}

template <int N>
Eigen::Matrix<double, N, 1> damped_step(const Eigen::Matrix<double, N, N>& jtj, const Eigen::Matrix<double, N, 1>& jtr,
                                        double lambda) {
  Eigen::Matrix<double, N, N> damped = jtj;
  for (int j = 0; j < N; ++j) damped(j, j) = damped(j, j) > 0.0 ? damped(j, j) * (1.0 + lambda) : 1.0;
  return damped.ldlt().solve(jtr);
}

}  // namespace foglab::lm
