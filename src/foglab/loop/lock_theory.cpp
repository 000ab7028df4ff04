#include "foglab/loop/lock_theory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/loop/ramp.hpp"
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

}  // namespace

std::optional<PhaseInterval> lock_interval_phase(const GyroConfig& c) {
  const auto& x = c.crosstalk;
  if (!has_phase_crosstalk(x)) return std::nullopt;
  switch (x.model) {
    case CrosstalkModel::kLinear: {
      const double k = x.k;
      switch (c.loop.ramp_reset) {
        case RampReset::kBipolar: return PhaseInterval{-kTwoPi * k, kTwoPi * k};
        case RampReset::kCentered: return PhaseInterval{-kPi * k, kPi * k};
        case RampReset::kWrap: return PhaseInterval{-kTwoPi * k, 0.0};
      }
      break;
    }
    case CrosstalkModel::kSine: return PhaseInterval{-x.amplitude_rad, x.amplitude_rad};
    case CrosstalkModel::kTable: {
      const auto [mn, mx] = std::minmax_element(c.table_data.error_rad.begin(), c.table_data.error_rad.end());
      return PhaseInterval{-*mx, -*mn};
    }
    case CrosstalkModel::kNone:
    case CrosstalkModel::kCircuit: break;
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
  if (!has_phase_crosstalk(x)) return phi;
  const auto band = lock_interval_phase(c);
  if (band && phi >= band->lower_rad && phi <= band->upper_rad) return 0.0;
  const double sgn = phi < 0.0 ? -1.0 : 1.0;
  const double a = std::abs(phi);
  if (x.model == CrosstalkModel::kLinear) {
    const double k = x.k;
    switch (c.loop.ramp_reset) {
      case RampReset::kBipolar: return sgn * (-kTwoPi * k) / std::log1p(-kTwoPi * k / a);
      case RampReset::kCentered: return sgn * kTwoPi * k / std::log((a + kPi * k) / (a - kPi * k));
      case RampReset::kWrap:
        if (phi > 0.0) return kTwoPi * k / std::log1p(kTwoPi * k / phi);
        return -kTwoPi * k / std::log(a / (a - kTwoPi * k));
    }
  }
  if (x.model == CrosstalkModel::kSine) return sgn * std::sqrt(phi * phi - x.amplitude_rad * x.amplitude_rad);
  return sgn * kTwoPi / periods_in_tau_numeric(c, phi);
}

double reset_period_s(const GyroConfig& c, double phi) {
  const double m = measured_phase_rad(c, phi);
  if (m == 0.0) return kInf;
  return kTwoPi * derive(c).tau_s / std::abs(m);
}

}  // namespace foglab
