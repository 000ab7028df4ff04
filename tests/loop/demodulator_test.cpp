#include "foglab/loop/demodulator.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "foglab/core/constants.hpp"

namespace foglab {
namespace {

// A slot sum of n codes at level u (V), for LSB 1 mV.
std::int64_t slot_sum(double u, int n) { return n * std::llround(u / 1e-3); }

TEST(Demodulator, RejectsBadParameters) {
  EXPECT_THROW(PairDemodulator({0.0, 1.0, 4}), InputError);
  EXPECT_THROW(FourStateDemodulator({1e-3, 1.0, 0}), InputError);
}

TEST(Demodulator, PairIsDcFreeAndReadsSinPhi) {
  // X = U0 (1 + r sin phi) + common offset: d = r (X_n - X_o) / (2 U0) = sin phi whatever the offset.
  PairDemodulator d({1e-3, 1.0, 5});
  const double phi = 0.02;
  EXPECT_EQ(d.step(slot_sum(1.0 - std::sin(phi) + 0.3, 5), -1), 0);  // no opposite slot yet
  for (int n = 1; n < 6; ++n) {
    const int r = n % 2 == 0 ? -1 : 1;
    const std::int64_t e = d.step(slot_sum(1.0 + r * std::sin(phi) + 0.3, 5), r);
    EXPECT_NEAR(units_to_phase(e), std::round(std::sin(phi) * 1000) / 1000, 1e-12);
  }
  PairDemodulator copy = d;
  EXPECT_EQ(copy.step(1234, 1), d.step(1234, 1));
}

TEST(Demodulator, PairPairsWithTheLatestOppositeSlot) {
  PairDemodulator d({1e-3, 1.0, 1});
  d.step(1000, -1);
  d.step(1100, 1);
  d.step(1050, 1);  // pairs with the -1 slot (1000)
  EXPECT_NEAR(units_to_phase(d.step(990, -1)), -1e-3 * (990 - 1050) / 2.0, 1e-12);
}

TEST(Demodulator, FourStateRateAndGainAreOrthogonal) {
  // S_j = U0 (1 + cos(b_j (1 + eps) + phi)), b = pi/2, 3pi/2, -pi/2, -3pi/2.
  const double b[4] = {kPi / 2, 3 * kPi / 2, -kPi / 2, -3 * kPi / 2};
  for (double phi : {0.0, 0.01}) {
    for (double eps : {0.0, 0.004}) {
      FourStateDemodulator d({1e-6, 1.0, 10});
      FourStateDemodulator::Output o;
      for (int n = 0; n < 4; ++n) {
        const int j0 = (n % 2) * 2;
        auto s = [&](int j) { return std::llround(10.0 * (1.0 + std::cos(b[j] * (1 + eps) + phi)) / 1e-6); };
        o = d.step(s(j0), s(j0 + 1), j0);
      }
      const double rate = (std::sin(phi) * (std::cos(kPi * eps / 2) + std::cos(3 * kPi * eps / 2))) / 2.0;
      const double gain = -(std::sin(kPi * eps / 2) + std::sin(3 * kPi * eps / 2)) * std::cos(phi) / 2.0;
      EXPECT_NEAR(units_to_phase(o.rate_units), rate, 1e-6) << phi << " " << eps;
      EXPECT_NEAR(units_to_phase(o.gain_units), gain, 1e-6) << phi << " " << eps;
    }
  }
}

}  // namespace
}  // namespace foglab
