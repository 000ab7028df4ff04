#include "foglab/core/rng.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace foglab {
namespace {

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
