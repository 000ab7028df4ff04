#include "foglab/loop/lock_theory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/loop/ramp.hpp"
#include "foglab/plant/circuit_equivalent.hpp"
#include "foglab/plant/crosstalk.hpp"

namespace foglab {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The span of ramp phase the ramp sweeps between two resets: upward (phi_s + e < 0) or downward.
void sweep_span(RampReset a, bool upward, double& lo, double& hi) {
  switch (a) {
    case RampReset::kWrap: lo = 0.0; hi = kTwoPi; return;
    case RampReset::kCentered: lo = -kPi; hi = kPi; return;
    case RampReset::kBipolar:
      lo = upward ? 0.0 : -kTwoPi;
      hi = upward ? kTwoPi : 0.0;
      return;
  }
}

// T / tau = integral of dR / |phi_s + e(R)| over the span, midpoint rule on the DAC codes (the engine's e is
// evaluated on them too). Infinite when phi_s + e changes sign (lock).
double periods_in_tau_numeric(const GyroConfig& c, double phi_s) {
  double lo = 0.0;
  double hi = 0.0;
  sweep_span(c.loop.ramp_reset, phi_s < 0.0, lo, hi);
  const int n = 1 << std::max(c.loop.ramp_bits, 12);
  const double h = (hi - lo) / n;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double v = phi_s + crosstalk_error_rad(c.crosstalk, c.table_data, lo + (i + 0.5) * h);
    if (v == 0.0 || std::signbit(v) != std::signbit(phi_s)) return kInf;
    sum += h / std::abs(v);
  }
  return sum;
}

// The linear model's lock interval (see the header): -phi_s in [min e, max e] over the range where the loop can
// hold. k > 0: e rises through the lock point R* = -phi_s / k, which attracts the ramp. k < 0: R* repels the ramp,
// and the only locked state is the ramp chattering across a wrap where e jumps up as R passes it (wrap: from
// e(2 pi-) = -2 pi m to e(0+) = 0; centered: from e(pi-) = -pi m to e(-pi+) = +pi m, m = |k|): the loop holds while
// -phi_s lies between the two sides of the jump, the mean of e over the chatter cancelling phi_s. The bipolar reset
// lands at R = 0, where e is continuous, so a negative k never locks there.
std::optional<PhaseInterval> linear_lock_interval(RampReset a, double k) {
  const double m = std::abs(k);
  switch (a) {
    case RampReset::kBipolar:
      if (k < 0.0) return std::nullopt;
      return PhaseInterval{-kTwoPi * k, kTwoPi * k};
    case RampReset::kCentered: return PhaseInterval{-kPi * m, kPi * m};
    case RampReset::kWrap:
      if (k < 0.0) return PhaseInterval{0.0, kTwoPi * m};
      return PhaseInterval{-kTwoPi * k, 0.0};
  }
  return std::nullopt;
}

