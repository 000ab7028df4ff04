// Allan deviation (analysis/allan_deviation.hpp) against its statistics:
//  - white rate noise sigma: ADEV(tau) = sigma / sqrt(tau f), each point inside its chi-squared interval, and the
//    68.3% interval covering the truth in 68.3% of independent records (binomial band);
//  - random-walk rate: sigma^2(m) = q (2 m^2 + 1) / (6 m) exactly for a discrete walk of step variance q;
//  - the estimator against a direct O(n m) overlapping computation on the real OCXO series;
//  - the modified deviation of white rate against its definition's weights.
#include "foglab/analysis/allan_deviation.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "foglab/analysis/integrated_angle.hpp"
#include "foglab/core/error.hpp"
#include "foglab/io/log_reader.hpp"

namespace foglab {
namespace {

IntegratedAngle integrate(const std::vector<double>& y) {
  IntegratedAngle a;
  a.reserve(y.size());
  for (double v : y) a.add(v);
  return a;
}

std::vector<double> white(std::size_t n, double sigma, std::uint64_t seed, double offset = 0.0) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, sigma);
  std::vector<double> y(n);
  for (double& v : y) v = offset + g(rng);
  return y;
}

TEST(AllanDeviation, TauGrids) {
  EXPECT_EQ(cluster_sizes(TauGrid::kOctave, 100, AllanKind::kOverlapping),
            (std::vector<std::int64_t>{1, 2, 4, 8, 16, 32}));
  EXPECT_EQ(cluster_sizes(TauGrid::kDecade, 100, AllanKind::kOverlapping),
            (std::vector<std::int64_t>{1, 2, 5, 10, 20, 50}));
  EXPECT_EQ(cluster_sizes(TauGrid::kAll, 9, AllanKind::kModified), (std::vector<std::int64_t>{1, 2, 3}));
  const double taus[] = {0.1, 1.0, 0.99};
  EXPECT_EQ(cluster_sizes_for_taus(taus, 0.1, 100, AllanKind::kOverlapping, "--taus"),
            (std::vector<std::int64_t>{1, 10}));
  const double bad[] = {100.0};
  EXPECT_THROW(cluster_sizes_for_taus(bad, 0.1, 100, AllanKind::kOverlapping, "--taus"), InputError);
}

TEST(AllanDeviation, WhiteRateInsideItsChiSquaredInterval) {
  const double sigma = 0.3, f = 100.0, tau0 = 1.0 / f;
  const auto y = white(1 << 16, sigma, 7, 1e4);  // a large offset must not cost digits
  const IntegratedAngle a = integrate(y);
  const auto ms = cluster_sizes(TauGrid::kOctave, static_cast<std::int64_t>(y.size()), AllanKind::kOverlapping);
  // 99.9% per point: over 16 correlated points the chance of any false alarm is below 2%.
  const auto c = allan_deviation(a.angle(), tau0, ms, AllanKind::kOverlapping, 0.999);
  ASSERT_EQ(c.size(), ms.size());
  for (const AllanPoint& p : c) {
    const double truth = sigma / std::sqrt(p.tau_s * f);
    EXPECT_LE(p.lower, truth) << "tau " << p.tau_s;
    EXPECT_GE(p.upper, truth) << "tau " << p.tau_s;
    if (p.m <= 256) {
      EXPECT_EQ(p.noise, NoiseType::kWhiteRate) << "tau " << p.tau_s;
    }
  }
}

TEST(AllanDeviation, IntervalCoverageMatchesItsConfidence) {
  // 400 independent records of 2048 samples; the 68.3% interval at m = 16 and m = 128 must hold the truth in a
  // binomial number of them: mean 0.683 n, sd sqrt(n p (1-p)) = 9.3; accept 4 sd.
  const int records = 400;
  const double sigma = 1.0;
  const std::int64_t ms[] = {1, 16, 128};
  int covered16 = 0, covered128 = 0;
  for (int r = 0; r < records; ++r) {
    const IntegratedAngle a = integrate(white(2048, sigma, 1000 + static_cast<std::uint64_t>(r)));
    const auto c = allan_deviation(a.angle(), 1.0, ms, AllanKind::kOverlapping, 0.683);
    covered16 += c[1].lower <= sigma / 4.0 && sigma / 4.0 <= c[1].upper;
    covered128 += c[2].lower <= sigma / std::sqrt(128.0) && sigma / std::sqrt(128.0) <= c[2].upper;
  }
  const double mean = 0.683 * records, sd = std::sqrt(records * 0.683 * 0.317);
  EXPECT_NEAR(covered16, mean, 4.0 * sd);
  EXPECT_NEAR(covered128, mean, 4.0 * sd);
}

TEST(AllanDeviation, RandomWalkRateFollowsTheExactDiscreteForm) {
  const double q = 1e-4;  // step variance per sample
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, std::sqrt(q));
  std::vector<double> y(1 << 17);
  double walk = 0.0;
  for (double& v : y) v = (walk += g(rng));
  const IntegratedAngle a = integrate(y);
  const std::int64_t ms[] = {4, 16, 64, 256};
  const auto c = allan_deviation(a.angle(), 1.0, ms, AllanKind::kOverlapping, 0.999);
  for (const AllanPoint& p : c) {
    const double md = static_cast<double>(p.m);
    const double truth = std::sqrt(q * (2 * md * md + 1) / (6 * md));
    EXPECT_LE(p.lower, truth) << "m " << p.m;
    EXPECT_GE(p.upper, truth) << "m " << p.m;
    EXPECT_EQ(p.noise, NoiseType::kRandomWalkRate) << "m " << p.m;
  }
}

