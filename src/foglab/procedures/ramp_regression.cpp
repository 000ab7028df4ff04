#include "foglab/procedures/ramp_regression.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Dense>

#include "foglab/analysis/long_run_covariance.hpp"

namespace foglab {
namespace {

// sin(h) / h and its derivative (h cos h - sin h) / h^2, by their series near 0.
double sinc(double h) { return std::abs(h) < 1e-4 ? 1.0 - h * h / 6.0 : std::sin(h) / h; }
double sinc_slope(double h) {
  return std::abs(h) < 1e-4 ? -h / 3.0 : (h * std::cos(h) - std::sin(h)) / (h * h);
}

// One block's regressors along the straight path from r0 to r1: with m = (r0 + r1) / 2 and h = (r1 - r0) / 2 the
// means of sin and cos are sin(m) sinc(h) and cos(m) sinc(h); `slope` holds their derivatives in r1 (dm = dh = dr1/2).
struct BlockRow {
  Eigen::Vector3d x;      // 1, <sin R>, <cos R>
  Eigen::Vector3d slope;  // 0, d<sin R>/dR_{i+1}, d<cos R>/dR_{i+1}
  double mid = 0.0;       // m
  double travel = 0.0;    // R_{i+1} - R_i
};

BlockRow block_row(double r0, double r1) {
  const double m = 0.5 * (r0 + r1);
  const double h = 0.5 * (r1 - r0);
  const double sc = sinc(h);
  const double dsc = sinc_slope(h);
  BlockRow row;
  row.x << 1.0, std::sin(m) * sc, std::cos(m) * sc;
  row.slope << 0.0, 0.5 * (std::cos(m) * sc + std::sin(m) * dsc), 0.5 * (-std::sin(m) * sc + std::cos(m) * dsc);
  row.mid = m;
  row.travel = r1 - r0;
  return row;
}

// The time mean's excess over the path mean, in output units, at p = (b, alpha, beta):
// (K_s T_b / (12 tau)) (alpha cos m - beta sin m)^2 dR.
double speed_correction(const BlockRow& row, const Eigen::Vector3d& p, double factor) {
  const double slope = p[1] * std::cos(row.mid) - p[2] * std::sin(row.mid);
  return factor * slope * slope * row.travel;
}

}  // namespace

RampRegression fit_ramp_regression(const SweepRecord& rec, double ks, double tau) {
  RampRegression out;
  const std::size_t n = rec.size();
  if (n < 8 || !(rec.block_s > 0.0) || !(ks > 0.0) || !(tau > 0.0)) return out;
  const double steps = rec.block_s / tau;  // N
  // The unwrapped ramp at the block boundaries (R_0 = 0: its true value is absorbed in theta'), the rows, z = y - in.
  std::vector<BlockRow> rows(n);
  Eigen::VectorXd z(static_cast<Eigen::Index>(n));
  Eigen::Matrix3d xtx = Eigen::Matrix3d::Zero();
  Eigen::Vector3d slope_sum = Eigen::Vector3d::Zero();
  double r = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r_next = r - ks * rec.output_rad_per_s[i] * steps;
    rows[i] = block_row(r, r_next);
    z[static_cast<Eigen::Index>(i)] = rec.output_rad_per_s[i] - rec.input_rad_per_s[i];
    xtx += rows[i].x * rows[i].x.transpose();
    slope_sum += rows[i].slope;
    r = r_next;
  }
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(xtx);
  if (!lu.isInvertible() || lu.rcond() < 1e-12) return out;
  Eigen::Vector3d xtz = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) xtz += rows[i].x * z[static_cast<Eigen::Index>(i)];
  // Blocks longer than kMaxBlockToLockTime lock time constants tau / A: the path within them is not known.
  const Eigen::Vector3d p0 = lu.solve(xtz);
  if (!(ks * std::hypot(p0[1], p0[2]) * rec.block_s <= kMaxBlockToLockTime * tau)) return out;
  // The corrected score: p = (X^T X)^-1 (X^T (z - c(p)) + N K_s var(eps) sum dx/dR_{i+1}), c the speed correction
  // and var(eps) from the residuals of the previous p. Both are small (c a few per cent of the model, the score's
  // term a fraction of a per cent), so six rounds of this fixed point settle it.
  const double factor = ks * rec.block_s / (12.0 * tau);
  Eigen::Vector3d p = p0;
  Eigen::VectorXd res(static_cast<Eigen::Index>(n));
  double var_eps = 0.0;
  const auto residuals = [&]() {
    double ss = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      res[k] = z[k] - speed_correction(rows[i], p, factor) - rows[i].x.dot(p);
      ss += res[k] * res[k];
    }
    return ss;
  };
  for (int round = 0; round < 6; ++round) {
    var_eps = residuals() / static_cast<double>(n - 3);
    Eigen::Vector3d xtzc = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < n; ++i) {
      xtzc += rows[i].x * (z[static_cast<Eigen::Index>(i)] - speed_correction(rows[i], p, factor));
    }
    p = lu.solve(xtzc + steps * ks * var_eps * slope_sum);
  }
  const double ss = residuals();
  // Sandwich covariance with the Newey-West long-run covariance of the scores g_i = x_i res_i + N K_s var dx/dR_{i+1}.
  const double a = std::hypot(p[1], p[2]);
  const double t_lock = a > 0.0 ? tau / (a * ks) : rec.block_s;
  Eigen::Matrix<double, Eigen::Dynamic, 3> g(static_cast<Eigen::Index>(n), 3);
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    g.row(k) = (rows[i].x * res[k] + steps * ks * var_eps * rows[i].slope).transpose();
  }
  const Eigen::Matrix3d b = long_run_covariance<3>(g, newey_west_lag(t_lock, rec.block_s, g.rows()));
  const Eigen::Matrix3d inv = lu.inverse();
  const Eigen::Matrix3d cov = inv * b * inv;
  if (!(a > 0.0) || !cov.allFinite()) return out;
  // A = K_s hypot(alpha, beta): its gradient in (b, alpha, beta) is K_s (0, alpha, beta) / hypot.
  const Eigen::Vector3d grad(0.0, ks * p[1] / a, ks * p[2] / a);
  out.amplitude_rad = ks * a;
  out.amplitude_sd_rad = std::sqrt(std::max(0.0, grad.dot(cov * grad)));
  out.bias_rad_per_s = p[0];
  out.bias_sd_rad_per_s = std::sqrt(std::max(0.0, cov(0, 0)));
  out.amplitude_bias_cov_rad2_per_s = grad.dot(cov.col(0));
  out.phase_rad = std::atan2(p[2], p[1]);
  out.residual_rms_rad_per_s = std::sqrt(ss / static_cast<double>(n));
  out.diffusion_rad2_per_s = steps * ks * ks * var_eps / (2.0 * tau);
  out.ok = true;
  return out;
}

}  // namespace foglab