// sgn(phi) 2 pi tau / T outside lock, T = tau integral over the swept span of dR / |phi + k R| (m = |k|):
//   k > 0: bipolar  span [0, 2 pi] up or [-2 pi, 0] down   -2 pi k / ln(1 - 2 pi k / |phi|)
//          centered span [-pi, pi]                         2 pi k / ln((|phi| + pi k) / (|phi| - pi k))
//          wrap     phi > 0: 2 pi k / ln(1 + 2 pi k / phi);  phi < -2 pi k: -2 pi k / ln(|phi| / (|phi| - 2 pi k))
//   k < 0: bipolar  the ramp leaves R* and runs to the reset it faces, which puts it on the far side of R*, so it
//                   sweeps [-2 pi, 0] (phi > 0) or [0, 2 pi] (phi < 0) for every phi != 0:
//                   sgn(phi) 2 pi m / ln(1 + 2 pi m / |phi|)  (no lock; the reading falls to 0 as 1 / ln(1 / |phi|))
//          centered as k > 0 with m (R -> -R maps the one onto the other)
//          wrap     phi > 2 pi m: 2 pi m / ln(phi / (phi - 2 pi m));  phi < 0: -2 pi m / ln(1 + 2 pi m / |phi|)
double linear_measured_phase_rad(RampReset arch, double k, double phi) {
  if (k == 0.0) return phi;
  const auto band = linear_lock_interval(arch, k);
  if (phi == 0.0 || (band && phi >= band->lower_rad && phi <= band->upper_rad)) return 0.0;
  const double sgn = phi < 0.0 ? -1.0 : 1.0;
  const double a = std::abs(phi);
  const double m = std::abs(k);
  switch (arch) {
    case RampReset::kBipolar:
      if (k < 0.0) return sgn * kTwoPi * m / std::log1p(kTwoPi * m / a);
      return sgn * (-kTwoPi * k) / std::log1p(-kTwoPi * k / a);
    case RampReset::kCentered: return sgn * kTwoPi * m / std::log((a + kPi * m) / (a - kPi * m));
    case RampReset::kWrap:
      if ((k > 0.0) == (phi > 0.0)) return sgn * kTwoPi * m / std::log1p(kTwoPi * m / a);
      return sgn * kTwoPi * m / std::log(a / (a - kTwoPi * m));
  }
  return phi;
}

}  // namespace

std::optional<PhaseInterval> lock_interval_phase(const GyroConfig& c) {
  const auto& x = c.crosstalk;
  if (!has_phase_crosstalk(x) && x.model != CrosstalkModel::kCircuit) return std::nullopt;
  switch (x.model) {
    case CrosstalkModel::kLinear: return linear_lock_interval(c.loop.ramp_reset, x.k);
    case CrosstalkModel::kSine: return PhaseInterval{-x.amplitude_rad, x.amplitude_rad};
    case CrosstalkModel::kTable: {
      const auto [mn, mx] = std::minmax_element(c.table_data.error_rad.begin(), c.table_data.error_rad.end());
      return PhaseInterval{-*mx, -*mn};
    }
    case CrosstalkModel::kCircuit: {
      const auto eq = circuit_equivalent(c);
      if (!eq || eq->k == 0.0) break;
      auto band = linear_lock_interval(c.loop.ramp_reset, eq->k);
      if (band) *band = PhaseInterval{band->lower_rad - eq->bias_rad, band->upper_rad - eq->bias_rad};
      return band;
    }
    case CrosstalkModel::kNone: break;
  }
  return std::nullopt;
}

std::optional<PhaseInterval> lock_interval_rate_rad_per_s(const GyroConfig& c) {
  auto p = lock_interval_phase(c);
  if (!p) return std::nullopt;
  const double ks = derive(c).sagnac_scale_s;
  return PhaseInterval{p->lower_rad / ks, p->upper_rad / ks};
}

double measured_phase_rad(const GyroConfig& c, double phi) {
  const auto& x = c.crosstalk;
  if (x.model == CrosstalkModel::kCircuit) {
    const auto eq = circuit_equivalent(c);
    if (!eq) return phi;
    return linear_measured_phase_rad(c.loop.ramp_reset, eq->k, phi + eq->bias_rad);
  }
  if (!has_phase_crosstalk(x)) return phi;
  const auto band = lock_interval_phase(c);
  if (band && phi >= band->lower_rad && phi <= band->upper_rad) return 0.0;
  const double sgn = phi < 0.0 ? -1.0 : 1.0;
  if (x.model == CrosstalkModel::kLinear) return linear_measured_phase_rad(c.loop.ramp_reset, x.k, phi);
  if (x.model == CrosstalkModel::kSine) return sgn * std::sqrt(phi * phi - x.amplitude_rad * x.amplitude_rad);
  return sgn * kTwoPi / periods_in_tau_numeric(c, phi);
}

double reset_period_s(const GyroConfig& c, double phi) {
  const double m = measured_phase_rad(c, phi);
  if (m == 0.0) return kInf;
  return kTwoPi * derive(c).tau_s / std::abs(m);
}

}  // namespace foglab
