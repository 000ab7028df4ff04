// The interferometer and detector at ADC-sample resolution (PHYSICS.md section 7), one sample per step():
//   Delta_phi_i = phi_s + phi_PM,i - phi_PM,i-M        M = samples per transit time tau (the delay line)
//   u_i         = U0 (1 + cos Delta_phi_i)               detector and front-end gain: U0 at the +-pi/2 bias point
// phi_PM is the Y-waveguide phase of the summed drive, phi_s the Sagnac phase (rad). Initial state: phi_PM = 0 over
// the whole delay line. Output at sample i reflects the drive at i and at i - M; no other latency. A repeated
// Delta_phi reuses the last cosine, which makes a piecewise-constant (ideal-DAC) drive cheap.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "foglab/core/error.hpp"

namespace foglab {

struct Interferometer final {
  struct Params {
    int samples_per_tau = 16;   // M
    double bias_level_v = 1.0;  // U0
  };

  explicit Interferometer(Params p) : params(p) {
    if (p.samples_per_tau < 1 || p.samples_per_tau > 1 << 16) throw InputError("sample.samples_per_tau out of range");
    if (!(p.bias_level_v > 0.0)) throw InputError("sample.bias_level_v must be positive");
    line.assign(static_cast<std::size_t>(p.samples_per_tau), 0.0);
  }

  void reset() {
    std::fill(line.begin(), line.end(), 0.0);
    head = 0;
    last_delta = std::numeric_limits<double>::quiet_NaN();
  }

  double step(double phi_pm_rad, double sagnac_rad) {
    double& delayed = line[head];
    const double delta = sagnac_rad + phi_pm_rad - delayed;
    delayed = phi_pm_rad;
    head = head + 1 == line.size() ? 0 : head + 1;
    if (delta != last_delta) {
      last_delta = delta;
      last_u = params.bias_level_v * (1.0 + std::cos(delta));
    }
    return last_u;
  }

  Params params;
  std::vector<double> line;  // phi_PM over the last M samples, sized once
  std::size_t head = 0;
  double last_delta = std::numeric_limits<double>::quiet_NaN();
  double last_u = 0.0;
};

}  // namespace foglab
