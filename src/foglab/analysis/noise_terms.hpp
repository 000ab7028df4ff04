// Gyro noise terms from an overlapping Allan deviation curve (IEEE 952-1997 Annex C), tau in s, sigma in rate
// units u (e.g. rad/s):
//   sigma^2(tau) = 3 Q^2 / tau^2 + N^2 / tau + (2 ln 2 / pi) B^2 + K^2 tau / 3 + R^2 tau^2 / 2
//   Q quantisation (u s), N angle random walk (u sqrt(s)), B bias instability (u), K rate random walk (u / sqrt(s)),
//   R rate ramp (u / s).
// Readouts (the standard graphical method), on the points whose local log-log slope is within 1/4 of the term's
// slope and whose slope is known to 0.15 (1 sigma, from the neighbours' edf) (none: the term is not read): N at the one nearest tau = 1 s, K nearest tau = 3 s, Q and R at the one whose
// slope is nearest:
//   Q = sigma tau / sqrt(3) (slope -1),  N = sigma sqrt(tau) (slope -1/2, i.e. the -1/2 line read at tau = 1 s),
//   K = sigma sqrt(3 / tau) (slope +1/2, the +1/2 line read at tau = 3 s),  R = sigma sqrt(2) / tau (slope +1),
//   B = sigma_min / sqrt(2 ln 2 / pi) = sigma_min / 0.664 at the minimum over the points with edf >= 10 (when it is
//   not at an end of them).
// Each readout carries the interval of its point.
// Fit: weighted least squares of sigma^2 over the whole curve, linear in c = (Q^2, N^2, B^2, K^2, R^2) >= 0. The
// weight of a point is edf / (2 model^2) (var of sigma_hat^2 = 2 sigma^4 / edf), iterated three times. Every subset
// of the five terms is tried and the best non-negative one kept (an exact NNLS for five unknowns). The covariance
// (J^T W J)^-1, scaled by chi^2/dof when above 1, gives each term's sigma by the delta method, sigma_c / (2 sqrt(c)).
// Neighbouring points of an overlapping curve are correlated, so these sigmas are lower bounds.
#pragma once

#include <array>
#include <optional>
#include <span>

#include "foglab/analysis/allan_deviation.hpp"

namespace foglab {

enum class NoiseTerm { kQuantization, kAngleRandomWalk, kBiasInstability, kRateRandomWalk, kRateRamp };
inline constexpr std::size_t kNoiseTerms = 5;

struct NoiseReadout {
  double value = 0.0;
  double lower = 0.0;
  double upper = 0.0;
  double tau_s = 0.0;  // the tau it was read at
};

struct NoiseReadouts {
  std::array<std::optional<NoiseReadout>, kNoiseTerms> terms;
  const std::optional<NoiseReadout>& operator[](NoiseTerm t) const { return terms[static_cast<std::size_t>(t)]; }
};

struct NoiseFit {
  std::array<double, kNoiseTerms> value{};
  std::array<double, kNoiseTerms> sigma{};  // for a term fitted as zero: the 1-sigma bound sqrt(sigma_c)
  std::array<bool, kNoiseTerms> active{};
  double chi2_per_dof = 0.0;
  std::size_t points = 0;
};

NoiseReadouts read_noise_terms(std::span<const AllanPoint> curve);
// Needs at least two points.
NoiseFit fit_noise_model(std::span<const AllanPoint> curve);
// sigma(tau) of the five-term model.
double noise_model_deviation(const std::array<double, kNoiseTerms>& terms, double tau_s);

}  // namespace foglab