// Mod sigma^2 of white rate from its definition: S_j = sum_{i=j}^{j+m-1} (x_{i+2m} - 2 x_{i+m} + x_i) is a
// weighted sum of the rates y_{j+u}, u in [0, 3m): weight = #{i : u in [i+m, i+2m)} - #{i : u in [i, i+m)}, i in
// [0, m). So Mod sigma^2 = sigma^2 sum_u w_u^2 / (2 m^4) (tends to sigma^2 / (2 m), half the ADEV^2).
double modified_white_variance(double sigma, std::int64_t m) {
  double sum = 0.0;
  for (std::int64_t u = 0; u < 3 * m; ++u) {
    std::int64_t w = 0;
    for (std::int64_t i = 0; i < m; ++i) w += (u >= i + m && u < i + 2 * m) - (u >= i && u < i + m);
    sum += static_cast<double>(w * w);
  }
  const double md = static_cast<double>(m);
  return sigma * sigma * sum / (2.0 * md * md * md * md);
}

TEST(AllanDeviation, ModifiedOfWhiteRate) {
  const double sigma = 2.0;
  const IntegratedAngle a = integrate(white(1 << 16, sigma, 11));
  const std::int64_t ms[] = {1, 8, 32, 64};
  EXPECT_NEAR(modified_white_variance(1.0, 1), 1.0, 1e-15);  // m = 1: the ADEV
  EXPECT_NEAR(modified_white_variance(1.0, 1000) * 2000.0, 1.0, 1e-3);
  const auto c = allan_deviation(a.angle(), 1.0, ms, AllanKind::kModified, 0.999);
  for (const AllanPoint& p : c) {
    const double truth = std::sqrt(modified_white_variance(sigma, p.m));
    EXPECT_LE(p.lower, truth) << "m " << p.m;
    EXPECT_GE(p.upper, truth) << "m " << p.m;
  }
}

// The textbook estimator, O(n m): overlapping averages of y, then half the mean squared difference m apart.
double direct_adev(const std::vector<double>& y, std::size_t m) {
  const std::size_t n = y.size();
  std::vector<double> avg(n - m + 1);
  for (std::size_t j = 0; j + m <= n; ++j) {
    double s = 0.0;
    for (std::size_t i = 0; i < m; ++i) s += y[j + i];
    avg[j] = s / static_cast<double>(m);
  }
  double sum = 0.0;
  std::size_t terms = 0;
  for (std::size_t j = 0; j + m < avg.size(); ++j) {
    const double d = avg[j + m] - avg[j];
    sum += d * d;
    ++terms;
  }
  return std::sqrt(sum / (2.0 * static_cast<double>(terms)));
}

TEST(AllanDeviation, OcxoAgainstDirectComputation) {
  auto r = open_log(FOGLAB_SOURCE_DIR "/data/ocxo_frequency.txt");
  r->select({0});
  const auto cols = read_all_columns(*r);
  ASSERT_EQ(cols[0].size(), 19982u);
  std::vector<double> y;
  for (double f : cols[0]) y.push_back((f - 1e7) / 1e7);  // fractional frequency
  const IntegratedAngle a = integrate(y);
  const auto ms = cluster_sizes(TauGrid::kOctave, static_cast<std::int64_t>(y.size()), AllanKind::kOverlapping);
  const auto c = allan_deviation(a.angle(), 1.0, ms, AllanKind::kOverlapping);
  for (const AllanPoint& p : c) {
    if (p.m > 1024) break;
    const double direct = direct_adev(y, static_cast<std::size_t>(p.m));
    // Both are sums of ~2e4 squares of differences of ~1e-12 relative to the 1 Hz offset removed by the series
    // itself: agreement to 1e-9 relative is the double-precision budget with margin.
    EXPECT_NEAR(p.deviation / direct, 1.0, 1e-9) << "m " << p.m;
  }
  // The series' own scale: an OCXO at 1 s is in the 1e-12 .. 1e-11 decade.
  EXPECT_GT(c[0].deviation, 1e-13);
  EXPECT_LT(c[0].deviation, 1e-10);
}

TEST(AllanDeviation, ThreadCountDoesNotChangeTheResult) {
  const IntegratedAngle a = integrate(white(1 << 18, 1.0, 5));
  const auto ms = cluster_sizes(TauGrid::kOctave, 1 << 18, AllanKind::kOverlapping);
  const auto one = allan_deviation(a.angle(), 1.0, ms, AllanKind::kOverlapping, 0.683, 1);
  const auto four = allan_deviation(a.angle(), 1.0, ms, AllanKind::kOverlapping, 0.683, 4);
  for (std::size_t i = 0; i < one.size(); ++i) EXPECT_EQ(one[i].deviation, four[i].deviation);
}

}  // namespace
}  // namespace foglab
