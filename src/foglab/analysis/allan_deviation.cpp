#include "foglab/analysis/allan_deviation.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <thread>

#include <boost/math/distributions/chi_squared.hpp>
#include <fmt/format.h>

#include "foglab/core/error.hpp"

namespace foglab {

std::int64_t max_cluster_size(std::int64_t samples, AllanKind kind) {
  return kind == AllanKind::kOverlapping ? samples / 2 : samples / 3;
}

std::vector<std::int64_t> cluster_sizes(TauGrid grid, std::int64_t samples, AllanKind kind) {
  const std::int64_t top = max_cluster_size(samples, kind);
  std::vector<std::int64_t> out;
  switch (grid) {
    case TauGrid::kOctave:
      for (std::int64_t m = 1; m <= top; m *= 2) out.push_back(m);
      break;
    case TauGrid::kDecade:
      for (std::int64_t d = 1; d <= top; d *= 10) {
        for (std::int64_t f : {1, 2, 5}) {
          if (f * d <= top) out.push_back(f * d);
        }
      }
      break;
    case TauGrid::kAll:
      for (std::int64_t m = 1; m <= top; ++m) out.push_back(m);
      break;
  }
  return out;
}

std::vector<std::int64_t> cluster_sizes_for_taus(std::span<const double> taus_s, double tau0_s, std::int64_t samples,
                                                 AllanKind kind, const std::string& option) {
  const std::int64_t top = max_cluster_size(samples, kind);
  std::set<std::int64_t> out;
  for (double tau : taus_s) {
    const double m = std::round(tau / tau0_s);
    if (!(m >= 1.0) || m > static_cast<double>(top)) {
      throw InputError(fmt::format("{}: tau {:g} s is outside [{:g}, {:g}] s for this log", option, tau, tau0_s,
                                   static_cast<double>(top) * tau0_s));
    }
    out.insert(static_cast<std::int64_t>(m));
  }
  return {out.begin(), out.end()};
}

// Compiled for AVX2 and plain x86-64, chosen at load time (the sum is the same in both: four fixed partial sums).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("avx2", "default")))
#endif
double overlapping_allan_variance(std::span<const double> x, std::int64_t m) {
  const auto n = static_cast<std::int64_t>(x.size());
  const std::int64_t terms = n - 2 * m;
  FOGLAB_CHECK(m >= 1 && terms >= 1, "cluster size out of range");
  const double* a = x.data();
  const double* b = x.data() + m;
  const double* c = x.data() + 2 * m;
  // Four partial sums: independent chains for the FPU, and shorter error chains.
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  std::int64_t i = 0;
  for (; i + 4 <= terms; i += 4) {
    const double d0 = c[i] - 2.0 * b[i] + a[i];
    const double d1 = c[i + 1] - 2.0 * b[i + 1] + a[i + 1];
    const double d2 = c[i + 2] - 2.0 * b[i + 2] + a[i + 2];
    const double d3 = c[i + 3] - 2.0 * b[i + 3] + a[i + 3];
    s0 += d0 * d0;
    s1 += d1 * d1;
    s2 += d2 * d2;
    s3 += d3 * d3;
  }
  for (; i < terms; ++i) {
    const double d = c[i] - 2.0 * b[i] + a[i];
    s0 += d * d;
  }
  const double md = static_cast<double>(m);
  return ((s0 + s1) + (s2 + s3)) / (2.0 * md * md * static_cast<double>(terms));
}

double modified_allan_variance(std::span<const double> x, std::int64_t m) {
  const auto n = static_cast<std::int64_t>(x.size());
  const std::int64_t terms = n - 3 * m + 1;
  FOGLAB_CHECK(m >= 1 && terms >= 1, "cluster size out of range");
  auto d = [&](std::int64_t i) { return x[i + 2 * m] - 2.0 * x[i + m] + x[i]; };
  double s = 0.0;
  for (std::int64_t i = 0; i < m; ++i) s += d(i);
  double sum = s * s;
  for (std::int64_t j = 1; j < terms; ++j) {
    s += d(j + m - 1) - d(j - 1);
    sum += s * s;
  }
  const double md = static_cast<double>(m);
  return sum / (2.0 * md * md * md * md * static_cast<double>(terms));
}

double equivalent_dof(NoiseType noise, std::int64_t angle_points, std::int64_t m) {
  const double n = static_cast<double>(angle_points);
  const double md = static_cast<double>(m);
  double edf = 1.0;
  switch (noise) {
    case NoiseType::kWhiteAngle: edf = (n + 1.0) * (n - 2.0 * md) / (2.0 * (n - md)); break;
    case NoiseType::kWhiteRate:
      edf = (3.0 * (n - 1.0) / (2.0 * md) - 2.0 * (n - 2.0) / n) * 4.0 * md * md / (4.0 * md * md + 5.0);
      break;
    case NoiseType::kFlickerRate:
      edf = m == 1 ? 2.0 * (n - 2.0) * (n - 2.0) / (2.3 * n - 4.9) : 5.0 * n * n / (4.0 * md * (n + 3.0 * md));
      break;
    case NoiseType::kRandomWalkRate:
      edf = (n - 2.0) / md * ((n - 1.0) * (n - 1.0) - 3.0 * md * (n - 1.0) + 4.0 * md * md) / ((n - 3.0) * (n - 3.0));
      break;
  }
  // The forms are asymptotic; never claim more than the number of summands nor less than one degree.
  const double terms = std::max(1.0, n - 2.0 * md);
  return std::clamp(edf, 1.0, terms);
}

const char* noise_type_name(NoiseType noise) {
  switch (noise) {
    case NoiseType::kWhiteAngle: return "white_angle";
    case NoiseType::kWhiteRate: return "white_rate";
    case NoiseType::kFlickerRate: return "flicker_rate";
    case NoiseType::kRandomWalkRate: return "random_walk_rate";
  }
  return "?";
}

namespace {

// Lag-1 autocorrelation noise identification (Riley & Greenhall, PTTI 2004) on the cluster averages of rate
//   z_j = (x_{(j+1)m} - x_{jm}) / m:
// difference z until delta = r1 / (1 + r1) < 1/4 (at most twice); then p = -2 (delta + d) and alpha = round(p).
// White rate gives r1 = 0 (alpha 0), white angle r1 = -1/2 (alpha 2), random-walk rate needs one difference
// (alpha -2). r1 of white noise scatters by 1/sqrt(count); 100 averages keep a white-rate tau from passing for
// white angle (r1 <= -1/3) at over 3 sigma, so fewer return nullopt. Uses at most the first 65536 averages.
std::optional<NoiseType> identify_noise(std::span<const double> x, std::int64_t m) {
  const auto count = std::min<std::int64_t>((static_cast<std::int64_t>(x.size()) - 1) / m, 65536);
  if (count < 100) return std::nullopt;
  std::vector<double> z(static_cast<std::size_t>(count));
  for (std::int64_t j = 0; j < count; ++j) z[static_cast<std::size_t>(j)] = (x[(j + 1) * m] - x[j * m]);
  double p = 0.0;
  for (int d = 0; d <= 2; ++d) {
    double mean = 0.0;
    for (double v : z) mean += v;
    mean /= static_cast<double>(z.size());
    double num = 0.0, den = 0.0;
    for (std::size_t i = 0; i < z.size(); ++i) {
      den += (z[i] - mean) * (z[i] - mean);
      if (i + 1 < z.size()) num += (z[i] - mean) * (z[i + 1] - mean);
    }
    const double r1 = den > 0.0 ? num / den : 0.0;
    const double delta = r1 / (1.0 + r1);
    if (delta < 0.25 || d == 2) {
      p = -2.0 * (delta + d);
      break;
    }
    for (std::size_t i = 0; i + 1 < z.size(); ++i) z[i] = z[i + 1] - z[i];
    z.pop_back();
  }
  const long alpha = std::lround(p);
  if (alpha >= 1) return NoiseType::kWhiteAngle;
  if (alpha == 0) return NoiseType::kWhiteRate;
  if (alpha == -1) return NoiseType::kFlickerRate;
  return NoiseType::kRandomWalkRate;
}

}  // namespace

std::vector<AllanPoint> allan_deviation(std::span<const double> angle, double tau0_s,
                                        std::span<const std::int64_t> cluster_sizes, AllanKind kind,
                                        double confidence, unsigned threads) {
  FOGLAB_CHECK(tau0_s > 0.0, "tau0 must be positive");
  FOGLAB_CHECK(confidence > 0.0 && confidence < 1.0, "confidence in (0, 1)");
  const auto n = static_cast<std::int64_t>(angle.size());
  std::vector<std::int64_t> ms(cluster_sizes.begin(), cluster_sizes.end());
  std::sort(ms.begin(), ms.end());
  ms.erase(std::unique(ms.begin(), ms.end()), ms.end());
  std::vector<AllanPoint> out(ms.size());
  for (std::size_t i = 0; i < ms.size(); ++i) {
    out[i].m = ms[i];
    out[i].tau_s = static_cast<double>(ms[i]) * tau0_s;
    out[i].terms = kind == AllanKind::kOverlapping ? n - 2 * ms[i] : n - 3 * ms[i] + 1;
    FOGLAB_CHECK(ms[i] >= 1 && out[i].terms >= 1, "cluster size out of range");
  }

  // The work per tau is the same (O(N)), so a strided split balances; each tau is computed by one thread.
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, out.size()));
  if (static_cast<double>(n) * static_cast<double>(out.size()) < 4e6) threads = 1;
  auto work = [&](unsigned t) {
    for (std::size_t i = t; i < out.size(); i += std::max(1u, threads)) {
      const double var = kind == AllanKind::kOverlapping ? overlapping_allan_variance(angle, out[i].m)
                                                         : modified_allan_variance(angle, out[i].m);
      out[i].deviation = std::sqrt(var);
    }
  };
  if (threads <= 1) {
    work(0);
  } else {
    std::vector<std::jthread> pool;
    for (unsigned t = 0; t < threads; ++t) pool.emplace_back(work, t);
  }

  // Noise type by lag-1 autocorrelation; where too few averages remain, the type found at the tau below. Longer
  // taus never go back to a whiter type (the terms of a gyro take over from white angle to random-walk rate as tau
  // grows): a misread white angle at long tau would claim an edf of N/2 instead of ~N/m.
  const double lo = (1.0 - confidence) / 2.0;
  const double hi = 1.0 - lo;
  NoiseType last = NoiseType::kWhiteRate;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (auto t = identify_noise(angle, out[i].m)) last = i == 0 ? *t : std::max(*t, last);
    out[i].noise = last;
    out[i].edf = equivalent_dof(out[i].noise, n, out[i].m);
    const boost::math::chi_squared_distribution<double> chi2(out[i].edf);
    out[i].lower = out[i].deviation * std::sqrt(out[i].edf / boost::math::quantile(chi2, hi));
    out[i].upper = out[i].deviation * std::sqrt(out[i].edf / boost::math::quantile(chi2, lo));
  }
  return out;
}

}  // namespace foglab
