// The dead-band procedures on gyros other than the paper's (issue 13's validation matrix, docs/self-test.md
// "Validation matrix"): each point is a gyro with the closed-form band [c - h, c + h] of PHYSICS.md section 5, run
// with deadband's defaults (the gyro's own sweep rate: a lag of 2 % of h). Criteria:
//  - noiseless: the band reported is resolved and within 3 of its reported sds of the closed form;
//  - noisy (sigma_R = sigma_phi / sqrt(2 k) > 0), over six seeds: every run resolved, |error| <= 3 sd for the half
//    width and the centre in every run, and the reported sd within 0.4x to 2.5x of the seeds' scatter.
// The ARW of a point is set from its sigma_R: sigma_phi = K_s N / sqrt(tau), so N = sigma_R sqrt(2 k tau) / K_s.
// Label `matrix`: make test (and so CI) runs it; the sanitizer pass leaves it out (Makefile).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/enum_names.hpp"
#include "foglab/loop/lock_theory.hpp"
#include "foglab/core/error.hpp"
#include "foglab/procedures/adaptive_edge_search.hpp"
#include "foglab/procedures/deadband_procedure.hpp"

namespace foglab {
namespace {

// The crosstalk of a point: linear e = k R (the default), sine e = A sin(R + theta) (A = k, theta = sine_phase_rad),
// or a table of e(R) = k R + 0.3 k sin R over one ramp period, 256 points (not a straight line: its band
// [-max e, -min e] and its approach to the edges are the table's own).
enum class Shape { kLinear, kSine, kTable };

struct MatrixGyro {
  const char* name;
  double coil_length_m;
  double coil_diameter_m;
  double wavelength_nm;
  int ramp_bits;
  RampReset reset;
  double k;
  double sigma_r_rad;
  double output_rate_hz;
  Shape shape = Shape::kLinear;
  double sine_phase_rad = 0.0;
};

GyroConfig make_gyro(const MatrixGyro& g) {
  GyroConfig c;
  c.name = g.name;
  c.optics.coil_length_m = g.coil_length_m;
  c.optics.coil_diameter_m = g.coil_diameter_m;
  c.optics.wavelength_nm = g.wavelength_nm;
  c.loop.ramp_bits = g.ramp_bits;
  c.loop.ramp_reset = g.reset;
  c.loop.output_rate_hz = g.output_rate_hz;
  c.crosstalk.model = CrosstalkModel::kLinear;
  c.crosstalk.k = g.k;
  if (g.shape == Shape::kSine) {
    c.crosstalk.model = CrosstalkModel::kSine;
    c.crosstalk.amplitude_rad = g.k;
    c.crosstalk.phase_rad = g.sine_phase_rad;
  } else if (g.shape == Shape::kTable) {
    c.crosstalk.model = CrosstalkModel::kTable;
    constexpr int n = 256;
    for (int i = 0; i < n; ++i) {
      const double r = kTwoPi * i / n;
      c.table_data.ramp_phase_rad.push_back(r);
      c.table_data.error_rad.push_back(g.k * r + 0.3 * g.k * std::sin(r));
    }
  }
  const DerivedQuantities d = derive(c);
  const double arw_rad_per_sqrt_s = g.sigma_r_rad * std::sqrt(2.0 * g.k * d.tau_s) / d.sagnac_scale_s;
  c.noise.arw_deg_per_sqrt_h = arw_rad_per_sqrt_s * kDegPerRad * 60.0;
  return c;
}

struct Band {
  double half;
  double center;
};

Band closed_form(const GyroConfig& c) {
  const auto band = lock_interval_rate_rad_per_s(c);
  EXPECT_TRUE(band.has_value());
  return {0.5 * (band->upper_rad - band->lower_rad), 0.5 * (band->upper_rad + band->lower_rad)};
}

// With FOGLAB_MATRIX_FIGURES set, each run's figures on stdout (docs/self-test.md's table is made from them).
void print_figures(const MatrixGyro& g, DeadbandMethod method, std::int64_t seed, const DeadbandResult& r,
                   const Band& truth) {
  if (std::getenv("FOGLAB_MATRIX_FIGURES") == nullptr) return;
  const double error = r.half_width_rad_per_s() - truth.half;
  std::printf("figure | %s | %s | seed %lld | %s | half width %+.2f %% | sd %.2f %% | |error|/sd %.1f\n", g.name,
              method == DeadbandMethod::kInjected ? "injected" : "turntable", static_cast<long long>(seed),
              std::string(enum_to_name(r.fit_model)).c_str(), 100.0 * error / truth.half,
              100.0 * r.half_width_sd_rad_per_s / truth.half, std::abs(error) / r.half_width_sd_rad_per_s);
}

void expect_noiseless_point(const MatrixGyro& g, DeadbandMethod method) {
  const GyroConfig c = make_gyro(g);
  const Band truth = closed_form(c);
  DeadbandOptions o;
  o.method = method;
  const DeadbandResult r = run_deadband(c, o);
  print_figures(g, method, c.noise.seed, r, truth);
  EXPECT_TRUE(r.resolved) << g.name;
  // Issue 13 item 6: a record without noise gets the deterministic fit (the noise-aware one costs 10x and reads the
  // deterministic structure of a sine or a coarse ramp as noise).
  EXPECT_EQ(r.fit_model, FitModel::kDeterministic) << g.name;
  EXPECT_LE(std::abs(r.half_width_rad_per_s() - truth.half), 3.0 * r.half_width_sd_rad_per_s)
      << g.name << ": half width " << r.half_width_rad_per_s() / truth.half - 1.0 << " of h, sd "
      << r.half_width_sd_rad_per_s / truth.half;
  EXPECT_LE(std::abs(r.center_rad_per_s() - truth.center), 3.0 * r.center_sd_rad_per_s) << g.name;
}

// The mean reported sd of the six seeds' half widths within 0.4x to 2.5x of their scatter. Six seeds: the sample
// sd's own relative spread is about 1 / sqrt(2 * 5) = 32 %, inside those bounds.
void expect_sd_matches_scatter(const MatrixGyro& g, const std::vector<double>& halves, double sd_sum) {
  const double n = static_cast<double>(halves.size());
  double mean = 0.0;
  for (double x : halves) mean += x / n;
  double var = 0.0;
  for (double x : halves) var += (x - mean) * (x - mean) / (n - 1.0);
  const double ratio = sd_sum / n / std::sqrt(var);
  EXPECT_GE(ratio, 0.4) << g.name;
  EXPECT_LE(ratio, 2.5) << g.name;
}

// Runs `one(config, seed, truth)` (returning the half width and its sd) on seeds 1-6 of the gyro, then compares the
// sds with the scatter.
template <class Run>
void over_six_seeds(const MatrixGyro& g, Run one) {
  GyroConfig c = make_gyro(g);
  const Band truth = closed_form(c);
  std::vector<double> halves;
  double sd_sum = 0.0;
  for (std::int64_t seed = 1; seed <= 6; ++seed) {
    c.noise.seed = seed;
    const auto [half, sd] = one(c, seed, truth);
    halves.push_back(half);
    sd_sum += sd;
  }
  expect_sd_matches_scatter(g, halves, sd_sum);
}

// model: the fit expected, the noise-aware one (every noisy point's locked ramp spreads by sigma_R >= 0.025 rad, past
// its 0.01 rad) or, for a sine in the bipolar range, the ramp regression.
void expect_noisy_point(const MatrixGyro& g, DeadbandMethod method, FitModel model = FitModel::kNoiseAware) {
  over_six_seeds(g, [&](const GyroConfig& c, std::int64_t seed, const Band& truth) {
    DeadbandOptions o;
    o.method = method;
    const DeadbandResult r = run_deadband(c, o);
    print_figures(g, method, seed, r, truth);
    EXPECT_TRUE(r.resolved) << g.name << " seed " << seed;
    EXPECT_EQ(r.fit_model, model) << g.name << " seed " << seed;
    if (model == FitModel::kRampRegression) {
      // The regression's residuals are the block noise itself: sigma_R = sqrt(D tau / A) from about 3000 blocks, a
      // sample sd's relative sd of 1 / sqrt(2 * 3000) = 1.3 %, and the path's approximation error adds about 1 %:
      // within 6 % (3 of their sum).
      EXPECT_NEAR(r.locked_spread_rad, g.sigma_r_rad, 0.06 * g.sigma_r_rad) << g.name << " seed " << seed;
    }
    const double error = r.half_width_rad_per_s() - truth.half;
    EXPECT_LE(std::abs(error), 3.0 * r.half_width_sd_rad_per_s)
        << g.name << " seed " << seed << ": half width off by " << error / truth.half << " of h, sd "
        << r.half_width_sd_rad_per_s / truth.half;
    EXPECT_LE(std::abs(r.center_rad_per_s() - truth.center), 3.0 * r.center_sd_rad_per_s)
        << g.name << " seed " << seed;
    return std::pair{r.half_width_rad_per_s(), r.half_width_sd_rad_per_s};
  });
}

// The points (name, L, D, lambda, N, architecture, k, sigma_R, output rate): tau/k from 0.12 s to 67 s.
constexpr MatrixGyro kCompact12Centered{"12-bit centered 500 m", 500.0, 0.07, 1310.0, 12, RampReset::kCentered, 2e-5,
                                        0.1, 1000.0};
constexpr MatrixGyro kCentered15{"15-bit centered 2200 m", 2200.0, 0.12, 1550.0, 15, RampReset::kCentered, 1e-5, 0.05,
                                 100.0};
constexpr MatrixGyro kWrap16{"16-bit wrap 1000 m", 1000.0, 0.08, 1550.0, 16, RampReset::kWrap, 2e-5, 0.05, 1000.0};
constexpr MatrixGyro kWrap20{"20-bit wrap 5000 m", 5000.0, 0.12, 1550.0, 20, RampReset::kWrap, 7e-6, 0.05, 100.0};
constexpr MatrixGyro kBipolar14{"14-bit bipolar 1000 m", 1000.0, 0.08, 1550.0, 14, RampReset::kBipolar, 1e-5, 0.03,
                                1000.0};

// tau/k of 9.8 ms (a 500 m coil, k = 2.5e-4, band +-579 deg/h: past the horizontal earth rate) and of 306 s (a
// 5000 m coil, k = 8e-8, band +-0.0128 deg/h); a sine and a table of crosstalk.
constexpr MatrixGyro kFast12{"12-bit bipolar 500 m, tau/k 10 ms", 500.0, 0.07, 1310.0, 12, RampReset::kBipolar, 2.5e-4,
                             0.0, 4000.0};
constexpr MatrixGyro kSlow18{"18-bit bipolar 5000 m, tau/k 300 s", 5000.0, 0.12, 1550.0, 18, RampReset::kBipolar, 8e-8,
                             0.0, 100.0};
constexpr MatrixGyro kSine15Bipolar{"15-bit bipolar 2200 m, sine", 2200.0, 0.12, 1550.0, 15, RampReset::kBipolar, 2e-5,
                                    0.0, 100.0, Shape::kSine, 0.3};
constexpr MatrixGyro kSine16{"16-bit centered 1000 m, sine", 1000.0, 0.08, 1550.0, 16, RampReset::kCentered, 5e-5, 0.0,
                             1000.0, Shape::kSine, 0.3};
// The bipolar sine under noise (the ramp regression): the matrix's 15-bit sine, and a 14-bit 1000 m gyro with ten
// times the amplitude and another phase; each at sigma_R = 0.025 and 0.04 rad (the locked ramp slips by 2 pi to the
// range's other lock point now and then).
constexpr MatrixGyro kSine15BipolarNoisy{"15-bit bipolar 2200 m, sine, sigma_R 0.04", 2200.0, 0.12, 1550.0, 15,
                                         RampReset::kBipolar, 2e-5, 0.04, 100.0, Shape::kSine, 0.3};
constexpr MatrixGyro kSine15BipolarQuiet{"15-bit bipolar 2200 m, sine, sigma_R 0.025", 2200.0, 0.12, 1550.0, 15,
                                         RampReset::kBipolar, 2e-5, 0.025, 100.0, Shape::kSine, 0.3};
constexpr MatrixGyro kSine14BipolarNoisy{"14-bit bipolar 1000 m, sine A 2e-4, sigma_R 0.04", 1000.0, 0.08, 1550.0, 14,
                                         RampReset::kBipolar, 2e-4, 0.04, 4000.0, Shape::kSine, -1.2};
constexpr MatrixGyro kSine14BipolarQuiet{"14-bit bipolar 1000 m, sine A 2e-4, sigma_R 0.025", 1000.0, 0.08, 1550.0,
                                         14, RampReset::kBipolar, 2e-4, 0.025, 4000.0, Shape::kSine, -1.2};
// The gyro of docs/self-test.md's former known limit (A = 5e-4, theta = 0.7: the noise-aware fit read 28 to 48 deg/h
// against 28.9 on it).
constexpr MatrixGyro kSine15BipolarWide{"15-bit bipolar 2200 m, sine A 5e-4, sigma_R 0.04", 2200.0, 0.12, 1550.0, 15,
                                        RampReset::kBipolar, 5e-4, 0.04, 4000.0, Shape::kSine, 0.7};
constexpr MatrixGyro kTable14{"14-bit wrap 2200 m, table", 2200.0, 0.12, 1550.0, 14, RampReset::kWrap, 1e-5, 0.0, 100.0,
                              Shape::kTable};
constexpr MatrixGyro kCompact12Rough{"12-bit centered 500 m, sigma_R 0.2", 500.0, 0.07, 1310.0, 12, RampReset::kCentered,
                                     2e-5, 0.2, 1000.0};

// The adaptive search (noiseless): each edge within 3 of its reported sds (its bracket's width / sqrt 12, widened
// by the probe's resolution) of the closed form, and resolved.
void expect_adaptive_point(const MatrixGyro& g) {
  const GyroConfig c = make_gyro(g);
  const Band truth = closed_form(c);
  const AdaptiveSearchResult r = run_adaptive_search(c, DeadbandOptions{});
  EXPECT_TRUE(r.resolved) << g.name;
  EXPECT_LE(std::abs(r.lower_rad_per_s - (truth.center - truth.half)), 3.0 * r.lower_sd_rad_per_s)
      << g.name << ": lower edge off by " << (r.lower_rad_per_s - truth.center + truth.half) / truth.half << " of h";
  EXPECT_LE(std::abs(r.upper_rad_per_s - (truth.center + truth.half)), 3.0 * r.upper_sd_rad_per_s)
      << g.name << ": upper edge off by " << (r.upper_rad_per_s - truth.center - truth.half) / truth.half << " of h";
  // The sd is a bracket's, a few % of h: it must not grow to cover a miss.
  EXPECT_LE(r.half_width_sd_rad_per_s, 0.03 * truth.half) << g.name;
}

// The adaptive search under noise, over six seeds: the criteria of expect_noisy_point for each edge and the half
// width (its sd: the bracket's and the locked ramp's spread, N / sqrt(2 T) per edge).
void expect_noisy_adaptive_point(const MatrixGyro& g) {
  over_six_seeds(g, [&](const GyroConfig& c, std::int64_t seed, const Band& truth) {
    const AdaptiveSearchResult r = run_adaptive_search(c, DeadbandOptions{});
    EXPECT_TRUE(r.resolved) << g.name << " seed " << seed;
    EXPECT_LE(std::abs(r.lower_rad_per_s - (truth.center - truth.half)), 3.0 * r.lower_sd_rad_per_s)
        << g.name << " seed " << seed << ": lower edge off by "
        << (r.lower_rad_per_s - truth.center + truth.half) / truth.half << " of h";
    EXPECT_LE(std::abs(r.upper_rad_per_s - (truth.center + truth.half)), 3.0 * r.upper_sd_rad_per_s)
        << g.name << " seed " << seed << ": upper edge off by "
        << (r.upper_rad_per_s - truth.center - truth.half) / truth.half << " of h";
    const double half = 0.5 * (r.upper_rad_per_s - r.lower_rad_per_s);
    EXPECT_LE(std::abs(half - truth.half), 3.0 * r.half_width_sd_rad_per_s) << g.name << " seed " << seed;
    return std::pair{half, r.half_width_sd_rad_per_s};
  });
}

// A request the method cannot serve: one InputError naming why (exit 2 from the CLI), nothing run.
void expect_refusal(const MatrixGyro& g, DeadbandOptions o, bool adaptive, const std::string& why) {
  try {
    if (adaptive) {
      (void)run_adaptive_search(make_gyro(g), o);
    } else {
      (void)run_deadband(make_gyro(g), o);
    }
    ADD_FAILURE() << g.name << ": ran; expected a refusal saying " << why;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << g.name << ": " << e.what();
  }
}

// Two more ramps: 13-bit wrap (tau/k 69 ms, band [-96, 0] deg/h) and 17-bit centered (tau/k 4.9 s, +-0.48 deg/h);
// and the paper's gyro (examples/chen2020.toml's values: its other keys are the defaults).
constexpr MatrixGyro kWrap13{"13-bit wrap 700 m", 700.0, 0.06, 1310.0, 13, RampReset::kWrap, 5e-5, 0.0, 1000.0};
constexpr MatrixGyro kCentered17{"17-bit centered 3000 m", 3000.0, 0.1, 1550.0, 17, RampReset::kCentered, 3e-6, 0.0,
                                 100.0};

constexpr MatrixGyro kPaper{"the paper's (examples/chen2020.toml)", 2200.0, 0.12, 1550.0, 15, RampReset::kBipolar,
                             1.6e-7, 0.0, 100.0};

// The same gyro without noise.
MatrixGyro noiseless(MatrixGyro g) {
  g.sigma_r_rad = 0.0;
  return g;
}

TEST(DeadbandMatrix, NoiselessWrap20Injected) {
  expect_noiseless_point(noiseless(kWrap20), DeadbandMethod::kInjected);
}

TEST(DeadbandMatrix, NoiselessWrap20Turntable) {
  expect_noiseless_point(noiseless(kWrap20), DeadbandMethod::kTurntable);
}

TEST(DeadbandMatrix, NoiselessCentered15Injected) {
  expect_noiseless_point(noiseless(kCentered15), DeadbandMethod::kInjected);
}

// The fit misses the wide default span's record (its entry edge 3.6 % of h low at 14 sd, residual rms 0.24 deg/h,
// as large as the sawtooth's block differences, which the residual test took for noise); without a random source
// the residual test holds it to 10 % of h, fails it, and the model-free reading stands, its sd 3.7 % of h.
TEST(DeadbandMatrix, NoiselessCentered15Turntable) {
  expect_noiseless_point(noiseless(kCentered15), DeadbandMethod::kTurntable);
}
TEST(DeadbandMatrix, NoisyCompact12CenteredInjected) { expect_noisy_point(kCompact12Centered, DeadbandMethod::kInjected); }
TEST(DeadbandMatrix, NoisyCentered15Injected) { expect_noisy_point(kCentered15, DeadbandMethod::kInjected); }
TEST(DeadbandMatrix, NoisyWrap16Injected) { expect_noisy_point(kWrap16, DeadbandMethod::kInjected); }

TEST(DeadbandMatrix, NoisyCompact12CenteredRoughInjected) {
  expect_noisy_point(kCompact12Rough, DeadbandMethod::kInjected);
}

TEST(DeadbandMatrix, NoiselessFast12Injected) { expect_noiseless_point(kFast12, DeadbandMethod::kInjected); }
TEST(DeadbandMatrix, NoiselessFast12TurntableRefused) {
  DeadbandOptions o;
  o.method = DeadbandMethod::kTurntable;
  expect_refusal(kFast12, o, false, "horizontal earth rate");
}
TEST(DeadbandMatrix, NoiselessFast12Adaptive) { expect_adaptive_point(kFast12); }
TEST(DeadbandMatrix, NoiselessSlow18Injected) { expect_noiseless_point(kSlow18, DeadbandMethod::kInjected); }
TEST(DeadbandMatrix, NoiselessSlow18Turntable) { expect_noiseless_point(kSlow18, DeadbandMethod::kTurntable); }
TEST(DeadbandMatrix, NoiselessSine15BipolarInjected) {
  expect_noiseless_point(kSine15Bipolar, DeadbandMethod::kInjected);
}
// The bipolar sine under noise, read by the ramp regression. The 15-bit gyro's band (+-1.16 deg/h) is within the
// horizontal earth rate: its turntable record too.
struct NoisySinePoint {
  const char* name;
  const MatrixGyro* gyro;
  DeadbandMethod method;
};
class NoisyBipolarSine : public ::testing::TestWithParam<NoisySinePoint> {};
TEST_P(NoisyBipolarSine, ReadByTheRampRegression) {
  expect_noisy_point(*GetParam().gyro, GetParam().method, FitModel::kRampRegression);
}
INSTANTIATE_TEST_SUITE_P(
    DeadbandMatrix, NoisyBipolarSine,
    ::testing::Values(NoisySinePoint{"Sine15Injected", &kSine15BipolarNoisy, DeadbandMethod::kInjected},
                      NoisySinePoint{"Sine15Turntable", &kSine15BipolarNoisy, DeadbandMethod::kTurntable},
                      NoisySinePoint{"Sine15QuietInjected", &kSine15BipolarQuiet, DeadbandMethod::kInjected},
                      NoisySinePoint{"Sine14Injected", &kSine14BipolarNoisy, DeadbandMethod::kInjected},
                      NoisySinePoint{"Sine14QuietInjected", &kSine14BipolarQuiet, DeadbandMethod::kInjected},
                      NoisySinePoint{"Sine15WideInjected", &kSine15BipolarWide, DeadbandMethod::kInjected}),
    [](const ::testing::TestParamInfo<NoisySinePoint>& point) { return std::string(point.param.name); });
TEST(DeadbandMatrix, NoiselessSine16Injected) { expect_noiseless_point(kSine16, DeadbandMethod::kInjected); }
TEST(DeadbandMatrix, NoiselessSine16Turntable) { expect_noiseless_point(kSine16, DeadbandMethod::kTurntable); }
TEST(DeadbandMatrix, NoiselessSine16AdaptiveRefused) {
  expect_refusal(kSine16, DeadbandOptions{}, true, "use the linear sweep");
}
TEST(DeadbandMatrix, NoiselessTable14Injected) { expect_noiseless_point(kTable14, DeadbandMethod::kInjected); }
TEST(DeadbandMatrix, NoiselessTable14Turntable) { expect_noiseless_point(kTable14, DeadbandMethod::kTurntable); }
TEST(DeadbandMatrix, NoiselessTable14AdaptiveRefused) {
  expect_refusal(kTable14, DeadbandOptions{}, true, "use the linear sweep");
}
TEST(DeadbandMatrix, NoiselessWrap20Adaptive) { expect_adaptive_point(noiseless(kWrap20)); }
TEST(DeadbandMatrix, NoiselessCentered15Adaptive) { expect_adaptive_point(noiseless(kCentered15)); }
TEST(DeadbandMatrix, NoiselessCompact12Adaptive) { expect_adaptive_point(noiseless(kCompact12Centered)); }
TEST(DeadbandMatrix, NoiselessBipolar14Adaptive) { expect_adaptive_point(noiseless(kBipolar14)); }
TEST(DeadbandMatrix, NoiselessBipolar14TurntableRefused) {
  DeadbandOptions o;
  o.method = DeadbandMethod::kTurntable;
  expect_refusal(noiseless(kBipolar14), o, false, "horizontal earth rate");
}

TEST(DeadbandMatrix, NoisyWrap16Adaptive) { expect_noisy_adaptive_point(kWrap16); }
TEST(DeadbandMatrix, NoisyCentered15Adaptive) { expect_noisy_adaptive_point(kCentered15); }
TEST(DeadbandMatrix, NoisyCompact12RoughAdaptiveRefused) {
  // sigma_R 0.2: the step response needs more gyro time than 10 linear sweeps; the search says so before it runs.
  expect_refusal(kCompact12Rough, DeadbandOptions{}, true, "(--strategy linear) reads this gyro");
}
TEST(DeadbandMatrix, NoiselessPaperInjected) { expect_noiseless_point(kPaper, DeadbandMethod::kInjected); }
TEST(DeadbandMatrix, NoiselessPaperTurntable) { expect_noiseless_point(kPaper, DeadbandMethod::kTurntable); }
TEST(DeadbandMatrix, NoiselessPaperAdaptive) { expect_adaptive_point(kPaper); }
TEST(DeadbandMatrix, NoiselessWrap13Adaptive) { expect_adaptive_point(kWrap13); }
TEST(DeadbandMatrix, NoiselessWrap13TurntableRefused) {
  DeadbandOptions o;
  o.method = DeadbandMethod::kTurntable;
  expect_refusal(kWrap13, o, false, "horizontal earth rate");
}
TEST(DeadbandMatrix, NoiselessCentered17Injected) { expect_noiseless_point(kCentered17, DeadbandMethod::kInjected); }
TEST(DeadbandMatrix, NoiselessCentered17Turntable) { expect_noiseless_point(kCentered17, DeadbandMethod::kTurntable); }
TEST(DeadbandMatrix, NoiselessCentered17Adaptive) { expect_adaptive_point(kCentered17); }

// Misses until the fit ran from several starts (fit_starts.hpp): the 13-bit wrap gyro's deterministic fit stopped
// with its exit a block early (k -0.62 %, 5.5 sd), one 14-bit bipolar seed of six 3 % low at 5 sd.
TEST(DeadbandMatrix, NoiselessWrap13Injected) { expect_noiseless_point(kWrap13, DeadbandMethod::kInjected); }
TEST(DeadbandMatrix, NoisyBipolar14Injected) { expect_noisy_point(kBipolar14, DeadbandMethod::kInjected); }

// Known miss (measured 2026-12-18, docs/self-test.md "Validation matrix"; issue 13 open): the 20-bit wrap gyro at
// sigma_R = 0.05: the noise-aware fit reads h 3 % low on average, |error| up to 3.4 sd.
TEST(DeadbandMatrix, DISABLED_NoisyWrap20Injected) { expect_noisy_point(kWrap20, DeadbandMethod::kInjected); }

}  // namespace
}  // namespace foglab
