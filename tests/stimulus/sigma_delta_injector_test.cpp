// The injector's header claims: evenness of the one-LSB steps, achieved rate within one LSB / n of the request over
// any n taus, q / q+1 steps for larger rates, and the DAC's wrap.
#include "foglab/stimulus/sigma_delta_injector.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace foglab {
namespace {

TEST(SigmaDeltaInjector, OneLsbStepsAreSpreadEvenly) {
  // m of n steps are 1 LSB; the gaps between them take at most two values, one apart.
  for (double rate : {0.0053, 0.25, 1.0 / 3.0, 0.5, 0.9999, 0.37}) {
    SigmaDeltaInjector inj(injector_rate_word(rate));
    std::vector<long> ones;
    for (long i = 0; i < 200000; ++i) {
      const std::int64_t s = inj.step();
      ASSERT_TRUE(s == 0 || s == 1) << rate;
      if (s == 1) ones.push_back(i);
    }
    ASSERT_GT(ones.size(), 10u);
    long lo = ones[1] - ones[0];
    long hi = lo;
    for (std::size_t i = 2; i < ones.size(); ++i) {
      lo = std::min(lo, ones[i] - ones[i - 1]);
      hi = std::max(hi, ones[i] - ones[i - 1]);
    }
    EXPECT_LE(hi - lo, 1) << rate;
    EXPECT_NEAR(1.0 / rate, 0.5 * static_cast<double>(lo + hi), 0.5 + 1e-9) << rate;
  }
}

TEST(SigmaDeltaInjector, AchievedRateWithinOneLsbOverNOfTheRequest) {
  // Over any window of n taus the steps sum to n W / 2^F within one LSB, from any starting point.
  for (double rate : {0.0053, -0.0053, 0.7, 2.4, -3.75, 1e-6}) {
    const std::int64_t w = injector_rate_word(rate);
    const double exact = static_cast<double>(w) / static_cast<double>(SigmaDeltaInjector::kOne);
    EXPECT_NEAR(exact, rate, 0.5 / static_cast<double>(SigmaDeltaInjector::kOne));
    SigmaDeltaInjector inj(w);
    for (int skip = 0; skip < 3; ++skip) {
      for (long n : {1L, 7L, 1000L, 123457L}) {
        std::int64_t sum = 0;
        for (long i = 0; i < n; ++i) sum += inj.step();
        EXPECT_LT(std::abs(static_cast<double>(sum) - exact * static_cast<double>(n)), 1.0) << rate << " " << n;
      }
    }
  }
}

TEST(SigmaDeltaInjector, LargerRatesStepByQOrQPlusOne) {
  SigmaDeltaInjector inj(injector_rate_word(2.25));
  int counts[5] = {0, 0, 0, 0, 0};
  for (int i = 0; i < 4000; ++i) {
    const std::int64_t s = inj.step();
    ASSERT_TRUE(s == 2 || s == 3);
    ++counts[s];
  }
  EXPECT_EQ(counts[3], 1000);  // exactly one in four
  SigmaDeltaInjector neg(injector_rate_word(-0.25));
  for (int i = 0; i < 100; ++i) {
    const std::int64_t s = neg.step();
    ASSERT_TRUE(s == -1 || s == 0);
  }
}

TEST(SigmaDeltaInjector, IsConstexprAndCopiesContinueIdentically) {
  constexpr auto first_steps = [] {
    SigmaDeltaInjector inj(injector_rate_word(0.5));
    std::int64_t a = inj.step();
    std::int64_t b = inj.step();
    return a * 10 + b;
  }();
  static_assert(first_steps == 1);  // 0 then 1
  SigmaDeltaInjector a(injector_rate_word(0.123));
  for (int i = 0; i < 77; ++i) a.step();
  SigmaDeltaInjector b = a;
  for (int i = 0; i < 10000; ++i) ASSERT_EQ(a.step(), b.step());
}

TEST(InjectorDac, WrapsAtTwoToTheN) {
  InjectorDac dac(15);
  EXPECT_EQ(dac.step(32767), 32767u);
  EXPECT_EQ(dac.step(1), 0u);
  EXPECT_EQ(dac.step(-1), 32767u);
}

TEST(SigmaDeltaInjector, RateWordSaturatesAndIgnoresNaN) {
  EXPECT_EQ(injector_rate_word(std::nan("")), 0);
  EXPECT_EQ(injector_rate_word(1e300), injector_rate_word(1073741824.0));
}

TEST(InjectorReferenceCode, FullScaleFollowsTheTrim) {
  // ref = clamp(2^(R-1) + floor(t / 2^(f-R+1)), 0, 2^R - 1): the full scale (1 + t 2^-f) of mid-scale, R = 16, f = 30.
  constexpr int kR = 16;
  constexpr int kF = 30;
  EXPECT_EQ(injector_reference_code(0, true, kR, kF), 32768u);
  EXPECT_EQ(injector_reference_code(123456789, false, kR, kF), 32768u);  // not tracking: nominal
  // +1 % of full scale: t = 0.01 2^30, ref = 32768 (1.01) to the floor of one code.
  const auto t = static_cast<std::int64_t>(0.01 * 0x1.0p30);
  EXPECT_EQ(injector_reference_code(t, true, kR, kF), 32768u + 327u);
  EXPECT_EQ(injector_reference_code(-1, true, kR, kF), 32767u);  // floor, not truncation
  EXPECT_EQ(injector_reference_code(std::int64_t{1} << 40, true, kR, kF), 65535u);     // clamped high
  EXPECT_EQ(injector_reference_code(-(std::int64_t{1} << 40), true, kR, kF), 0u);      // clamped low
}

}  // namespace
}  // namespace foglab
