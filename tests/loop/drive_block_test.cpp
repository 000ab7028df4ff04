// The loop's input range (loop/drive_block.hpp): |phi_s| <= pi - max|e| - 8 sigma_w, with max|e| over the
// architecture's ramp range: linear k R on (-2 pi, 2 pi) (bipolar) 2 pi k, on [-pi, pi) pi k, on [0, 2 pi) 2 pi k;
// sine A; and sigma_w = N K_s / sqrt(tau).
#include "foglab/loop/drive_block.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "foglab/config/derived.hpp"
#include "foglab/config/load_config.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"

namespace foglab {
namespace {

GyroConfig linear(RampReset arch, double k) {
  GyroConfig c;
  c.loop.ramp_reset = arch;
  c.crosstalk.model = CrosstalkModel::kLinear;
  c.crosstalk.k = k;
  return c;
}

TEST(InputRange, PiLessTheCrosstalksPeakPerArchitecture) {
  const double k = 0.01;
  // The grid of 4097 points hits the range's ends, where the linear model peaks (to within one grid step).
  EXPECT_NEAR(max_input_phase_rad(linear(RampReset::kBipolar, k)), kPi - kTwoPi * k, 1e-12);
  EXPECT_NEAR(max_input_phase_rad(linear(RampReset::kCentered, k)), kPi - kPi * k, 1e-12);
  EXPECT_NEAR(max_input_phase_rad(linear(RampReset::kWrap, k)), kPi - kTwoPi * k, 1e-12);
  GyroConfig sine;
  sine.crosstalk.model = CrosstalkModel::kSine;
  sine.crosstalk.amplitude_rad = 0.2;
  EXPECT_NEAR(max_input_phase_rad(sine), kPi - 0.2, 1e-6);
  EXPECT_DOUBLE_EQ(max_input_phase_rad(GyroConfig{}), kPi);
}

TEST(InputRange, EightSigmaOfNoise) {
  GyroConfig c;
  c.noise.arw_deg_per_sqrt_h = 0.05;
  const DerivedQuantities d = derive(c);
  const double sigma = deg_per_sqrt_h_to_rad_per_sqrt_s(0.05) * d.sagnac_scale_s / std::sqrt(d.tau_s);
  EXPECT_NEAR(d.phase_noise_rad_per_tau, sigma, 1e-15);
  EXPECT_NEAR(max_input_phase_rad(c), kPi - 8.0 * sigma, 1e-12);
}

TEST(InputRange, CheckNamesTheRateAndTheRange) {
  EXPECT_NO_THROW(check_sagnac_phase(1.0, 1.0, 3.57));
  EXPECT_THROW(check_sagnac_phase(-1.0001, 1.0, 3.57), InputError);
  EXPECT_THROW(check_sagnac_phase(std::nan(""), 1.0, 3.57), InputError);
  try {
    check_sagnac_phase(2.0, 1.0, 1.0);
  } catch (const InputError& e) {
    // 2 rad at K_s = 1 s is 114.59 deg/s; the range 57.296 deg/s.
    EXPECT_NE(std::string(e.what()).find("114.592 deg/s"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("+-57.2958 deg/s"), std::string::npos) << e.what();
  }
}

// validate_config refuses sigma_w above pi / 8 and names the key; at the bound it accepts.
TEST(InputRange, ConfigRefusesNoiseBeyondPiOverEight) {
  GyroConfig c;
  const DerivedQuantities d = derive(c);
  const double per_arw = deg_per_sqrt_h_to_rad_per_sqrt_s(1.0) * d.sagnac_scale_s / std::sqrt(d.tau_s);
  c.noise.arw_deg_per_sqrt_h = 0.99 * kMaxPhaseNoiseRadPerTau / per_arw;
  EXPECT_NO_THROW(validate_config(c));
  c.noise.arw_deg_per_sqrt_h = 1.01 * kMaxPhaseNoiseRadPerTau / per_arw;
  try {
    validate_config(c);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("noise.arw_deg_per_sqrt_h"), std::string::npos) << e.what();
  }
}

// AffineLine's claim: drive_i = base + floor(i slope_q / 2^32) exactly, per step in 64 bits (AffineDrive) while
// n |slope_q| < 2^63, and filled from 128 bits beyond: 3e8 + 1/4 units per step is slope_q = 2^60.2, so it fits the
// accumulator for 7 steps and no more (over 4096 steps the drive moves by 1.2e12 units, 0.027 rad, well inside
// the loop's range).
TEST(AffineLine, IsTheExactFloorOfTheLineInSixtyFourBitsOrFromTheBuffer) {
  const AffineLine gentle(-12345.0, 1e4 + 0.25);
  ASSERT_TRUE(gentle.fits_accumulator(4096));
  AffineDrive drive(gentle);
  for (std::int64_t i = 0; i < 4096; ++i) ASSERT_EQ(drive.next(i), -12345 + i * 10000 + i / 4) << i;
  const AffineLine steep(-12345.0, 3.0e8 + 0.25);
  EXPECT_TRUE(steep.fits_accumulator(7));
  EXPECT_FALSE(steep.fits_accumulator(8));
  std::vector<std::int64_t> buffer(4096);
  steep.fill(buffer);
  for (std::int64_t i = 0; i < 4096; ++i) {
    ASSERT_EQ(buffer[static_cast<std::size_t>(i)], -12345 + i * 300000000 + i / 4) << i;
  }
}

}  // namespace
}  // namespace foglab
