// core/rng.hpp: known answers from the published algorithms, and the statistics of its Gaussian and uniform output.
#include "foglab/core/rng.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

namespace foglab {
namespace {

TEST(Rng, Splitmix64MatchesItsReferenceOutput) {
  // The first outputs of splitmix64 from state 0, as published with the reference C source
  // (https://prng.di.unimi.it/splitmix64.c; the values every port checks against).
  std::uint64_t state = 0;
  EXPECT_EQ(splitmix64(state), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(splitmix64(state), 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(splitmix64(state), 0x06C45D188009454FULL);
}

TEST(Rng, Xoshiro256ppStreamsMatchTheReferenceAlgorithm) {
  // From tests/core/rng_reference.py: the reference C code of xoshiro256++ and splitmix64 (Blackman & Vigna)
  // transcribed to Python, checked there against the published outputs from the state {1, 2, 3, 4}
  // (41943041, 58720359, ...), seeded as rng.hpp documents (splitmix64 from seed ^ 0xD1B54A32D192ED03 (id + 1)).
  struct Known {
    std::uint64_t seed, stream;
    std::array<std::uint64_t, 5> first;
  };
  for (const Known& k : {Known{1, 0, {0x4A36B94F50CAEB84ULL, 0x185A92840AE24E8CULL, 0x85959B7877312501ULL,
                                       0x3A928F0116865838ULL, 0x879C87AD0C5D2133ULL}},
                         Known{42, 1, {0x840001DC19D0E15CULL, 0xAC1C2C6CF0055A4DULL, 0x56459BFA1E82315AULL,
                                        0xF3170C8486921DA4ULL, 0x6CD39E52FFF3B791ULL}},
                         Known{0, 3, {0xA60DBA51F1C22799ULL, 0x4F04294A5703ED21ULL, 0x000B0C135BACB8AFULL,
                                       0xD7AA30B197C2EAACULL, 0x40DBA924ECB00CA2ULL}}}) {
    Xoshiro256pp g(k.seed, k.stream);
    for (std::uint64_t want : k.first) EXPECT_EQ(g(), want) << "seed " << k.seed << " stream " << k.stream;
    // uniform01 takes the top 53 bits: (x >> 11) 2^-53.
    Xoshiro256pp u(k.seed, k.stream);
    EXPECT_EQ(u.uniform01(), static_cast<double>(k.first[0] >> 11) * 0x1.0p-53);
  }
}

// Phi(x) = P(Z <= x) for Z ~ N(0, 1).
double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

TEST(Rng, GaussianMatchesTheNormalDistribution) {
  // n draws of N(0, 1) for three seeds / streams:
  //  - Kolmogorov-Smirnov: sqrt(n) D_n exceeds 1.95 with probability 0.001 (the Kolmogorov distribution);
  //  - tails: the count beyond +-x is binomial(n, p = 2 (1 - Phi(x))), sd sqrt(n p (1 - p)); accept 5 sd;
  //  - lag-1 autocorrelation of independent draws: sd 1 / sqrt(n); accept 5 sd.
  const int n = 200'000;
  for (const auto [seed, stream] : {std::array<std::uint64_t, 2>{1, 1}, {12345, 2}, {7, 4}}) {
    GaussianStream g(seed, stream);
    std::vector<double> z(n);
    for (double& x : z) x = g();
    double lag1 = 0.0;
    for (int i = 1; i < n; ++i) lag1 += z[static_cast<std::size_t>(i)] * z[static_cast<std::size_t>(i - 1)];
    EXPECT_NEAR(lag1 / (n - 1), 0.0, 5.0 / std::sqrt(n)) << seed;
    for (double x : {1.0, 2.0, 3.0}) {
      const double p = 2.0 * (1.0 - normal_cdf(x));
      const auto beyond = std::count_if(z.begin(), z.end(), [x](double v) { return std::abs(v) > x; });
      EXPECT_NEAR(static_cast<double>(beyond), n * p, 5.0 * std::sqrt(n * p * (1.0 - p))) << seed << " x " << x;
    }
    std::sort(z.begin(), z.end());
    double d = 0.0;
    for (int i = 0; i < n; ++i) {
      const double f = normal_cdf(z[static_cast<std::size_t>(i)]);
      d = std::max({d, (i + 1.0) / n - f, f - static_cast<double>(i) / n});
    }
    EXPECT_LT(std::sqrt(n) * d, 1.95) << seed;
  }
}

TEST(Rng, FillScalesBySigmaAndUniformHasItsMoments) {
  // fill(out, sigma): N(0, sigma^2); the mean square of n draws has relative sd sqrt(2 / n). uniform01 on [0, 1):
  // the mean of n draws is 1/2 with sd 1 / sqrt(12 n); the mean of (U - 1/2)^2 is 1/12 with sd sqrt(1 / (180 n)),
  // since Var (U - 1/2)^2 = E (U - 1/2)^4 - (1/12)^2 = 1/80 - 1/144 = 1/180. Accept 5 sd.
  const int n = 200'000;
  GaussianStream g(3, 0);
  std::vector<double> out(n);
  const double sigma = 2.5e-3;
  g.fill(out, sigma);
  double s2 = 0.0;
  for (double x : out) s2 += x * x;
  EXPECT_NEAR(s2 / n / (sigma * sigma), 1.0, 5.0 * std::sqrt(2.0 / n));
  Xoshiro256pp u(9, 5);
  double s = 0.0;
  double v = 0.0;
  double lo = 1.0;
  double hi = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = u.uniform01();
    s += x;
    v += (x - 0.5) * (x - 0.5);
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  EXPECT_NEAR(s / n, 0.5, 5.0 / std::sqrt(12.0 * n));
  EXPECT_NEAR(v / n, 1.0 / 12.0, 5.0 / std::sqrt(180.0 * n));
  EXPECT_GE(lo, 0.0);
  EXPECT_LT(hi, 1.0);
}

TEST(Rng, GaussianMomentsWithinTheirStatisticalBands) {
  // For n samples of N(0, 1): the mean has sd 1/sqrt(n), the variance sd sqrt(2/n), the kurtosis E z^4 = 3 with sd
  // sqrt(96/n). Accept 5 sd.
  GaussianStream g(11, 0);
  const int n = 1'000'000;
  double s1 = 0.0;
  double s2 = 0.0;
  double s4 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double z = g();
    s1 += z;
    s2 += z * z;
    s4 += z * z * z * z;
  }
  EXPECT_NEAR(s1 / n, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(s2 / n, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(s4 / n, 3.0, 5.0 * std::sqrt(96.0 / n));
}

TEST(Rng, SeedsAndStreamsAreDistinctAndReproducible) {
  Xoshiro256pp a(1, 0);
  Xoshiro256pp b(1, 0);
  Xoshiro256pp c(1, 1);
  Xoshiro256pp d(2, 0);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(a(), b());
  EXPECT_NE(a(), c());
  EXPECT_NE(b(), d());
}

TEST(Rng, CopyMidStreamContinuesIdentically) {
  GaussianStream g(5, 2);
  for (int i = 0; i < 1001; ++i) g();
  GaussianStream h = g;
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(g(), h());
}

}  // namespace
}  // namespace foglab
