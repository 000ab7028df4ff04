#include "foglab/plant/interferometer.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "foglab/core/constants.hpp"

namespace foglab {
namespace {

TEST(Interferometer, RejectsBadParameters) {
  EXPECT_THROW(Interferometer({0, 1.0}), InputError);
  EXPECT_THROW(Interferometer({8, 0.0}), InputError);
}

TEST(Interferometer, SeesTheDriveMinusItsCopyOneTransitTimeEarlier) {
  // u_i = U0 (1 + cos(phi_s + phi_i - phi_{i-M})), phi = 0 before the start.
  const int m = 5;
  Interferometer ifo({m, 0.8});
  std::vector<double> phi;
  for (int i = 0; i < 40; ++i) phi.push_back(0.1 * i * i - 0.3 * i);
  for (int i = 0; i < 40; ++i) {
    const double delayed = i >= m ? phi[static_cast<std::size_t>(i - m)] : 0.0;
    EXPECT_DOUBLE_EQ(ifo.step(phi[static_cast<std::size_t>(i)], 0.01), 0.8 * (1.0 + std::cos(0.01 + phi[i] - delayed)));
  }
}

TEST(Interferometer, BiasPointGivesU0AndSquareModulationDemodulatesSin) {
  // phi_m = +-pi/4 alternating each tau: Delta phi = +-pi/2, u = U0 (1 -+ sin phi_s).
  const int m = 4;
  Interferometer ifo({m, 1.0});
  const double phi_s = 0.02;
  double u = 0.0;
  for (int slot = 0; slot < 6; ++slot) {
    for (int i = 0; i < m; ++i) u = ifo.step(slot % 2 == 0 ? kPi / 4 : -kPi / 4, phi_s);
    if (slot > 0) {
      EXPECT_NEAR(u, 1.0 + (slot % 2 == 0 ? -1.0 : 1.0) * std::sin(phi_s), 1e-15);
    }
  }
}

TEST(Interferometer, CopiesContinueIdentically) {
  Interferometer a({7, 1.0});
  for (int i = 0; i < 10; ++i) a.step(0.1 * i, 0.0);
  Interferometer b = a;
  for (int i = 0; i < 30; ++i) EXPECT_EQ(a.step(std::sin(i), 0.001), b.step(std::sin(i), 0.001));
}

}  // namespace
}  // namespace foglab
