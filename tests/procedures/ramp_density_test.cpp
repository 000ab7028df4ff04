// The ramp density (procedures/ramp_density.hpp) against the closed forms of its stationary states:
//  - locked (linear e = k R, -phi inside the band): an Ornstein-Uhlenbeck process, stationary N(R*, D tau / k) with
//    R* = -phi / k. Tolerance: the finite-volume grid (dx = sigma / 6) biases the variance by about dx^2 / 12, 0.3 %;
//  - unlocked with little diffusion: averaged over whole reset periods the mean error gives the closed form of
//    PHYSICS.md section 5, phi + <e> = sgn(phi) (-2 pi k) / ln(1 - x), x = 2 pi k / |phi| (bipolar); D smears it by
//    O(D tau / (phi L)), and the grid and the steps by O(dx / L) for the range L: 1 % here.
#include "foglab/procedures/ramp_density.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "foglab/core/constants.hpp"

namespace foglab {
namespace {

constexpr double kTau = 1e-5;
constexpr double kK = 1e-4;

TEST(RampDensity, LockedRampIsGaussianAboutTheLockPoint) {
  for (RampReset arch : {RampReset::kBipolar, RampReset::kCentered}) {
    const double r_star = 1.0;
    const double sigma = 0.2;
    const double diffusion = sigma * sigma * kK / kTau;
    RampDensity d(arch, [](double r) { return kK * r; }, static_cast<int>(std::ceil(6.0 * 4.0 * kPi / sigma)));
    d.set_gaussian(0.0, 0.05);
    const double t_lock = kTau / kK;
    for (int i = 0; i < 400; ++i) d.step(-kK * r_star, t_lock / 20.0, kTau, diffusion, i < 2);
    double mean = 0.0;
    double m2 = 0.0;
    for (int i = 0; i < d.cells(); ++i) {
      const double r = d.lower_rad() + (i + 0.5) * d.cell_width_rad();
      mean += d.density()[i] * r * d.cell_width_rad();
      m2 += d.density()[i] * r * r * d.cell_width_rad();
    }
    EXPECT_NEAR(d.mass(), 1.0, 1e-9);
    EXPECT_NEAR(mean, r_star, 1e-3);
    EXPECT_NEAR(std::sqrt(m2 - mean * mean), sigma, 0.005 * sigma);
    EXPECT_NEAR(d.mean_error_rad(), kK * r_star, 1e-3 * kK);
  }
}

TEST(RampDensity, UnlockedMeanErrorIsTheClosedForm) {
  for (double ratio : {1.5, 3.0, 10.0}) {  // |phi| / (2 pi k)
    for (double sign : {1.0, -1.0}) {
      const double phi = sign * ratio * kTwoPi * kK;
      const double x = kTwoPi * kK / std::abs(phi);
      const double expected = sign * (-kTwoPi * kK) / std::log(1.0 - x);
      const double diffusion = 1e-4 * std::abs(phi) / kTau;  // D tau / (phi L) ~ 1e-5
      RampDensity d(RampReset::kBipolar, [](double r) { return kK * r; }, 1024);
      d.set_gaussian(0.0, 0.05);
      // With so little diffusion the density stays a packet going round with the reset period
      // T = (tau / k) ln(1 / (1 - x)): average <e> over whole periods, after two to settle. Steps of T / 1000 keep
      // the drift within one cell per step.
      const double period = kTau / kK * std::log(1.0 / (1.0 - x));
      constexpr int kPerPeriod = 1000;
      double sum = 0.0;
      for (int i = 0; i < 5 * kPerPeriod; ++i) {
        d.step(phi, period / kPerPeriod, kTau, diffusion, i < 2);
        if (i >= 2 * kPerPeriod) sum += d.mean_error_rad();
      }
      SCOPED_TRACE(ratio * sign);
      EXPECT_NEAR(d.mass(), 1.0, 1e-9);
      EXPECT_NEAR(phi + sum / (3 * kPerPeriod), expected, 0.01 * std::abs(expected));
    }
  }
}

TEST(RampDensity, AbsorbingResetsLoseMassOnlyWhenTheRampResets) {
  // Locked far from the ends, nothing is absorbed; unlocked, the density leaves within one sweep of the range.
  RampDensity locked(RampReset::kBipolar, [](double r) { return kK * r; }, 512, /*absorbing=*/true);
  locked.set_gaussian(0.0, 0.05);
  for (int i = 0; i < 200; ++i) locked.step(0.0, 0.1 * kTau / kK, kTau, 0.01 * kK / kTau, i < 2);
  EXPECT_NEAR(locked.mass(), 1.0, 1e-6);
  RampDensity unlocked(RampReset::kWrap, [](double r) { return kK * r; }, 512, /*absorbing=*/true);
  unlocked.set_gaussian(kPi, 0.05);
  const double phi = 5.0 * kTwoPi * kK;  // drift -phi / tau: crosses 2 pi in 2 pi tau / |phi + e| at most
  for (int i = 0; i < 400; ++i) unlocked.step(phi, 0.01 * kTwoPi * kTau / (phi - kTwoPi * kK), kTau, 1e-3, i < 2);
  EXPECT_LT(unlocked.mass(), 1e-3);
}

}  // namespace
}  // namespace foglab
