#include "foglab/loop/modulation.hpp"

#include <gtest/gtest.h>

namespace foglab {
namespace {

TEST(Modulation, RejectsTooFewBits) {
  EXPECT_THROW(SquareModulation({2}), InputError);
  EXPECT_THROW(FourStateModulation({2}), InputError);
  EXPECT_THROW(RandomWalkModulation({2, 1}), InputError);
}

TEST(Modulation, SquareAlternatesPlusMinusPiOver4WithReference) {
  SquareModulation m({8});  // pi/4 = 32 codes
  for (int n = 0; n < 6; ++n) {
    const ModulationSlot s = m.step();
    EXPECT_EQ(s.segments, 1);
    EXPECT_EQ(s.code[0], n % 2 == 0 ? 32 : -32);
    EXPECT_EQ(s.rate_ref[0], n % 2 == 0 ? -1 : 1);  // -sgn(sin(+-pi/2))
  }
}

TEST(Modulation, FourStateLevelsAndReferences) {
  FourStateModulation m({8});
  const std::int64_t levels[4] = {32, 96, -32, -96};
  const int refs[4] = {-1, 1, 1, -1};
  for (int n = 0; n < 4; ++n) {
    const ModulationSlot s = m.step();
    EXPECT_EQ(s.segments, 2);
    for (int k = 0; k < 2; ++k) {
      const int j = (n % 2) * 2 + k;
      EXPECT_EQ(s.state[static_cast<std::size_t>(k)], j);
      EXPECT_EQ(s.code[static_cast<std::size_t>(k)], levels[j]);
      EXPECT_EQ(s.rate_ref[static_cast<std::size_t>(k)], refs[j]);
    }
  }
  // The bias the fibre sees, phi_m(t) - phi_m(t - tau), is pi/2, 3pi/2, -pi/2, -3pi/2 (codes 64, 192, -64, -192).
  for (int j = 0; j < 4; ++j) EXPECT_EQ(levels[j] - levels[(j + 2) % 4], (j % 2 == 0 ? 64 : 192) * (j < 2 ? 1 : -1));
}

TEST(Modulation, RandomWalkStepsPlusMinusPiOver2ModTwoPiAndIsSeeded) {
  RandomWalkModulation m({8, 5});
  RandomWalkModulation same({8, 5});
  std::int64_t previous = 0;
  int ups = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const ModulationSlot s = m.step();
    EXPECT_EQ(same.step().code[0], s.code[0]);
    const std::int64_t step = s.code[0] - previous + 256 * s.wraps * -1;  // unwrap the 2 pi jump
    ASSERT_TRUE(step == 64 || step == -64) << i;
    EXPECT_EQ(s.rate_ref[0], step > 0 ? -1 : 1);
    EXPECT_GE(s.code[0], 0);
    EXPECT_LT(s.code[0], 256);
    ups += step > 0;
    previous = s.code[0];
    if (i == 100) {
      RandomWalkModulation x = m;
      RandomWalkModulation y = m;
      for (int k = 0; k < 50; ++k) EXPECT_EQ(x.step().code[0], y.step().code[0]);
    }
  }
  EXPECT_NEAR(ups, n / 2, 4 * std::sqrt(n / 4.0));
}

}  // namespace
}  // namespace foglab
