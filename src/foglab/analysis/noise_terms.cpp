#include "foglab/analysis/noise_terms.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Dense>

#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"

namespace foglab {
namespace {

const double kBiasFactor = std::sqrt(2.0 * std::log(2.0) / kPi);  // 0.6643

// The model's basis: sigma^2 = sum_j c_j f_j(tau).
std::array<double, kNoiseTerms> basis(double tau) {
  return {3.0 / (tau * tau), 1.0 / tau, kBiasFactor * kBiasFactor, tau / 3.0, tau * tau / 2.0};
}

std::vector<double> local_slopes(std::span<const AllanPoint> c) {
  std::vector<double> s(c.size(), 0.0);
  for (std::size_t i = 0; i < c.size(); ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1;
    const std::size_t b = i + 1 == c.size() ? i : i + 1;
    if (a == b || !(c[a].deviation > 0.0) || !(c[b].deviation > 0.0)) {
      s[i] = std::numeric_limits<double>::quiet_NaN();
    } else {
      s[i] = std::log(c[b].deviation / c[a].deviation) / std::log(c[b].tau_s / c[a].tau_s);
    }
  }
  return s;
}

// The 1-sigma error of the local slope at i: each neighbour's relative error 1/sqrt(2 edf), over the lever arm.
double slope_sigma(std::span<const AllanPoint> c, std::size_t i) {
  const std::size_t a = i == 0 ? 0 : i - 1;
  const std::size_t b = i + 1 == c.size() ? i : i + 1;
  if (a == b) return std::numeric_limits<double>::infinity();
  return std::hypot(1.0 / std::sqrt(2.0 * c[a].edf), 1.0 / std::sqrt(2.0 * c[b].edf)) /
         std::log(c[b].tau_s / c[a].tau_s);
}
constexpr double kMaxSlopeSigma = 0.15;
constexpr double kMinBiasEdf = 10.0;

// Reads `scale(tau) * sigma` on the line of slope `target`: among the points whose local slope is within 1/4 of it,
// the one nearest (in log tau) to `reference_tau_s`, or with no reference (0) the one whose slope is nearest.
template <class Scale>
std::optional<NoiseReadout> read_on_line(std::span<const AllanPoint> c, const std::vector<double>& slopes,
                                         double target, double reference_tau_s, Scale scale) {
  std::optional<std::size_t> best;
  auto score = [&](std::size_t i) {
    return reference_tau_s > 0.0 ? std::abs(std::log(c[i].tau_s / reference_tau_s)) : std::abs(slopes[i] - target);
  };
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!std::isfinite(slopes[i]) || std::abs(slopes[i] - target) > 0.25) continue;
    if (slope_sigma(c, i) > kMaxSlopeSigma) continue;
    if (!best || score(i) < score(*best)) best = i;
  }
  if (!best) return std::nullopt;
  const AllanPoint& p = c[*best];
  const double f = scale(p.tau_s);
  return NoiseReadout{f * p.deviation, f * p.lower, f * p.upper, p.tau_s};
}

}  // namespace

double noise_model_deviation(const std::array<double, kNoiseTerms>& terms, double tau_s) {
  const auto f = basis(tau_s);
  double var = 0.0;
  for (std::size_t j = 0; j < kNoiseTerms; ++j) var += terms[j] * terms[j] * f[j];
  return std::sqrt(var);
}

NoiseReadouts read_noise_terms(std::span<const AllanPoint> c) {
  NoiseReadouts r;
  if (c.size() < 2) return r;
  const auto slopes = local_slopes(c);
  auto set = [&](NoiseTerm t, std::optional<NoiseReadout> v) { r.terms[static_cast<std::size_t>(t)] = v; };
  set(NoiseTerm::kQuantization, read_on_line(c, slopes, -1.0, 0.0, [](double tau) { return tau / std::sqrt(3.0); }));
  set(NoiseTerm::kAngleRandomWalk, read_on_line(c, slopes, -0.5, 1.0, [](double tau) { return std::sqrt(tau); }));
  set(NoiseTerm::kRateRandomWalk, read_on_line(c, slopes, 0.5, 3.0, [](double tau) { return std::sqrt(3.0 / tau); }));
  set(NoiseTerm::kRateRamp, read_on_line(c, slopes, 1.0, 0.0, [](double tau) { return std::sqrt(2.0) / tau; }));
  // The minimum among the points known to 1/sqrt(2 edf) <= 22% (edf >= 10): the few-term tail scatters low.
  std::optional<std::size_t> lowest, last;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c[i].edf < kMinBiasEdf) continue;
    last = i;
    if (!lowest || c[i].deviation < c[*lowest].deviation) lowest = i;
  }
  if (lowest && *lowest > 0 && *lowest != *last) {
    const AllanPoint& p = c[*lowest];
    set(NoiseTerm::kBiasInstability,
        NoiseReadout{p.deviation / kBiasFactor, p.lower / kBiasFactor, p.upper / kBiasFactor, p.tau_s});
  }
  return r;
}

