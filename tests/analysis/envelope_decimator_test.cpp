// The min/max-envelope decimation of analysis/envelope_decimator.hpp: at most max_points buckets of
// b = ceil(n / max_points) consecutive samples, the envelope of each holding every one of its samples, the means
// exact, the identity for b = 1, NaN skipped, and the streaming and span forms identical; the growing form.
#include "foglab/analysis/envelope_decimator.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace foglab {
namespace {

struct Trace {
  std::vector<double> x, y;
};

// A noisy sawtooth with isolated spikes: the case a plain mean or stride decimation would hide.
Trace spiky_trace(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.1);
  Trace t;
  for (std::size_t i = 0; i < n; ++i) {
    t.x.push_back(0.01 * static_cast<double>(i));
    double y = std::fmod(0.003 * static_cast<double>(i), 1.0) + noise(rng);
    if (i % 9973 == 17) y += 50.0;
    if (i % 7919 == 3) y -= 40.0;
    t.y.push_back(y);
  }
  return t;
}

TEST(EnvelopeDecimator, EveryBucketsEnvelopeHoldsEachOfItsSamples) {
  for (const std::size_t n : {1u, 5u, 4000u, 4001u, 123457u, 1000000u}) {
    for (const std::size_t max_points : {1u, 7u, 4000u}) {
      const Trace t = spiky_trace(n, static_cast<unsigned>(n + max_points));
      const DecimatedSeries d = decimate_envelope(t.x, t.y, max_points);
      const std::size_t b = (n + max_points - 1) / max_points;
      ASSERT_EQ(d.bucket, b);
      ASSERT_LE(d.size(), max_points);
      ASSERT_EQ(d.size(), (n + b - 1) / b);  // every sample is in a bucket
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = i / b;
        ASSERT_LE(d.min[j], t.y[i]) << "n " << n << " sample " << i;
        ASSERT_GE(d.max[j], t.y[i]) << "n " << n << " sample " << i;
      }
      // The envelope is tight: each bucket's min and max are samples of it, and its means are the samples' means
      // (the same sums in the same order: equal to the bit).
      for (std::size_t j = 0; j < d.size(); ++j) {
        const std::size_t first = j * b;
        const std::size_t last = std::min(n, first + b);
        double lo = t.y[first], hi = t.y[first], sum = 0.0, sum_x = 0.0;
        for (std::size_t i = first; i < last; ++i) {
          lo = std::min(lo, t.y[i]);
          hi = std::max(hi, t.y[i]);
          sum += t.y[i];
          sum_x += t.x[i];
        }
        const double count = static_cast<double>(last - first);
        ASSERT_EQ(d.min[j], lo);
        ASSERT_EQ(d.max[j], hi);
        ASSERT_EQ(d.y[j], sum / count);
        ASSERT_EQ(d.x[j], sum_x / count);
      }
    }
  }
}

TEST(EnvelopeDecimator, SpikesSurviveAMillionToFourThousand) {
  const Trace t = spiky_trace(1000000, 3);
  const DecimatedSeries d = decimate_envelope(t.x, t.y, 4000);
  double hi = -1e300, lo = 1e300;
  for (std::size_t j = 0; j < d.size(); ++j) {
    hi = std::max(hi, d.max[j]);
    lo = std::min(lo, d.min[j]);
  }
  double true_hi = -1e300, true_lo = 1e300;
  for (double y : t.y) {
    true_hi = std::max(true_hi, y);
    true_lo = std::min(true_lo, y);
  }
  EXPECT_EQ(hi, true_hi);
  EXPECT_EQ(lo, true_lo);
  EXPECT_GT(hi, 45.0);  // the +50 spikes are there (sawtooth < 1, noise 0.1)
}

TEST(EnvelopeDecimator, IdentityWhenItFits) {
  const Trace t = spiky_trace(999, 5);
  const DecimatedSeries d = decimate_envelope(t.x, t.y, 1000);
  ASSERT_EQ(d.bucket, 1u);
  EXPECT_EQ(d.x, t.x);
  EXPECT_EQ(d.y, t.y);
  EXPECT_EQ(d.min, t.y);
  EXPECT_EQ(d.max, t.y);
}

