// IEEE 952 noise terms (analysis/noise_terms.hpp) from records of known noise:
//  - white rate sigma at f: N = sigma / sqrt(f) read at tau near 1 s, inside the point's interval; the fit too;
//  - random-walk rate of step variance q = K^2 tau0: the +1/2 slope and K read at tau near 3 s;
//  - a quantised angle (white angle error of variance s^2): the -1 slope, Q = s;
//  - flicker-free bias instability is not invented from white noise.
// Intervals at 99.9%; the fit's sigma is checked at 5 of them (its points are correlated: a lower bound).
#include "foglab/analysis/noise_terms.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "foglab/analysis/integrated_angle.hpp"

namespace foglab {
namespace {

std::vector<AllanPoint> curve_of(const std::vector<double>& y, double tau0) {
  IntegratedAngle a;
  for (double v : y) a.add(v);
  const auto ms = cluster_sizes(TauGrid::kOctave, static_cast<std::int64_t>(y.size()), AllanKind::kOverlapping);
  return allan_deviation(a.angle(), tau0, ms, AllanKind::kOverlapping, 0.999);
}

void expect_inside(const std::optional<NoiseReadout>& r, double truth, const char* what) {
  ASSERT_TRUE(r.has_value()) << what << " was not read";
  EXPECT_LE(r->lower, truth) << what;
  EXPECT_GE(r->upper, truth) << what;
}

TEST(NoiseTerms, WhiteRateGivesArw) {
  const double f = 200.0, sigma = 0.05;  // rate units, e.g. deg/s
  std::mt19937_64 rng(21);
  std::normal_distribution<double> g(0.0, sigma);
  std::vector<double> y(1 << 18);
  for (double& v : y) v = g(rng);
  const auto c = curve_of(y, 1.0 / f);
  const double n_true = sigma / std::sqrt(f);
  const NoiseReadouts r = read_noise_terms(c);
  expect_inside(r[NoiseTerm::kAngleRandomWalk], n_true, "N");
  EXPECT_NEAR(std::log(r[NoiseTerm::kAngleRandomWalk]->tau_s), 0.0, std::log(2.0) / 2 + 1e-9);
  EXPECT_FALSE(r[NoiseTerm::kRateRandomWalk].has_value());
  const NoiseFit fit = fit_noise_model(c);
  const auto n = static_cast<std::size_t>(NoiseTerm::kAngleRandomWalk);
  EXPECT_TRUE(fit.active[n]);
  EXPECT_NEAR(fit.value[n], n_true, 5.0 * fit.sigma[n]);
  // No other term is needed: each is zero or within 5 sigma of it.
  for (std::size_t j = 0; j < kNoiseTerms; ++j) {
    if (j != n) {
      EXPECT_LE(fit.value[j], 5.0 * fit.sigma[j] + 1e-300) << "term " << j;
    }
  }
}

TEST(NoiseTerms, RandomWalkRateGivesHalfSlopeAndK) {
  const double tau0 = 0.01, k_true = 0.02;  // rate / sqrt(s)
  std::mt19937_64 rng(22);
  std::normal_distribution<double> g(0.0, k_true * std::sqrt(tau0));
  std::vector<double> y(1 << 17);
  double w = 0.0;
  for (double& v : y) v = (w += g(rng));
  const auto c = curve_of(y, tau0);
  // Slope between tau = 0.64 s and 41 s (m = 64, 4096): the exact discrete form's slope there is 1/2 - 4e-5.
  const AllanPoint* a = nullptr;
  const AllanPoint* b = nullptr;
  for (const auto& p : c) {
    if (p.m == 64) a = &p;
    if (p.m == 4096) b = &p;
  }
  ASSERT_TRUE(a && b);
  const double slope = std::log(b->deviation / a->deviation) / std::log(b->tau_s / a->tau_s);
  // 1-sigma relative errors 1/sqrt(2 edf) of each point, combined, over the log-tau lever arm.
  const double err = std::hypot(1.0 / std::sqrt(2 * a->edf), 1.0 / std::sqrt(2 * b->edf)) / std::log(64.0);
  EXPECT_NEAR(slope, 0.5, 4.0 * err);
  const NoiseReadouts r = read_noise_terms(c);
  expect_inside(r[NoiseTerm::kRateRandomWalk], k_true, "K");
  EXPECT_LT(std::abs(std::log(r[NoiseTerm::kRateRandomWalk]->tau_s / 3.0)), std::log(2.0));
}

TEST(NoiseTerms, QuantisedAngleGivesMinusOneSlopeAndQ) {
  // A counter of angle quanta q read every tau0 with a uniform dither of one quantum: the angle error is
  // independent from sample to sample, zero-mean, with variance q^2 frac (1 - frac), i.e. q^2 / 6 on average over
  // an equidistributed fraction (the constant rate below is irrational in quanta per sample). So Q = q / sqrt(6)
  // and sigma(tau) = sqrt(3) Q / tau exactly (-1 slope at every tau).
  const double tau0 = 0.001, q = 1e-3, rate = 0.7390851332 * q / tau0;
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> y(1 << 16);
  double previous = 0.0;
  for (std::size_t k = 0; k < y.size() + 1; ++k) {
    const double angle = rate * tau0 * static_cast<double>(k);
    const double counted = q * std::floor(angle / q + u(rng));
    if (k > 0) y[k - 1] = (counted - previous) / tau0;
    previous = counted;
  }
  const auto c = curve_of(y, tau0);
  const double q_true = q / std::sqrt(6.0);
  for (const auto& p : c) {
    const double truth = std::sqrt(3.0) * q_true / p.tau_s;
    EXPECT_LE(p.lower, truth) << "tau " << p.tau_s;
    EXPECT_GE(p.upper, truth) << "tau " << p.tau_s;
  }
  const NoiseReadouts r = read_noise_terms(c);
  expect_inside(r[NoiseTerm::kQuantization], q_true, "Q");
  const NoiseFit fit = fit_noise_model(c);
  const auto qi = static_cast<std::size_t>(NoiseTerm::kQuantization);
  EXPECT_NEAR(fit.value[qi], q_true, 5.0 * fit.sigma[qi]);
}

TEST(NoiseTerms, BiasInstabilityReadAtTheMinimum) {
  // White rate plus a random walk: the curve has an interior minimum, B = sigma_min / 0.664 there.
  std::mt19937_64 rng(24);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> y(1 << 16);
  double w = 0.0;
  for (double& v : y) v = g(rng) + (w += 1e-3 * g(rng));
  const auto c = curve_of(y, 1.0);
  const NoiseReadouts r = read_noise_terms(c);
  ASSERT_TRUE(r[NoiseTerm::kBiasInstability].has_value());
  // The truth at the tau it was read: sigma^2(m) = 1/m + q (2 m^2 + 1) / (6 m), q = 1e-6, minimal near
  // m = sqrt(3 / q) = 1732; the octave grid and the flat bottom put the read point within a factor 4 of it.
  const NoiseReadout& b = *r[NoiseTerm::kBiasInstability];
  const double m = b.tau_s, q = 1e-6;
  const double truth = std::sqrt(1.0 / m + q * (2 * m * m + 1) / (6 * m)) / std::sqrt(2.0 * std::log(2.0) / M_PI);
  EXPECT_LE(b.lower, truth);
  EXPECT_GE(b.upper, truth);
  EXPECT_LT(std::abs(std::log(m / 1732.0)), std::log(4.0));
}

}  // namespace
}  // namespace foglab
