// The self-test firmware (hw/firmware) in the loop of the engines, against the closed-form band (PHYSICS.md section
// 5): noise-free, each edge within 2 % of the half width h (the bound) plus, on the sample engine, the ADC's
// dead zone LSB_ADC / (2 U0) of phase (section 6) that a noiseless ADC adds to each edge; with noise, within the
// uncertainty it reports. In no more gyro time than the adaptive search (procedures/adaptive_edge_search.hpp) on the
// same gyro and engine. T = tau / k within 2 % (noise-free).
#include "foglab/procedures/firmware_selftest.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "foglab/config/derived.hpp"
#include "foglab/config/load_config.hpp"
#include "foglab/core/error.hpp"
#include "foglab/loop/lock_theory.hpp"
#include "foglab/procedures/adaptive_edge_search.hpp"
#include "test_gyro.hpp"

namespace foglab {
namespace {

GyroConfig papers_gyro() { return load_gyro_config(std::string(FOGLAB_SOURCE_DIR) + "/examples/chen2020.toml"); }

// k = 1e-4 (tau/k = 0.108 s, h = 36.3 deg/h in the bipolar range) at 4 kHz output, sampled 8 per tau by a 20-bit
// ADC (dead zone 0.15 % of h).
GyroConfig fast_gyro(RampReset reset) {
  GyroConfig c = test::linear_gyro(1e-4, reset, 15);
  c.loop.output_rate_hz = 4000.0;
  c.sample.samples_per_tau = 8;
  c.sample.skip_samples = 1;
  c.sample.adc_bits = 20;
  return c;
}

double adc_zone_rad_per_s(const GyroConfig& c, EngineKind engine) {
  if (engine != EngineKind::kSample) return 0.0;
  return c.sample.adc_full_scale_v / std::ldexp(1.0, c.sample.adc_bits) / (2.0 * c.sample.bias_level_v) /
         derive(c).sagnac_scale_s;
}

FirmwareSelftestResult expect_noise_free_edges(const GyroConfig& c, EngineKind engine) {
  const auto band = lock_interval_rate_rad_per_s(c);
  EXPECT_TRUE(band.has_value());
  if (!band) return {};
  const double half = 0.5 * (band->upper_rad - band->lower_rad);
  DeadbandOptions o;
  o.engine = engine;
  const FirmwareSelftestResult r = run_firmware_selftest(c, o);
  EXPECT_EQ(r.state, "done");
  EXPECT_EQ(r.quality, 0) << r.quality_text;
  const double tolerance = 0.02 * half + adc_zone_rad_per_s(c, engine);
  EXPECT_NEAR(r.lower_rad_per_s, band->lower_rad, tolerance);
  EXPECT_NEAR(r.upper_rad_per_s, band->upper_rad, tolerance);
  const double t_lock = derive(c).tau_s / c.crosstalk.k;
  EXPECT_NEAR(r.time_constant_s, t_lock, 0.02 * t_lock);
  const AdaptiveSearchResult a = run_adaptive_search(c, o);
  EXPECT_LE(r.gyro_time_s, a.gyro_time_s);
  EXPECT_EQ(r.state_size_bytes, 1680);
  return r;
}

TEST(FirmwareSelftest, ThePapersGyro) {
  // Noise-free, the phase engine: a noiseless sample engine's 14-bit ADC would lock over 3.5 deg/h (run refused).
  const FirmwareSelftestResult r = expect_noise_free_edges(papers_gyro(), EngineKind::kPhase);
  EXPECT_EQ(r.engine, EngineKind::kPhase);
}

TEST(FirmwareSelftest, FastGyrosOnTheSampleEngine) {
  // The injector's DAC through the adder, sample by sample; one gyro per reset architecture (wrap: the one-sided band
  // [-2 h, 0], whose upper reset wraps the ramp to the other end).
  for (RampReset reset : {RampReset::kBipolar, RampReset::kWrap, RampReset::kCentered}) {
    SCOPED_TRACE(static_cast<int>(reset));
    expect_noise_free_edges(fast_gyro(reset), EngineKind::kSample);
  }
}

TEST(FirmwareSelftest, ThePapersGyroWithNoiseOnTheSampleEngine) {
  // ARW 0.0003 deg/sqrt(h) dithers the ADC (sigma_u 2.8 ADC codes per sample): each edge within the uncertainty the
  // firmware reports (about 99 %), flagged noisy (its 1 % target not met in 12 readings) but resolved (U < h / 10).
  // The adaptive search cannot run at this noise (its decay timing fails): the bound is its noise-free gyro time.
  GyroConfig c = papers_gyro();
  const AdaptiveSearchResult a = run_adaptive_search(c, DeadbandOptions{});
  c.noise.arw_deg_per_sqrt_h = 0.0003;
  const auto band = lock_interval_rate_rad_per_s(c);
  ASSERT_TRUE(band.has_value());
  const double half = 0.5 * (band->upper_rad - band->lower_rad);
  DeadbandOptions o;
  o.engine = EngineKind::kSample;
  const FirmwareSelftestResult r = run_firmware_selftest(c, o);
  EXPECT_EQ(r.state, "done");
  EXPECT_NEAR(r.lower_rad_per_s, band->lower_rad, r.lower_uncertainty_rad_per_s);
  EXPECT_NEAR(r.upper_rad_per_s, band->upper_rad, r.upper_uncertainty_rad_per_s);
  EXPECT_LT(r.lower_uncertainty_rad_per_s, 0.1 * half);
  EXPECT_LT(r.upper_uncertainty_rad_per_s, 0.1 * half);
  EXPECT_EQ(r.quality & ~1, 0) << r.quality_text;  // at most "noisy"
  EXPECT_LE(r.gyro_time_s, a.gyro_time_s);
  // The uncertainty is no blanket: above the single-reading window noise, below the half width's tenth.
  EXPECT_GT(r.lower_uncertainty_rad_per_s, 0.01 * half);
}

TEST(FirmwareSelftest, SameSeedSameResult) {
  GyroConfig c = fast_gyro(RampReset::kBipolar);
  c.noise.arw_deg_per_sqrt_h = 0.05;
  DeadbandOptions o;
  o.engine = EngineKind::kSample;
  const FirmwareSelftestResult a = run_firmware_selftest(c, o);
  const FirmwareSelftestResult b = run_firmware_selftest(c, o);
  EXPECT_EQ(a.lower_word, b.lower_word);
  EXPECT_EQ(a.upper_word, b.upper_word);
  EXPECT_EQ(a.output_periods, b.output_periods);
}

TEST(FirmwareSelftest, RefusesWhatItCannotMeasure) {
  DeadbandOptions o;
  o.engine = EngineKind::kSample;
  EXPECT_THROW(run_firmware_selftest(papers_gyro(), o), InputError);  // the noiseless ADC's dead zone
  o.engine = EngineKind::kPhase;
  o.method = DeadbandMethod::kTurntable;
  EXPECT_THROW(run_firmware_selftest(papers_gyro(), o), InputError);
}

}  // namespace
}  // namespace foglab