NoiseFit fit_noise_model(std::span<const AllanPoint> c) {
  FOGLAB_CHECK(c.size() >= 2, "the fit needs two points");
  const auto n = static_cast<Eigen::Index>(c.size());
  Eigen::MatrixXd a(n, static_cast<Eigen::Index>(kNoiseTerms));
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto f = basis(c[static_cast<std::size_t>(i)].tau_s);
    for (std::size_t j = 0; j < kNoiseTerms; ++j) a(i, static_cast<Eigen::Index>(j)) = f[j];
    y(i) = c[static_cast<std::size_t>(i)].deviation * c[static_cast<std::size_t>(i)].deviation;
  }
  Eigen::VectorXd model = y;  // first weights from the data, then from the fitted model
  NoiseFit best;
  for (int pass = 0; pass < 3; ++pass) {
    Eigen::VectorXd w(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double m2 = std::max(model(i), 1e-300);
      w(i) = c[static_cast<std::size_t>(i)].edf / (2.0 * m2 * m2);
    }
    double best_chi2 = std::numeric_limits<double>::infinity();
    Eigen::VectorXd best_c = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(kNoiseTerms));
    Eigen::MatrixXd best_cov;
    unsigned best_mask = 0;
    for (unsigned mask = 1; mask < (1u << kNoiseTerms); ++mask) {
      std::vector<Eigen::Index> cols;
      for (std::size_t j = 0; j < kNoiseTerms; ++j) {
        if (mask & (1u << j)) cols.push_back(static_cast<Eigen::Index>(j));
      }
      const auto k = static_cast<Eigen::Index>(cols.size());
      if (k > n) continue;
      Eigen::MatrixXd as(n, k);
      for (Eigen::Index j = 0; j < k; ++j) as.col(j) = a.col(cols[static_cast<std::size_t>(j)]);
      // Columns scaled to unit norm: the basis spans many decades of tau.
      Eigen::VectorXd norm = (w.cwiseSqrt().asDiagonal() * as).colwise().norm().transpose();
      if ((norm.array() <= 0.0).any()) continue;
      const Eigen::MatrixXd aw = w.cwiseSqrt().asDiagonal() * as * norm.cwiseInverse().asDiagonal();
      const Eigen::VectorXd yw = w.cwiseSqrt().asDiagonal() * y;
      const Eigen::MatrixXd normal = aw.transpose() * aw;
      Eigen::LDLT<Eigen::MatrixXd> ldlt(normal);
      if (ldlt.info() != Eigen::Success) continue;
      const Eigen::VectorXd cs = ldlt.solve(aw.transpose() * yw);
      if ((cs.array() < 0.0).any() || !cs.allFinite()) continue;
      const double chi2 = (aw * cs - yw).squaredNorm();
      if (chi2 < best_chi2 * (1.0 - 1e-12)) {
        best_chi2 = chi2;
        best_mask = mask;
        best_c.setZero();
        const Eigen::MatrixXd inv = ldlt.solve(Eigen::MatrixXd::Identity(k, k));
        best_cov = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(kNoiseTerms), static_cast<Eigen::Index>(kNoiseTerms));
        for (Eigen::Index p = 0; p < k; ++p) {
          best_c(cols[static_cast<std::size_t>(p)]) = cs(p) / norm(p);
          for (Eigen::Index q = 0; q < k; ++q) {
            best_cov(cols[static_cast<std::size_t>(p)], cols[static_cast<std::size_t>(q)]) =
                inv(p, q) / (norm(p) * norm(q));
          }
        }
      }
    }
    if (best_mask == 0) break;
    model = a * best_c;
    const auto active = static_cast<std::size_t>(__builtin_popcount(best_mask));
    const double dof = static_cast<double>(c.size()) - static_cast<double>(active);
    best.chi2_per_dof = dof > 0.0 ? best_chi2 / dof : 0.0;
    best.points = c.size();
    const double inflate = std::max(1.0, best.chi2_per_dof);
    // Variance of the terms left out: refit with each alone added is costly; bound them by the full fit instead.
    Eigen::VectorXd full_sigma = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(kNoiseTerms));
    {
      Eigen::VectorXd norm = (w.cwiseSqrt().asDiagonal() * a).colwise().norm().transpose();
      const Eigen::MatrixXd aw = w.cwiseSqrt().asDiagonal() * a * norm.cwiseInverse().asDiagonal();
      const Eigen::MatrixXd inv = (aw.transpose() * aw).completeOrthogonalDecomposition().pseudoInverse();
      for (Eigen::Index j = 0; j < static_cast<Eigen::Index>(kNoiseTerms); ++j) {
        full_sigma(j) = std::sqrt(std::max(0.0, inv(j, j) * inflate)) / norm(j);
      }
    }
    for (std::size_t j = 0; j < kNoiseTerms; ++j) {
      const auto jj = static_cast<Eigen::Index>(j);
      best.active[j] = (best_mask >> j) & 1u;
      best.value[j] = std::sqrt(std::max(0.0, best_c(jj)));
      if (best.active[j] && best_c(jj) > 0.0) {
        best.sigma[j] = std::sqrt(std::max(0.0, best_cov(jj, jj) * inflate)) / (2.0 * best.value[j]);
      } else {
        best.sigma[j] = std::sqrt(full_sigma(jj));
      }
    }
  }
  return best;
}

}  // namespace foglab
