#include "foglab/procedures/zero_output.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "foglab/core/median.hpp"

namespace foglab {
namespace {

// Least-squares slope of y against t over [i0, i1).
double slope(const SweepRecord& r, std::size_t i0, std::size_t i1, const std::vector<double>& y) {
  double st = 0.0, sy = 0.0, stt = 0.0, sty = 0.0;
  const double n = static_cast<double>(i1 - i0);
  for (std::size_t i = i0; i < i1; ++i) {
    st += r.time_s[i];
    sy += y[i];
  }
  const double tm = st / n;
  const double ym = sy / n;
  for (std::size_t i = i0; i < i1; ++i) {
    stt += (r.time_s[i] - tm) * (r.time_s[i] - tm);
    sty += (r.time_s[i] - tm) * (y[i] - ym);
  }
  return stt > 0.0 ? sty / stt : 0.0;
}

// The first longest run of consecutive i in [0, n) with in_run(i): {start, length} ({0, 0} when none).
template <class P>
std::pair<std::size_t, std::size_t> longest_run(std::size_t n, P in_run) {
  std::size_t best_start = 0, best_len = 0;
  for (std::size_t i = 0; i < n;) {
    if (!in_run(i)) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < n && in_run(j)) ++j;
    if (j - i > best_len) {
      best_len = j - i;
      best_start = i;
    }
    i = j;
  }
  return {best_start, best_len};
}

}  // namespace

ZeroOutputReading read_zero_output(const SweepRecord& r, double slope_fraction) {
  ZeroOutputReading z;
  const std::size_t n = r.size();
  if (n < 8) return z;
  z.sweep_rate_rad_per_s2 = slope(r, 0, n, r.input_rad_per_s);
  std::vector<double> diffs;
  diffs.reserve(n - 1);
  for (std::size_t i = 1; i < n; ++i) diffs.push_back(std::abs(r.output_rad_per_s[i] - r.output_rad_per_s[i - 1]));
  // MAD of differences of independent samples: sigma = 1.4826 median|d| / sqrt 2.
  z.noise_rad_per_s = 1.4826 * median(diffs) / std::sqrt(2.0);
  const double s_abs = std::abs(z.sweep_rate_rad_per_s2);
  if (s_abs == 0.0) return z;
  const double target = 0.1 * s_abs * r.block_s;
  const double w_noise = std::cbrt(12.0 * z.noise_rad_per_s * z.noise_rad_per_s / (target * target));
  const auto w = static_cast<std::size_t>(std::clamp(std::ceil(w_noise), 5.0, std::max(5.0, static_cast<double>(n) / 8.0)));
  z.window_blocks = static_cast<int>(w);
  std::size_t best_start = 0, best_len = 0;
  std::size_t lo_bound = 0;
  std::size_t hi_bound = n;  // the reading may not grow past these
  bool any_reset = false;
  for (std::int64_t c : r.resets) any_reset = any_reset || c > 0;
  if (r.resets.size() == n && any_reset) {
    // Longest run of blocks without a reset, strictly between two resets (or a record end).
    std::tie(best_start, best_len) = longest_run(n, [&r](std::size_t i) { return r.resets[i] == 0; });
    z.from_resets = true;
    lo_bound = best_start;
    hi_bound = best_start + best_len;
    // A run without resets is a lock only if the output did not follow the input there (a slow loop without any
    // crosstalk also resets rarely near zero rate): the slope over its central half must stay below the fraction
    // of the sweep rate, allowing 3 standard errors of noise.
    if (best_len >= 8) {
      const std::size_t a = best_start + best_len / 4;
      const std::size_t b = best_start + best_len - best_len / 4;
      const double m = static_cast<double>(b - a);
      const double se = z.noise_rad_per_s * std::sqrt(12.0 / (m * (m * m - 1.0))) / r.block_s;
      if (std::abs(slope(r, a, b, r.output_rad_per_s)) > slope_fraction * s_abs + 3.0 * se) best_len = 0;
    }
  } else {
    if (n < w + 2) return z;
    // locked[i]: the window centred on block i is locked.
    std::vector<char> locked(n, 0);
    for (std::size_t i = w / 2; i + (w - w / 2) <= n; ++i) {
      const double s = slope(r, i - w / 2, i - w / 2 + w, r.output_rad_per_s);
      locked[i] = std::abs(s) < slope_fraction * s_abs;
    }
    std::tie(best_start, best_len) = longest_run(n, [&locked](std::size_t i) { return locked[i] != 0; });
  }
  if (best_len < 4) return z;
  z.core_first = best_start;
  z.core_last = best_start + best_len;
  z.found = true;
  std::size_t a = best_start;
  std::size_t b = best_start + best_len - 1;
  {
    std::vector<double> core(r.output_rad_per_s.begin() + static_cast<std::ptrdiff_t>(a + best_len / 4),
                             r.output_rad_per_s.begin() + static_cast<std::ptrdiff_t>(a + best_len - best_len / 4));
    const double plateau = median(core);
    // Widen the run to every adjacent block whose output is no larger than the plateau's (what an observer reads
    // as "zero output"), and trim the ends that are larger: the slope window blurs the edges by w / 2.
    const double limit = std::abs(plateau) + std::max(4.0 * z.noise_rad_per_s, 0.1 * std::abs(plateau));
    auto quiet = [&](std::size_t i) { return std::abs(r.output_rad_per_s[i]) <= limit; };
    while (a > lo_bound && quiet(a - 1)) --a;
    while (b + 1 < hi_bound && quiet(b + 1)) ++b;
    while (b > a + 1 && !quiet(a)) ++a;
    while (b > a + 1 && !quiet(b)) --b;
    best_start = a;
    best_len = b - a + 1;
  }
  z.start_s = r.time_s[a] - 0.5 * r.block_s;
  z.end_s = r.time_s[b] + 0.5 * r.block_s;
  z.lower_rad_per_s = std::min(r.input_rad_per_s[a], r.input_rad_per_s[b]);
  z.upper_rad_per_s = std::max(r.input_rad_per_s[a], r.input_rad_per_s[b]);
  std::vector<double> mid(r.output_rad_per_s.begin() + static_cast<std::ptrdiff_t>(a + best_len / 4),
                          r.output_rad_per_s.begin() + static_cast<std::ptrdiff_t>(a + best_len - best_len / 4));
  z.plateau_rad_per_s = median(mid);
  return z;
}

double k_from_plateau(const ZeroOutputReading& z, double tau_s) {
  if (!z.found || z.plateau_rad_per_s == 0.0) return 0.0;
  const double k = tau_s * z.sweep_rate_rad_per_s2 / z.plateau_rad_per_s;
  return k > 0.0 ? k : 0.0;
}

}  // namespace foglab
