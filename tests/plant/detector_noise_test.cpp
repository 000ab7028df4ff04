#include "foglab/plant/detector_noise.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "foglab/core/constants.hpp"

namespace foglab {
namespace {

TEST(DetectorNoise, TargetArwInvertsTheArwFormula) {
  // N = sqrt(S_phi / (2 duty)) / K_s, sigma_u = U0 sqrt(S_phi f_s / 2).
  GyroConfig c;
  c.noise.arw_deg_per_sqrt_h = 0.002;
  const DerivedQuantities d = derive(c);
  const double duty = 0.8;
  const double s = arw_phase_psd_rad2_per_hz(c, d, duty);
  EXPECT_NEAR(rad_per_sqrt_s_to_deg_per_sqrt_h(std::sqrt(s / (2 * duty)) / d.sagnac_scale_s), 0.002, 1e-15);
  const double f_s = c.sample.samples_per_tau / d.tau_s;
  EXPECT_NEAR(adc_noise_sigma_v(c, d, duty), c.sample.bias_level_v * std::sqrt(s * f_s / 2), 1e-15);
  EXPECT_EQ(physics_phase_psd_rad2_per_hz(c), 0.0);
}

TEST(DetectorNoise, PhysicsTermsAndNavigationGradeArw) {
  // 10 uW at 0.9 A/W: shot 2q/(R P) = 3.6e-14, RIN 1/Delta_nu (10 nm at 1550 nm: 1.25 THz) = 8.0e-13,
  // thermal (4 k T / 20 kohm + (2 pA)^2) / (R P)^2 = 1.3e-14 rad^2/Hz. RIN dominates; the ARW of a 2 km coil lands in
  // the navigation-grade range 0.0003-0.002 deg/sqrt(h) of PHYSICS.md section 6.
  GyroConfig c;
  c.sample.detector_power_w = 10e-6;
  const double s = physics_phase_psd_rad2_per_hz(c);
  const double i = 0.9 * 10e-6;
  const double expected = 2 * 1.602176634e-19 / i + 1.55e-6 * 1.55e-6 / (kSpeedOfLight_m_per_s * 10e-9) +
                          (4 * 1.380649e-23 * 300 / 20e3 + 4e-24) / (i * i);
  EXPECT_NEAR(s / expected, 1.0, 1e-12);
  const DerivedQuantities d = derive(c);
  const double arw = rad_per_sqrt_s_to_deg_per_sqrt_h(std::sqrt(s / (2 * 0.8)) / d.sagnac_scale_s);
  EXPECT_GT(arw, 0.0003);
  EXPECT_LT(arw, 0.002);
}

}  // namespace
}  // namespace foglab
