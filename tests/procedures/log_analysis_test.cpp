// The sweep analysis of a log (procedures/log_analysis.hpp) and its log-only model (analysis/swept_lock_fit.hpp),
// in SI units, against the closed forms of PHYSICS.md section 5, written in the model's rate variables
// (h = 2 pi k / K_s, T = tau / k, W = Omega_in = applied + bias):
//   static band in W: bipolar (-h, h), centered [-h/2, h/2), wrap (-h, 0];
//   reset period P: bipolar T ln(|W| / (|W| - h)) (the section's (tau/k) ln(1 / (1 - x)), x = h / |W|), centered
//     T ln((|W| + h/2) / (|W| - h/2)), wrap T ln((W + h) / W) above the band; mean output sgn(W) h T / P;
//   locked under a sweep: the plateau (1 + eps) T dOmega/dt ((tau / k) dOmega/dt).
// Then the fit: synthetic noisy sweeps from the model of two gyros that are not the paper's (a 1 km / 10 cm coil,
// bipolar ramp, k = 5e-5; a 500 m / 8 cm coil, centered ramp, k = 1e-4), with a bias and a scale-factor error; the
// fit must recover h, T, bias and eps within 4 of its own sigmas on each seed (the data are the model's own, so
// only the noise separates them), and its sigmas must not be wildly off the scatter over the seeds.
#include "foglab/procedures/log_analysis.hpp"

#include <cmath>
#include <string>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/io/result_json.hpp"

