#include "foglab/plant/circuit_equivalent.hpp"

#include <cmath>

#include <fmt/format.h>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"

namespace foglab {
namespace {

// f of the header: the filter's mean gain on the demodulated square wave.
double square_wave_filter_gain(const GyroConfig& c, double tau_s) {
  const double tau_c = c.crosstalk.coupling_time_constant_s;
  if (!(tau_c > 0.0)) return 1.0;
  const int m = c.sample.samples_per_tau;
  const double q = std::exp(-(tau_s / m) / tau_c);
  const double qm = std::pow(q, m);
  double sum = 0.0;
  for (int i = c.sample.skip_samples; i < m; ++i) sum += std::pow(q, i + 1);
  return 1.0 - 2.0 / (1.0 + qm) * sum / (m - c.sample.skip_samples);
}

}  // namespace

std::optional<CircuitEquivalent> circuit_equivalent(const GyroConfig& c) {
  if (c.crosstalk.model != CrosstalkModel::kCircuit) return std::nullopt;
  const Modulation mod = effective_modulation(c.sample.modulation, c.suppression.method);
  if (mod == Modulation::kRandomWalk) return std::nullopt;
  const bool filtered = c.crosstalk.coupling_time_constant_s > 0.0;
  if (mod == Modulation::kFourState && filtered) return std::nullopt;
  if (c.crosstalk.gamma != 0.0 && c.sample.dac_wrap == DacWrap::kTotal) return std::nullopt;
  const double vpi = c.sample.v_pi_v;
  const double u0 = c.sample.bias_level_v;
  CircuitEquivalent e;
  e.filter_gain = square_wave_filter_gain(c, derive(c).tau_s);
  const double sign = mod == Modulation::kFourState ? 1.0 : -1.0;
  e.k = sign * e.filter_gain * c.crosstalk.beta_per_v * vpi * vpi / (kTwoPi * u0);
  e.bias_rad = mod == Modulation::kFourState ? 0.0 : -e.filter_gain * c.crosstalk.gamma * vpi / (4.0 * u0);
  return e;
}

std::string circuit_equivalent_note(const GyroConfig& c) {
  if (c.crosstalk.model != CrosstalkModel::kCircuit) return "";
  const auto e = circuit_equivalent(c);
  if (!e) {
    return "circuit crosstalk without a phase-domain form here (random-walk modulation, four-state with a coupling "
           "filter, or gamma with dac_wrap = total): run `foglab characterize`";
  }
  std::string s = fmt::format("beta V^2 acts as linear k = {:.6g} (-beta Vpi^2 / (2 pi U0)", e->k);
  if (e->filter_gain != 1.0) s += fmt::format(" x filter gain {:.4g}", e->filter_gain);
  s += ")";
  if (c.crosstalk.gamma != 0.0) {
    s += fmt::format("; gamma V adds a constant error {:.6g} rad (a bias, no lock; with dac_wrap = total it makes "
                     "pi/2 zones of height gamma V_2pi / (2 U0) instead)", e->bias_rad);
  } else {
    s += "; gamma V would add only a constant bias (dac_wrap = ramp) or pi/2 zones (dac_wrap = total)";
  }
  return s;
}

}  // namespace foglab
