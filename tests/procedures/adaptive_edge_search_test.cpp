// The adaptive edge search: each edge within +-2 % of the half width, in at most a tenth of the gyro time a linear
// sweep needs to read the edges to +-2 % without a model (its exit lags the edge by the plateau (tau/k) S, so
// S <= 0.02 h k / tau and the default +-2.5 h span takes 250 tau/k).
#include "foglab/procedures/adaptive_edge_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include <gtest/gtest.h>

#include "foglab/config/derived.hpp"
#include "foglab/config/load_config.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/loop/lock_theory.hpp"
#include "test_gyro.hpp"

namespace foglab {
namespace {

// What the report draws: the dwells tile the search's gyro time; the output trace covers it in at most
// kAdaptiveTracePoints buckets of a power of two of its output samples; each edge's bracket after every probe holds
// the closed-form edge (a reset is outside the band, a held level inside, up to the 1 % a dwell resolves) and only
// narrows, ending at the reported bracket.
void expect_report_record(const AdaptiveSearchResult& r, double lower, double upper, double half, double period_s) {
  ASSERT_FALSE(r.dwells.empty());
  EXPECT_EQ(r.dwells.front().start_s, 0.0);
  for (std::size_t i = 0; i + 1 < r.dwells.size(); ++i) {
    EXPECT_NEAR(r.dwells[i].start_s + r.dwells[i].duration_s, r.dwells[i + 1].start_s, 1e-9 * r.gyro_time_s) << i;
  }
  EXPECT_NEAR(r.dwells.back().start_s + r.dwells.back().duration_s, r.gyro_time_s, 1e-9 * r.gyro_time_s);
  const DecimatedSeries& t = r.output_trace;
  const auto outputs = static_cast<std::size_t>(std::llround(r.gyro_time_s / period_s));
  ASSERT_GT(t.size(), 0u);
  EXPECT_LE(t.size(), kAdaptiveTracePoints);
  EXPECT_EQ(t.bucket & (t.bucket - 1), 0u);  // a power of two
  EXPECT_EQ(t.size(), (outputs + t.bucket - 1) / t.bucket);
  EXPECT_LT(t.x.front(), static_cast<double>(t.bucket) * period_s);
  EXPECT_GT(t.x.back(), r.gyro_time_s - static_cast<double>(t.bucket) * period_s);
  for (const int edge : {+1, -1}) {
    const double closed_form = edge > 0 ? upper : lower;
    double width = 1e300;
    const EdgeBracket* last = nullptr;
    for (const EdgeBracket& b : r.brackets) {
      if (b.edge != edge) continue;
      EXPECT_LE(edge * (b.inside_rad_per_s - closed_form), 0.01 * half) << b.time_s;
      EXPECT_GE(edge * (b.outside_rad_per_s - closed_form), -0.01 * half) << b.time_s;
      const double w = edge * (b.outside_rad_per_s - b.inside_rad_per_s);
      EXPECT_LE(w, width) << b.time_s;
      width = w;
      last = &b;
    }
    ASSERT_NE(last, nullptr);
    const auto& reported = edge > 0 ? r.upper_bracket_rad_per_s : r.lower_bracket_rad_per_s;
    EXPECT_EQ(std::min(last->inside_rad_per_s, last->outside_rad_per_s), reported[0]);
    EXPECT_EQ(std::max(last->inside_rad_per_s, last->outside_rad_per_s), reported[1]);
  }
}

void expect_found(const GyroConfig& c) {
  const auto band = lock_interval_rate_rad_per_s(c);
  ASSERT_TRUE(band.has_value());
  const double half = 0.5 * (band->upper_rad - band->lower_rad);
  const AdaptiveSearchResult r = run_adaptive_search(c, DeadbandOptions{});
  EXPECT_NEAR(r.lower_rad_per_s, band->lower_rad, 0.02 * half);
  EXPECT_NEAR(r.upper_rad_per_s, band->upper_rad, 0.02 * half);
  const double t_lock = derive(c).tau_s / c.crosstalk.k;
  EXPECT_NEAR(r.time_constant_s, t_lock, 0.02 * t_lock);
  EXPECT_LT(r.gyro_time_s, 0.1 * 250.0 * t_lock);
  // The brackets hold the closed-form edges (up to the 1 % a dwell is sized to resolve).
  EXPECT_LE(r.upper_bracket_rad_per_s[0], band->upper_rad + 0.01 * half);
  EXPECT_GE(r.upper_bracket_rad_per_s[1], band->upper_rad);
  EXPECT_GE(r.lower_bracket_rad_per_s[1], band->lower_rad - 0.01 * half);
  EXPECT_LE(r.lower_bracket_rad_per_s[0], band->lower_rad);
  expect_report_record(r, band->lower_rad, band->upper_rad, half, derive(c).output_period_s);
}

TEST(AdaptiveEdgeSearch, FindsEachArchitecturesEdges) {
  for (RampReset reset : {RampReset::kBipolar, RampReset::kCentered, RampReset::kWrap}) {
    SCOPED_TRACE(static_cast<int>(reset));
    GyroConfig c = test::linear_gyro(1e-4, reset, 15);
    c.loop.output_rate_hz = 4000.0;
    expect_found(c);
  }
}

TEST(AdaptiveEdgeSearch, ThePapersGyro) {
  expect_found(load_gyro_config(std::string(FOGLAB_SOURCE_DIR) + "/examples/chen2020.toml"));
}

TEST(AdaptiveEdgeSearch, OnTheSampleEngine) {
  // The same search sample by sample: the injector's DAC drives the adder. Beyond the 2 % the noiseless ADC adds its
  // dead zone, LSB_ADC / (2 U0) of phase (PHYSICS.md section 6), to each edge.
  GyroConfig c = test::linear_gyro(1e-4, RampReset::kBipolar, 15);
  c.loop.output_rate_hz = 4000.0;
  c.sample.samples_per_tau = 8;
  c.sample.skip_samples = 1;
  const auto band = lock_interval_rate_rad_per_s(c);
  ASSERT_TRUE(band.has_value());
  const double half = 0.5 * (band->upper_rad - band->lower_rad);
  const double adc_zone = c.sample.adc_full_scale_v / std::ldexp(1.0, c.sample.adc_bits) /
                          (2.0 * c.sample.bias_level_v) / derive(c).sagnac_scale_s;
  DeadbandOptions o;
  o.engine = EngineKind::kSample;
  const AdaptiveSearchResult r = run_adaptive_search(c, o);
  EXPECT_NEAR(r.lower_rad_per_s, band->lower_rad, 0.02 * half + adc_zone);
  EXPECT_NEAR(r.upper_rad_per_s, band->upper_rad, 0.02 * half + adc_zone);
  const double t_lock = derive(c).tau_s / c.crosstalk.k;
  EXPECT_NEAR(r.time_constant_s, t_lock, 0.05 * t_lock);
  EXPECT_LT(r.gyro_time_s, 0.1 * 250.0 * t_lock);
}

// Under white noise (sigma_R = sigma_phi / sqrt(2k) of the locked ramp; the ARW set from it) the step timing of
// 16-sample chunks cannot see the decay: the search times the loop from the ensemble of a square wave's responses,
// and its probes exit lock early by about the per-crossing edge scatter k_eff sigma_R / K_s (deadband_plan.hpp).
// Each edge within the 4 % bracket plus three scatters of the closed form, T = tau/k within 15 % (the ensemble fit's
// spread over seeds is about 6 %), on a centered and a bipolar gyro, two seeds each.
void expect_found_with_noise(GyroConfig c, double sigma_r_rad) {
  const DerivedQuantities d = derive(c);
  c.noise.arw_deg_per_sqrt_h =
      sigma_r_rad * std::sqrt(2.0 * c.crosstalk.k * d.tau_s) / d.sagnac_scale_s * kDegPerRad * 60.0;
  const auto band = lock_interval_rate_rad_per_s(c);
  ASSERT_TRUE(band.has_value());
  const double half = 0.5 * (band->upper_rad - band->lower_rad);
  const double scatter = c.crosstalk.k * sigma_r_rad / d.sagnac_scale_s;
  const double t_lock = d.tau_s / c.crosstalk.k;
  for (std::int64_t seed : {1, 2}) {
    SCOPED_TRACE(seed);
    c.noise.seed = seed;
    const AdaptiveSearchResult r = run_adaptive_search(c, DeadbandOptions{});
    EXPECT_NEAR(r.lower_rad_per_s, band->lower_rad, 0.04 * half + 3.0 * scatter);
    EXPECT_NEAR(r.upper_rad_per_s, band->upper_rad, 0.04 * half + 3.0 * scatter);
    EXPECT_NEAR(r.time_constant_s, t_lock, 0.15 * t_lock);
  }
}

TEST(AdaptiveEdgeSearch, FindsTheEdgesUnderNoise) {
  expect_found_with_noise(test::linear_gyro(1e-5, RampReset::kCentered, 15), 0.05);
  GyroConfig b = test::linear_gyro(1e-5, RampReset::kBipolar, 14);
  b.optics.coil_length_m = 1000.0;
  b.optics.coil_diameter_m = 0.08;
  b.loop.output_rate_hz = 1000.0;
  expect_found_with_noise(b, 0.03);
}

// Where the output's noise hides the loop's step response even averaged over thousands of square-wave cycles, the
// search says so in one line instead of timing noise (the paper's gyro at ARW 0.003 deg/sqrt(h): sigma_R = 1.7 rad).
TEST(AdaptiveEdgeSearch, SaysWhenTheNoiseHidesTheLoop) {
  GyroConfig c = load_gyro_config(std::string(FOGLAB_SOURCE_DIR) + "/examples/chen2020.toml");
  c.noise.arw_deg_per_sqrt_h = 0.003;
  try {
    (void)run_adaptive_search(c, DeadbandOptions{});
    FAIL() << "not refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("hides the loop's step response"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace foglab
