#include "foglab/analysis/zero_output_interval.hpp"

#include <algorithm>
#include <cmath>

namespace foglab {
namespace {

struct Run {
  std::size_t first = 0;
  std::size_t count = 0;
};

// The longest run of consecutive blocks containing `seed` that stay within z of `level` (level's se: level_se).
Run run_around(std::span<const Block> b, std::size_t seed, double level, double level_se, double z, double floor) {
  auto inside = [&](std::size_t l) {
    const double tol = z * std::sqrt(b[l].output_se * b[l].output_se + level_se * level_se + floor * floor);
    return std::abs(b[l].output - level) <= tol;
  };
  if (!inside(seed)) return {seed, 0};
  std::size_t lo = seed, hi = seed;
  while (lo > 0 && inside(lo - 1)) --lo;
  while (hi + 1 < b.size() && inside(hi + 1)) ++hi;
  return {lo, hi - lo + 1};
}

}  // namespace

std::optional<ZeroOutputInterval> zero_output_interval(std::span<const Block> b, double z) {
  if (b.size() < 3) return std::nullopt;
  double ymin = b[0].output, ymax = b[0].output;
  for (const Block& x : b) {
    ymin = std::min(ymin, x.output);
    ymax = std::max(ymax, x.output);
  }
  const double floor = (ymax - ymin) * 1e-6 + 1e-300;
  Run best;
  for (std::size_t s = 0; s < b.size(); ++s) {
    const Run r = run_around(b, s, b[s].output, b[s].output_se, z, floor);
    if (r.count > best.count) best = r;
  }
  // Refine: the run's mean as the level, its standard error from the blocks' (they are independent).
  for (int pass = 0; pass < 3 && best.count >= 3; ++pass) {
    double sum = 0.0, var = 0.0;
    for (std::size_t l = best.first; l < best.first + best.count; ++l) {
      sum += b[l].output;
      var += b[l].output_se * b[l].output_se;
    }
    const double n = static_cast<double>(best.count);
    const double level = sum / n;
    const Run r = run_around(b, best.first + best.count / 2, level, std::sqrt(var) / n, z, floor);
    if (r.count < 3) break;
    best = r;
  }
  if (best.count < 3) return std::nullopt;
  ZeroOutputInterval out;
  out.first_block = best.first;
  out.blocks = best.count;
  out.lower_rad_per_s = b[best.first].applied_min;
  out.upper_rad_per_s = b[best.first].applied_max;
  double sum = 0.0, var = 0.0, st = 0.0, sa = 0.0;
  for (std::size_t l = best.first; l < best.first + best.count; ++l) {
    out.lower_rad_per_s = std::min(out.lower_rad_per_s, b[l].applied_min);
    out.upper_rad_per_s = std::max(out.upper_rad_per_s, b[l].applied_max);
    sum += b[l].output;
    var += b[l].output_se * b[l].output_se;
    st += b[l].time_s;
    sa += b[l].applied;
  }
  const double n = static_cast<double>(best.count);
  out.plateau_rad_per_s = sum / n;
  out.plateau_se_rad_per_s = std::sqrt(var) / n;
  const double tm = st / n, am = sa / n;
  double num = 0.0, den = 0.0;
  for (std::size_t l = best.first; l < best.first + best.count; ++l) {
    num += (b[l].time_s - tm) * (b[l].applied - am);
    den += (b[l].time_s - tm) * (b[l].time_s - tm);
  }
  out.sweep_rate_rad_per_s2 = den > 0.0 ? num / den : 0.0;
  return out;
}

}  // namespace foglab
