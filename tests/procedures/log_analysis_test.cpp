// The analysis of a log (procedures/log_analysis.hpp) on sweeps the phase engine records, against the closed forms
// of PHYSICS.md section 5: the static band lock_interval_rate_rad_per_s (loop/lock_theory.hpp) and T = tau / k.
// Gyros: the paper's optics with linear crosstalk k = 1e-4 (T = 0.108 s; a bipolar band of +-36.3 deg/h, centered
// and wrap half that wide), 100 Hz output, no noise; sweeps of +-3 half widths (3.6 (deg/h)/s for the bipolar one).
// Budget beyond 4 reported sds (as tests/analysis/analyze_sweep_test.cpp): the slow-time model drops terms of relative
// order k / K (the discrete loop's slow mode sits at T (1 - k (1/K - 1))), 3 k / K of h and of T, plus the
// integrator's lag of 1/K transit times at the edge, tau S / K.
#include "foglab/procedures/log_analysis.hpp"

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/io/result_json.hpp"
#include "foglab/io/result_text.hpp"
#include "foglab/loop/lock_theory.hpp"
#include "foglab/loop/phase_engine.hpp"
#include "support/test_gyro.hpp"

namespace foglab {
namespace {

constexpr double kK = 1e-5;

struct Truth {
  double lower, upper, half, time_constant, sweep;
};

Truth truth_of(const GyroConfig& c, double duration_s) {
  const auto band = lock_interval_rate_rad_per_s(c);
  const double half = 0.5 * (band->upper_rad - band->lower_rad);
  return {band->lower_rad, band->upper_rad, half, derive(c).tau_s / std::abs(c.crosstalk.k), 6.0 * half / duration_s};
}

// A sweep from the band's centre -3 half widths to +3 over duration_s, as a log with the engine's reset counts.
SweepLog simulated_log(const GyroConfig& c, double duration_s) {
  const Truth t = truth_of(c, duration_s);
  const double centre = 0.5 * (t.lower + t.upper);
  PhaseEngine engine(c, std::make_shared<LinearRate>(centre - 3.0 * t.half, t.sweep));
  SweepLog log;
  log.source = "simulated";
  while (engine.time_s() < duration_s) {
    const OutputSample s = engine.next_output();
    log.time_s.push_back(s.time_s);
    log.applied_rad_per_s.push_back(s.input_rad_per_s);
    log.output_rad_per_s.push_back(s.rate_rad_per_s);
    log.resets.push_back(s.resets);
  }
  return log;
}

double model_error(const GyroConfig& c, const Truth& t) {
  return 3.0 * std::abs(c.crosstalk.k) / c.loop.gain * t.half + derive(c).tau_s * t.sweep / c.loop.gain;
}

void expect_band(const AnalyzeResult& r, const GyroConfig& c, const Truth& t, const std::string& what) {
  ASSERT_EQ(r.method, AnalyzeMethod::kFit) << what << (r.fit ? r.fit->failure : "");
  const double budget = model_error(c, t);
  EXPECT_NEAR(*r.lower_rad_per_s, t.lower, 4.0 * *r.lower_sd_rad_per_s + budget) << what;
  EXPECT_NEAR(*r.upper_rad_per_s, t.upper, 4.0 * *r.upper_sd_rad_per_s + budget) << what;
  EXPECT_NEAR(*r.half_width_rad_per_s, t.half, 4.0 * *r.half_width_sd_rad_per_s + budget) << what;
  EXPECT_NEAR(*r.time_constant_s, t.time_constant,
              4.0 * *r.time_constant_sd_s + 3.0 * c.crosstalk.k / c.loop.gain * t.time_constant)
      << what;
  EXPECT_TRUE(r.resolved) << what;
}

// Without a gyro config the log alone gives the band and T, in each architecture; the config then adds k = tau / T
// and nothing else: the same band, bias and T.
TEST(LogAnalysis, BandAndTimeConstantFromTheLogAlone) {
  for (RampReset arch : {RampReset::kBipolar, RampReset::kCentered, RampReset::kWrap}) {
    const GyroConfig c = test::linear_gyro(kK, arch, 15);
    const Truth t = truth_of(c, 60.0);
    const SweepLog log = simulated_log(c, 60.0);
    AnalyzeOptions o;
    o.ramp_reset = arch;
    const AnalyzeResult alone = analyze_log(log, o, nullptr);
    expect_band(alone, c, t, std::string(enum_to_name(arch)));
    EXPECT_EQ(alone.k_sign, 1);  // the resets' jumps go away from zero
    EXPECT_FALSE(alone.k_estimate.has_value());
    const AnalyzeResult with = analyze_log(log, {}, &c);
    EXPECT_EQ(with.ramp_reset, arch);
    EXPECT_EQ(*with.half_width_rad_per_s, *alone.half_width_rad_per_s);
    EXPECT_EQ(with.bias_rad_per_s, alone.bias_rad_per_s);
    EXPECT_EQ(*with.time_constant_s, *alone.time_constant_s);
    ASSERT_TRUE(with.k_estimate.has_value());
    EXPECT_NEAR(*with.k_estimate, derive(c).tau_s / *alone.time_constant_s, 1e-12 * kK);
    EXPECT_NEAR(*with.k_estimate, kK, 4.0 * *with.k_sd + 3.0 * kK * kK / c.loop.gain);
  }
}

// A k < 0 log (loop/lock_theory.hpp: a lock across the wrap, [0, 2 pi m] on a wrap ramp, [-pi m, pi m] centered):
// the log alone tells the sign (the output jumps toward zero at resets: procedures/crosstalk_sign.hpp) and, since a
// k < 0 loop never locks on a bipolar ramp, reads the default architecture as wrap (a centered record's band is the
// same in applied rate: the bias absorbs the difference). The band and T against the closed forms with the budget
// above, the entry edge (the lower one of this rising sweep) with four times it: a k < 0 fit reads it from the exit
// alone, the exit's edge less the span, each with the exit's error (tests/procedures/negative_k_deadband_test.cpp).
// With the config, k = -tau / T; no plateau, so no k from it; the scale-factor error is 0 within 3 sds plus 3 m / K.
TEST(LogAnalysis, NegativeKFromTheLogAlone) {
  for (RampReset arch : {RampReset::kWrap, RampReset::kCentered}) {
    const GyroConfig c = test::linear_gyro(-kK, arch, 15);
    const Truth t = truth_of(c, 60.0);
    const SweepLog log = simulated_log(c, 60.0);
    const std::string what(enum_to_name(arch));
    const AnalyzeResult r = analyze_log(log, {}, nullptr);
    ASSERT_EQ(r.method, AnalyzeMethod::kFit) << what << (r.fit ? r.fit->failure : "");
    EXPECT_EQ(r.k_sign, -1) << what;
    EXPECT_EQ(r.ramp_reset, RampReset::kWrap) << what;
    const double budget = model_error(c, t);
    EXPECT_NEAR(*r.lower_rad_per_s, t.lower, 4.0 * *r.lower_sd_rad_per_s + 4.0 * budget) << what;
    EXPECT_NEAR(*r.upper_rad_per_s, t.upper, 4.0 * *r.upper_sd_rad_per_s + budget) << what;
    EXPECT_NEAR(*r.time_constant_s, t.time_constant, 4.0 * *r.time_constant_sd_s + 4.0 * budget / t.half * t.time_constant)
        << what;
    ASSERT_TRUE(r.scale_factor_error.has_value()) << what;
    EXPECT_NEAR(*r.scale_factor_error, 0.0, 3.0 * *r.scale_factor_error_sd + 3.0 * kK / c.loop.gain) << what;
    ASSERT_TRUE(r.zero_output_interval.has_value());
    EXPECT_LT(std::abs(r.zero_output_interval->plateau_rad_per_s), 1e-3 * t.half) << what;
    const AnalyzeResult with = analyze_log(log, {}, &c);
    EXPECT_EQ(with.ramp_reset, arch) << what;  // the config's
    EXPECT_EQ(with.k_sign, -1) << what;
    ASSERT_TRUE(with.k_estimate.has_value());
    EXPECT_NEAR(*with.k_estimate, -kK, 4.0 * *with.k_sd + 4.0 * budget / t.half * kK) << what;
    EXPECT_FALSE(with.zero_output_interval->k_from_plateau.has_value()) << what;
  }
}

// A log without a resets column: the resets are read from the output's steps by the band's span, and the analysis
// is that of the log with them (within the budget: a reset placed within a group of samples).
TEST(LogAnalysis, ResetsInferredFromTheOutputsSteps) {
  const GyroConfig c = test::linear_gyro(kK, RampReset::kBipolar, 15);
  const Truth t = truth_of(c, 60.0);
  SweepLog log = simulated_log(c, 60.0);
  std::size_t resets = 0;
  for (std::int64_t n : log.resets) resets += static_cast<std::size_t>(n);
  log.resets.clear();
  const AnalyzeResult r = analyze_log(log, {}, nullptr);
  EXPECT_EQ(r.resets, ResetSource::kInferred);
  ASSERT_TRUE(r.procedure.has_value());
  std::size_t inferred = 0;
  for (std::int64_t n : r.procedure->record.resets) inferred += static_cast<std::size_t>(n);
  EXPECT_EQ(inferred, resets);
  expect_band(r, c, t, "resets inferred");
}

// Gaps and jitter in the time column: blocks by time, none across a gap, which is reported; the band is the same
// physics read from the longest stretch (the gap far from the band: 0.5 s of samples lost at the sweep's start).
TEST(LogAnalysis, GapsAreReportedNotAveragedAcross) {
  const GyroConfig c = test::linear_gyro(kK, RampReset::kBipolar, 15);
  const Truth t = truth_of(c, 60.0);
  SweepLog full = simulated_log(c, 60.0);
  SweepLog log;
  log.source = "gappy";
  for (std::size_t i = 0; i < full.size(); ++i) {
    if (i >= 300 && i < 350) continue;
    // Jitter of +-0.2 sample periods, deterministic.
    log.time_s.push_back(full.time_s[i] + 0.002 * std::sin(1.7 * static_cast<double>(i)));
    log.applied_rad_per_s.push_back(full.applied_rad_per_s[i]);
    log.output_rad_per_s.push_back(full.output_rad_per_s[i]);
    log.resets.push_back(full.resets[i]);
  }
  const AnalyzeResult r = analyze_log(log, {}, nullptr);
  ASSERT_EQ(r.gaps.size(), 1u);
  EXPECT_NEAR(r.gaps[0].start_s, full.time_s[299], 0.003);
  EXPECT_NEAR(r.gaps[0].end_s, full.time_s[350], 0.003);
  EXPECT_NEAR(r.segment_start_s, full.time_s[350], 0.003);
  EXPECT_FALSE(r.warnings.empty());
  expect_band(r, c, t, "gaps");
}

// The scale-factor error from the linear part: the output scaled by 1 + eps (eps = 1 %) reads eps back within 3 of
// its sds (the noiseless sawtooth's periods scatter by a sample at each end), and without it 0.
TEST(LogAnalysis, ScaleFactorErrorFromTheLinearPart) {
  const GyroConfig c = test::linear_gyro(kK, RampReset::kBipolar, 15);
  SweepLog log = simulated_log(c, 60.0);
  const AnalyzeResult plain = analyze_log(log, {}, nullptr);
  ASSERT_TRUE(plain.scale_factor_error.has_value());
  EXPECT_NEAR(*plain.scale_factor_error, 0.0, 3.0 * *plain.scale_factor_error_sd + 3.0 * kK / c.loop.gain);
  for (double& y : log.output_rad_per_s) y *= 1.01;
  const AnalyzeResult r = analyze_log(log, {}, nullptr);
  ASSERT_TRUE(r.scale_factor_error.has_value());
  EXPECT_LT(*r.scale_factor_error_sd, 0.003);
  EXPECT_NEAR(*r.scale_factor_error, 0.01, 3.0 * *r.scale_factor_error_sd + 3.0 * kK / c.loop.gain);
}

// A band the record's noise hides says so: "not resolved" in the text, resolved false in the JSON.
TEST(LogAnalysis, UnresolvedBandSaysSo) {
  GyroConfig c = test::linear_gyro(kK, RampReset::kBipolar, 15);
  c.noise.arw_deg_per_sqrt_h = 0.04;
  const AnalyzeResult r = analyze_log(simulated_log(c, 20.0), {}, nullptr);
  ASSERT_TRUE(r.found);
  ASSERT_TRUE(r.half_width_sd_rad_per_s.has_value());
  EXPECT_GT(*r.half_width_sd_rad_per_s, *r.half_width_rad_per_s / 3.0);
  EXPECT_FALSE(r.resolved);
  EXPECT_NE(summary_text(r).find("not resolved"), std::string::npos) << summary_text(r);
}

std::vector<std::string> keys_of(const nlohmann::ordered_json& j) {
  std::vector<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
  return keys;
}

// analyze --json's keys, in order (SPEC.md; users' scripts read them), with a band and for the straight line.
TEST(LogAnalysis, JsonKeysInSpecOrder) {
  const GyroConfig c = test::linear_gyro(kK, RampReset::kBipolar, 15);
  const nlohmann::ordered_json j = to_json(analyze_log(simulated_log(c, 60.0), {}, nullptr));
  const std::vector<std::string> head{"log",
                                      "samples",
                                      "ramp_reset",
                                      "method",
                                      "found",
                                      "resolved",
                                      "reading",
                                      "lower_deg_per_h",
                                      "upper_deg_per_h",
                                      "half_width_deg_per_h",
                                      "center_deg_per_h",
                                      "lower_sd_deg_per_h",
                                      "upper_sd_deg_per_h",
                                      "half_width_sd_deg_per_h",
                                      "center_sd_deg_per_h",
                                      "bias_deg_per_h",
                                      "bias_sd_deg_per_h",
                                      "scale_factor_error_ppm",
                                      "scale_factor_error_sd_ppm",
                                      "time_constant_s",
                                      "time_constant_sd_s",
                                      "k_sign",
                                      "k_estimate",
                                      "k_sd",
                                      "fit",
                                      "zero_output_interval",
                                      "record_block_s",
                                      "record_blocks",
                                      "resets",
                                      "segment_start_s",
                                      "segment_end_s",
                                      "gaps",
                                      "warnings",
                                      "block_size",
                                      "block_applied_deg_per_h",
                                      "block_output_deg_per_h",
                                      "block_output_se_deg_per_h"};
  EXPECT_EQ(keys_of(j), head);
  EXPECT_EQ(j["method"], "fit");
  EXPECT_TRUE(j["k_estimate"].is_null());  // no gyro config

  SweepLog line;
  line.source = "line.csv";
  for (int i = 0; i < 400; ++i) {
    line.time_s.push_back(0.01 * i);
    line.applied_rad_per_s.push_back(1e-4 * (i - 200));
    line.output_rad_per_s.push_back(1.001 * (1e-4 * (i - 200) + 2e-6));
  }
  const nlohmann::ordered_json jl = to_json(analyze_log(line, {}, nullptr));
  EXPECT_EQ(keys_of(jl), head);
  EXPECT_EQ(jl["method"], "line (no zero-output interval found)");
  EXPECT_TRUE(jl["half_width_deg_per_h"].is_null());
  EXPECT_NEAR(jl["scale_factor_error_ppm"].get<double>(), 1000.0, 1e-6);
  EXPECT_NEAR(jl["bias_deg_per_h"].get<double>(), 2e-6 * kDegPerHPerRadPerS, 1e-9);
}

TEST(LogAnalysis, RefusesWhatIsNoSweep) {
  SweepLog log;
  log.source = "flat.csv";
  for (int i = 0; i < 100; ++i) {
    log.time_s.push_back(i);
    log.applied_rad_per_s.push_back(1e-4);
    log.output_rad_per_s.push_back(1e-4);
  }
  try {
    analyze_log(log, {}, nullptr);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("flat.csv: the applied rate is constant"), std::string::npos) << e.what();
  }
  log.applied_rad_per_s[5] = 2e-4;
  AnalyzeOptions o;
  o.block_samples = 34;
  EXPECT_THROW(analyze_log(log, o, nullptr), InputError);
}

}  // namespace
}  // namespace foglab
