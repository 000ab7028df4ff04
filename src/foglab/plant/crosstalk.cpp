#include "foglab/plant/crosstalk.hpp"

#include <algorithm>
#include <cmath>

#include "foglab/core/constants.hpp"

namespace foglab {
namespace {

// Periodic linear interpolation of the table over [0, 2 pi).
double interpolate_periodic(const CrosstalkTableData& t, double phase_rad) {
  double x = std::fmod(phase_rad, kTwoPi);
  if (x < 0.0) x += kTwoPi;
  const auto& xs = t.ramp_phase_rad;
  const auto& ys = t.error_rad;
  const std::size_t n = xs.size();
  auto it = std::upper_bound(xs.begin(), xs.end(), x);
  std::size_t hi = static_cast<std::size_t>(it - xs.begin());
  double x0;
  double x1;
  double y0;
  double y1;
  if (hi == 0 || hi == n) {  // between the last sample and the first one of the next period
    x0 = xs[n - 1];
    y0 = ys[n - 1];
    x1 = xs[0] + kTwoPi;
    y1 = ys[0];
    if (hi == 0) x += kTwoPi;
  } else {
    x0 = xs[hi - 1];
    y0 = ys[hi - 1];
    x1 = xs[hi];
    y1 = ys[hi];
  }
  const double w = (x - x0) / (x1 - x0);
  return y0 + w * (y1 - y0);
}

}  // namespace

double crosstalk_error_rad(const CrosstalkParams& params, const CrosstalkTableData& table, double ramp_phase_rad) {
  switch (params.model) {
    case CrosstalkModel::kLinear: return params.k * ramp_phase_rad;
    case CrosstalkModel::kSine: return params.amplitude_rad * std::sin(ramp_phase_rad + params.phase_rad);
    case CrosstalkModel::kTable: return interpolate_periodic(table, ramp_phase_rad);
    case CrosstalkModel::kNone:
    case CrosstalkModel::kCircuit: return 0.0;
  }
  return 0.0;
}

bool has_phase_crosstalk(const CrosstalkParams& params) {
  switch (params.model) {
    case CrosstalkModel::kLinear: return params.k != 0.0;
    case CrosstalkModel::kSine: return params.amplitude_rad != 0.0;
    case CrosstalkModel::kTable: return true;
    case CrosstalkModel::kNone:
    case CrosstalkModel::kCircuit: return false;
  }
  return false;
}

}  // namespace foglab
