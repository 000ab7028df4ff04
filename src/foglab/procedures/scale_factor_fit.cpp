#include "foglab/procedures/scale_factor_fit.hpp"

#include <algorithm>
#include <cmath>

namespace foglab {
namespace {

// Without resets, a stretch of record blocks holds this many periods.
constexpr double kChunkPeriods = 10.0;
constexpr std::size_t kMinPeriods = 4;

// P / T (see the header); 0 inside the band. k < 0 mirrors the wrap.
double period_ratio(double w, double h, RampReset arch, int sign) {
  if (sign < 0 && arch == RampReset::kWrap) w = -w;
  const double aw = std::abs(w);
  switch (arch) {
    case RampReset::kBipolar: return aw > h ? std::log(aw / (aw - h)) : 0.0;
    case RampReset::kCentered: return aw > 0.5 * h ? std::log((aw + 0.5 * h) / (aw - 0.5 * h)) : 0.0;
    case RampReset::kWrap:
      if (w > 0.0) return std::log((w + h) / w);
      return w < -h ? std::log(aw / (aw - h)) : 0.0;
  }
  return 0.0;
}

// The span h and the band [lo, hi] in Omega_in of a band of this half width: bipolar (-h, h), centered and wrap
// h = 2 half, [-h/2, h/2) and (-h, 0] (k < 0: [0, h)).
struct Span {
  double h, lo, hi;
};
Span span_of(double half, RampReset arch, int sign) {
  switch (arch) {
    case RampReset::kBipolar: return {half, -half, half};
    case RampReset::kCentered: return {2.0 * half, -half, half};
    case RampReset::kWrap: return sign < 0 ? Span{2.0 * half, 0.0, 2.0 * half} : Span{2.0 * half, -2.0 * half, 0.0};
  }
  return {half, -half, half};
}

struct Sums {
  double ym = 0.0, mm = 0.0, yy = 0.0;
  std::size_t n = 0;
  void add(double y, double m) {
    ym += y * m;
    mm += m * m;
    yy += y * y;
    ++n;
  }
};

}  // namespace

std::optional<double> sawtooth_mean_rad_per_s(double w, double h, RampReset arch, int sign) {
  const double ratio = period_ratio(w, h, arch, sign);
  if (!(ratio > 0.0) || !std::isfinite(ratio)) return std::nullopt;
  return (w > 0.0 ? 1.0 : -1.0) * h / ratio;
}

double band_center_in_loop_rad_per_s(double half, RampReset arch, int sign) {
  const Span s = span_of(half, arch, sign);
  return 0.5 * (s.lo + s.hi);
}

std::optional<ScaleFactorFit> fit_scale_factor(const SweepLog& log, const std::vector<std::size_t>& resets,
                                               const SweepRecord& rec, double half, double bias, double tc,
                                               RampReset arch, int sign) {
  if (!(half > 0.0)) return std::nullopt;
  const Span s = span_of(half, arch, sign);
  const auto far = [&](double w) { return w < s.lo - 0.5 * half || w > s.hi + 0.5 * half; };
  Sums sums;
  // y and m of one stretch, when far and unlocked.
  const auto add = [&](double y, double w_mean) {
    if (!far(w_mean)) return;
    if (const auto m = sawtooth_mean_rad_per_s(w_mean, s.h, arch, sign)) sums.add(y, *m);
  };
  if (resets.size() >= 2) {
    for (std::size_t j = 1; j < resets.size(); ++j) {
      double y = 0.0, w = 0.0;
      for (std::size_t i = resets[j - 1] + 1; i <= resets[j]; ++i) {
        y += log.output_rad_per_s[i];
        w += log.applied_rad_per_s[i] + bias;
      }
      const auto n = static_cast<double>(resets[j] - resets[j - 1]);
      add(y / n, w / n);
    }
  } else {
    double y = 0.0, w = 0.0, periods = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < rec.size(); ++i) {
      const double wi = rec.input_rad_per_s[i] + bias;
      const double ratio = period_ratio(wi, s.h, arch, sign);
      if (!far(wi) || !(ratio > 0.0)) {
        y = w = periods = 0.0;
        n = 0;
        continue;
      }
      y += rec.output_rad_per_s[i];
      w += wi;
      ++n;
      periods += rec.block_s / (tc * ratio);
      if (periods >= kChunkPeriods) {
        add(y / static_cast<double>(n), w / static_cast<double>(n));
        y = w = periods = 0.0;
        n = 0;
      }
    }
  }
  if (sums.n < kMinPeriods || !(sums.mm > 0.0)) return std::nullopt;
  const double gain = sums.ym / sums.mm;
  // Residual sum of squares: sum (y - g m)^2 = yy - 2 g ym + g^2 mm.
  const double rss = std::max(0.0, sums.yy - 2.0 * gain * sums.ym + gain * gain * sums.mm);
  const double s2 = rss / static_cast<double>(sums.n - 1);
  return ScaleFactorFit{gain - 1.0, std::sqrt(s2 / sums.mm), sums.n};
}

}  // namespace foglab