TEST(EnvelopeDecimator, StreamingEqualsSpanAndNanIsSkipped) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> x{0, 1, 2, 3, 4, 5, 6, 7}, y{1, nan, 3, 5, nan, nan, -2, 4};
  EnvelopeDecimator s(x.size(), 3);  // b = 3: {1, nan, 3}, {5, nan, nan}, {-2, 4}
  for (std::size_t i = 0; i < x.size(); ++i) s.add(x[i], y[i]);
  const DecimatedSeries a = s.finish();
  const DecimatedSeries b = decimate_envelope(x, y, 3);
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.y, (std::vector<double>{2.0, 5.0, 1.0}));
  EXPECT_EQ(a.min, (std::vector<double>{1.0, 5.0, -2.0}));
  EXPECT_EQ(a.max, (std::vector<double>{3.0, 5.0, 4.0}));
  EXPECT_EQ(a.x, (std::vector<double>{1.0, 4.0, 6.5}));
  const DecimatedSeries gap = decimate_envelope(std::vector<double>{0, 1}, std::vector<double>{nan, nan}, 1);
  EXPECT_TRUE(std::isnan(gap.y[0]) && std::isnan(gap.min[0]) && std::isnan(gap.max[0]));
}

// Growing (the total unknown): b the smallest power of two with at most C = max_points (rounded down to even)
// complete buckets, bucket j holding samples [j b, (j + 1) b): its min and max are those samples' (to the bit), its
// means theirs to rounding (pairwise means of means), every sample inside its envelope, at most max_points buckets.
TEST(EnvelopeDecimator, GrowingKeepsPowerOfTwoBucketsOfTheirSamples) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const std::size_t n : {1u, 3u, 8u, 4000u, 4001u, 123457u}) {
    for (const std::size_t max_points : {2u, 7u, 4000u}) {
      Trace t = spiky_trace(n, static_cast<unsigned>(n + 31 * max_points));
      for (std::size_t i = 5; i < n; i += 101) t.y[i] = nan;  // NaNs left out, as in the fixed mode
      EnvelopeDecimator g = EnvelopeDecimator::growing(max_points);
      for (std::size_t i = 0; i < n; ++i) g.add(t.x[i], t.y[i]);
      const DecimatedSeries d = g.finish();
      const std::size_t c = max_points - max_points % 2;
      std::size_t b = 1;
      while (n / b >= c) b *= 2;  // merged whenever the complete buckets reached C
      ASSERT_EQ(d.bucket, b) << n << " " << max_points;
      ASSERT_LE(d.size(), max_points);
      ASSERT_EQ(d.size(), (n + b - 1) / b);
      for (std::size_t j = 0; j < d.size(); ++j) {
        const std::size_t first = j * b;
        const std::size_t last = std::min(n, first + b);
        double lo = 1e300, hi = -1e300, sum = 0.0, sum_x = 0.0, finite = 0.0;
        for (std::size_t i = first; i < last; ++i) {
          sum_x += t.x[i];
          if (std::isnan(t.y[i])) continue;
          lo = std::min(lo, t.y[i]);
          hi = std::max(hi, t.y[i]);
          sum += t.y[i];
          finite += 1.0;
        }
        if (finite == 0.0) {  // a bucket of one NaN: a gap
          ASSERT_TRUE(std::isnan(d.y[j]) && std::isnan(d.min[j]) && std::isnan(d.max[j]));
          continue;
        }
        ASSERT_EQ(d.min[j], lo);
        ASSERT_EQ(d.max[j], hi);
        ASSERT_NEAR(d.y[j], sum / finite, 1e-12 * (1.0 + std::abs(hi) + std::abs(lo)));
        ASSERT_NEAR(d.x[j], sum_x / static_cast<double>(last - first), 1e-12 * (1.0 + std::abs(t.x[last - 1])));
      }
    }
  }
  EXPECT_THROW((void)EnvelopeDecimator::growing(1), std::exception);
}

}  // namespace
}  // namespace foglab