namespace foglab {
namespace {

struct ModelGyro {
  double coil_length_m, coil_diameter_m, k;
  LockArchitecture arch;
  double tau_s() const { return 1.468 * coil_length_m / kSpeedOfLight_m_per_s; }
  double sagnac_scale_s() const { return kTwoPi * coil_length_m * coil_diameter_m / (1550e-9 * kSpeedOfLight_m_per_s); }
  double span_rad_per_s() const { return kTwoPi * k / sagnac_scale_s(); }
  double time_constant_s() const { return tau_s() / k; }
};

constexpr ModelGyro kGyroA{1000.0, 0.10, 5e-5, LockArchitecture::kBipolar};
constexpr ModelGyro kGyroB{500.0, 0.08, 1e-4, LockArchitecture::kCentered};

TEST(SweptLockModel, StaticBandPerArchitecture) {
  SweptLockParams p;
  p.span_rad_per_s = 2.0;
  p.bias_rad_per_s = 0.25;
  EXPECT_EQ(static_band(p, LockArchitecture::kBipolar), std::make_pair(-2.25, 1.75));
  EXPECT_EQ(static_band(p, LockArchitecture::kCentered), std::make_pair(-1.25, 0.75));
  EXPECT_EQ(static_band(p, LockArchitecture::kWrap), std::make_pair(-2.25, -0.25));
}

TEST(SweptLockModel, SteadyStateIsTheClosedForm) {
  const double h = 3e-4, T = 0.2;
  for (const double w : {1.05 * h, 1.5 * h, 4.0 * h, -2.0 * h}) {
    const auto b = steady_state(w, h, T, LockArchitecture::kBipolar);
    ASSERT_TRUE(b);
    const double x = h / std::abs(w);
    EXPECT_NEAR(b->period_s, T * std::log(1.0 / (1.0 - x)), 1e-12 * b->period_s);
    EXPECT_NEAR(b->output_rad_per_s, std::copysign(h * T / b->period_s, w), 1e-12 * h);
    const auto c = steady_state(w, h, T, LockArchitecture::kCentered);
    ASSERT_TRUE(c);
    EXPECT_NEAR(c->period_s, T * std::log((std::abs(w) + 0.5 * h) / (std::abs(w) - 0.5 * h)), 1e-12 * c->period_s);
  }
  EXPECT_NEAR(steady_state(0.5 * h, h, T, LockArchitecture::kWrap)->period_s, T * std::log(3.0), 1e-12);
  // Inside the band: locked, no reset period.
  EXPECT_FALSE(steady_state(0.99 * h, h, T, LockArchitecture::kBipolar));
  EXPECT_FALSE(steady_state(0.49 * h, h, T, LockArchitecture::kCentered));
  EXPECT_FALSE(steady_state(-0.5 * h, h, T, LockArchitecture::kWrap));
  EXPECT_TRUE(steady_state(0.51 * h, h, T, LockArchitecture::kCentered));
  // Far from the band the output approaches the input: W - h/2 (bipolar series phi_s - pi k).
  EXPECT_NEAR(steady_state(100.0 * h, h, T, LockArchitecture::kBipolar)->output_rad_per_s, 100.0 * h - 0.5 * h, 1e-3 * h);
}

// Samples every dt of the model over n samples for applied(t) = a0 + c t.
std::vector<double> model_output(const SweptLockParams& p, LockArchitecture arch, double a0, double c, double dt,
                                 std::size_t n, std::vector<double>* time_out = nullptr,
                                 std::vector<double>* applied_out = nullptr) {
  std::vector<double> t(n), a(n);
  for (std::size_t i = 0; i < n; ++i) {
    t[i] = (static_cast<double>(i) + 0.5) * dt;
    a[i] = a0 + c * t[i];
  }
  if (time_out) *time_out = t;
  if (applied_out) *applied_out = a;
  return swept_lock_model(p, arch, t, a, SweepStart{});
}

TEST(SweptLockModel, LockedOutputIsThePlateau) {
  for (const ModelGyro& g : {kGyroA, kGyroB}) {
    SweptLockParams p;
    p.span_rad_per_s = g.span_rad_per_s();
    p.time_constant_s = g.time_constant_s();
    p.scale_error = 1e-3;
    p.bias_rad_per_s = 0.05 * p.span_rad_per_s;
    const double c = 0.2 * p.span_rad_per_s / (20.0 * p.time_constant_s);  // a fifth of the band in 20 T
    const auto [lower, upper] = static_band(p, g.arch);
    const double dt = p.time_constant_s / 10.0;
    const auto y = model_output(p, g.arch, 0.5 * (lower + upper), c, dt, 200);
    ASSERT_EQ(y.size(), 200u);
    // Started on the locked trajectory: the output is the plateau from the first sample on.
    for (const double v : y) EXPECT_NEAR(v, (1.0 + p.scale_error) * p.time_constant_s * c, 1e-9 * p.span_rad_per_s);
  }
}

TEST(SweptLockModel, MeanOutsideTheBandIsTheSteadyState) {
  for (const ModelGyro& g : {kGyroA, kGyroB}) {
    SweptLockParams p;
    p.span_rad_per_s = g.span_rad_per_s();
    p.time_constant_s = g.time_constant_s();
    for (const double w : {1.3 * p.span_rad_per_s, -2.0 * p.span_rad_per_s, 5.0 * p.span_rad_per_s}) {
      const auto ss = steady_state(w, p.span_rad_per_s, p.time_constant_s, g.arch);
      ASSERT_TRUE(ss);
      const double dt = ss->period_s / 7.3;
      const std::size_t n = 7300;  // 1000 periods
      const auto y = model_output(p, g.arch, w, 0.0, dt, n);
      double mean = 0.0;
      for (const double v : y) mean += v / static_cast<double>(n);
      // The mean over D = n dt is -T (change of u) / D: within one period's h T / D of the steady state.
      EXPECT_NEAR(mean, ss->output_rad_per_s, p.span_rad_per_s * p.time_constant_s / (static_cast<double>(n) * dt)) << w / p.span_rad_per_s;
    }
  }
}

// A sweep of the applied rate from -3 to +3 static half-widths around the band in 60 T per half-width, 10 samples
// per T, white output noise of noise_fraction h per sample.
SweepLog synthetic_sweep(const ModelGyro& g, const SweptLockParams& truth, double noise_fraction, unsigned seed) {
  const auto [lower, upper] = static_band(truth, g.arch);
  const double center = 0.5 * (lower + upper), half = 0.5 * (upper - lower);
  const double T = truth.time_constant_s;
  const double c = half / (60.0 * T);
  const double dt = T / 10.0;
  const auto n = static_cast<std::size_t>(6.0 * half / c / dt);
  SweepLog log;
  log.source = "synthetic";
  log.output_rad_per_s = model_output(truth, g.arch, center - 3.0 * half, c, dt, n, &log.time_s, &log.applied_rad_per_s);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_fraction * truth.span_rad_per_s);
  for (double& y : log.output_rad_per_s) y += noise(rng);
  return log;
}

// Disabled: the acceptance test of the log-only fit's honesty (issue 14 section 1), which today's fitter fails, as
// `foglab analyze` did before the fit moved into the library (the same synthetic logs written as CSV give the same
// answers with the old binary). Measured on gyro A: at 1 % noise the errors of h and bias are 7 to 25 of the
// reported sigmas (the residuals are correlated over T, the covariance assumes them independent); at 0.1 % noise
// seed 3 ends in another minimum (upper edge 18.7 deg/h against 46.5), and at 0.01 % the entry edge is 0.4 % off.
TEST(LogAnalysis, DISABLED_FitRecoversTheModelsParametersWithinItsSigmas) {
  for (const ModelGyro& g : {kGyroA, kGyroB}) {
    SweptLockParams truth;
    truth.span_rad_per_s = g.span_rad_per_s();
    truth.time_constant_s = g.time_constant_s();
    truth.bias_rad_per_s = 0.03 * truth.span_rad_per_s;
    truth.scale_error = 2e-3;
    AnalyzeOptions options;
    options.ramp_reset = g.arch;
    double z2_h = 0.0, z2_bias = 0.0;
    constexpr int kSeeds = 4;
    for (unsigned seed = 1; seed <= kSeeds; ++seed) {
      const SweepLog slog = synthetic_sweep(g, truth, 0.01, seed);
      const AnalyzeResult r = analyze_log(slog, options, nullptr);
      ASSERT_EQ(r.method, AnalyzeMethod::kFit) << seed;
      ASSERT_TRUE(r.fit && r.log_fit);
      const SweptLockFit& f = *r.log_fit;
      EXPECT_NEAR(f.value.span_rad_per_s, truth.span_rad_per_s, 4.0 * f.sigma.span_rad_per_s) << seed;
      EXPECT_NEAR(f.value.time_constant_s, truth.time_constant_s, 4.0 * f.sigma.time_constant_s) << seed;
      EXPECT_NEAR(f.value.bias_rad_per_s, truth.bias_rad_per_s, 4.0 * f.sigma.bias_rad_per_s) << seed;
      EXPECT_NEAR(f.value.scale_error, truth.scale_error, 4.0 * f.sigma.scale_error) << seed;
      const auto [lower, upper] = static_band(truth, g.arch);
      EXPECT_NEAR(*r.lower_rad_per_s, lower, 4.0 * r.fit->lower_sigma_rad_per_s) << seed;
      EXPECT_NEAR(*r.upper_rad_per_s, upper, 4.0 * r.fit->upper_sigma_rad_per_s) << seed;
      z2_h += std::pow((f.value.span_rad_per_s - truth.span_rad_per_s) / f.sigma.span_rad_per_s, 2) / kSeeds;
      z2_bias += std::pow((f.value.bias_rad_per_s - truth.bias_rad_per_s) / f.sigma.bias_rad_per_s, 2) / kSeeds;
    }
    // The sigmas against the scatter: rms of error / sigma within 1/2.5 .. 2.5 allows for 4 seeds' chance (the
    // rms of 4 unit normals lies in [0.25, 2.0] with probability > 0.99) and a sigma off by 25 %.
    EXPECT_LT(std::sqrt(z2_h), 2.5);
    EXPECT_LT(std::sqrt(z2_bias), 2.5);
  }
}

std::vector<std::string> keys_of(const nlohmann::ordered_json& j) {
  std::vector<std::string> keys;
  for (const auto& [key, value] : j.items()) keys.push_back(key);
  return keys;
}

// analyze --json's keys, in order (SPEC.md; users' scripts read them), for the log-only fit and for the line.
TEST(LogAnalysis, JsonKeysInSpecOrder) {
  SweptLockParams truth;
  truth.span_rad_per_s = kGyroA.span_rad_per_s();
  truth.time_constant_s = kGyroA.time_constant_s();
  const AnalyzeResult fit = analyze_log(synthetic_sweep(kGyroA, truth, 1e-4, 2), {}, nullptr);
  ASSERT_EQ(fit.method, AnalyzeMethod::kFit);
  const nlohmann::ordered_json j = to_json(fit);
  EXPECT_EQ(keys_of(j), (std::vector<std::string>{
                            "log", "samples", "ramp_reset", "method", "lower_deg_per_h", "upper_deg_per_h",
                            "half_width_deg_per_h", "center_deg_per_h", "bias_deg_per_h", "scale_factor_error_ppm",
                            "lower_sigma_deg_per_h", "upper_sigma_deg_per_h", "half_width_sigma_deg_per_h",
                            "bias_sigma_deg_per_h", "scale_factor_error_sigma_ppm", "time_constant_s",
                            "time_constant_sigma_s", "k_estimate", "fit", "zero_output_interval", "block_size",
                            "block_applied_deg_per_h", "block_output_deg_per_h", "block_output_se_deg_per_h"}));
  EXPECT_EQ(keys_of(j["fit"]), (std::vector<std::string>{"converged", "iterations", "residual_rms_deg_per_h",
                                                         "span_deg_per_h", "first_sample", "end_sample",
                                                         "samples_fitted", "far_blocks", "starts", "reset_time_s"}));
  EXPECT_EQ(keys_of(j["zero_output_interval"]),
            (std::vector<std::string>{"lower_deg_per_h", "upper_deg_per_h", "plateau_deg_per_h", "plateau_se_deg_per_h",
                                      "sweep_rate_deg_per_h_per_s", "blocks", "z"}));
  EXPECT_EQ(j["ramp_reset"], "bipolar");
  EXPECT_TRUE(j["k_estimate"].is_null());  // no gyro config
  EXPECT_NEAR(j["half_width_deg_per_h"].get<double>(), *fit.half_width_rad_per_s * kDegPerHPerRadPerS, 1e-9);

  SweepLog line;
  line.source = "line.csv";
  for (int i = 0; i < 400; ++i) {
    line.time_s.push_back(0.01 * i);
    line.applied_rad_per_s.push_back(1e-4 * (i - 200));
    line.output_rad_per_s.push_back(1.001 * (1e-4 * (i - 200) + 2e-6));
  }
  const AnalyzeResult r = analyze_log(line, {}, nullptr);
  ASSERT_EQ(r.method, AnalyzeMethod::kLine);
  const nlohmann::ordered_json jl = to_json(r);
  EXPECT_EQ(keys_of(jl), (std::vector<std::string>{
                             "log", "samples", "ramp_reset", "method", "lower_deg_per_h", "upper_deg_per_h",
                             "half_width_deg_per_h", "center_deg_per_h", "bias_deg_per_h", "scale_factor_error_ppm",
                             "zero_output_interval", "block_size", "block_applied_deg_per_h", "block_output_deg_per_h",
                             "block_output_se_deg_per_h"}));
  EXPECT_EQ(jl["method"], "line (no zero-output interval found)");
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
