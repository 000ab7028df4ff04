// `analyze` without the gyro config on the paper's 2400 s self-test (issue 14 section 1): the paper's gyro
// (examples/chen2020.toml: closed form +-0.05809 deg/h, tau/k = 67.33 s, no bias), swept at 1.2e-4 (deg/h)/s from
// deadband's default span, the trace written as `deadband --out` writes it, read back as a log (rate_log.hpp) and
// analysed from the log alone.
//  - Noiseless: the band's half width and T within 2 % of the closed form, the centre within 2 % of the half width,
//    read and analysed in under 2 s of wall time (a Release build; this label is left out of the sanitizer build).
//  - Six seeds of ARW 0.0003 deg/sqrt(h): each |error| within 3 reported sds (half width, centre, T), and the
//    reported sds of the half width and T within 0.4x to 2.5x of the six estimates' scatter (their sample sd: with
//    six values it is itself uncertain by ~30 %, so the band is wide).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "foglab/config/derived.hpp"
#include "foglab/config/load_config.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/loop/lock_theory.hpp"
#include "foglab/procedures/deadband_procedure.hpp"
#include "foglab/procedures/log_analysis.hpp"
#include "foglab/procedures/rate_log.hpp"
#include "support/temp_dir.hpp"

namespace foglab {
namespace {

struct Reading {
  double half, half_sd, center, center_sd, tc, tc_sd;
};

// The sweep written by deadband, then analysed as a log without a gyro config (wall time in *seconds).
Reading analyse_trace(const GyroConfig& c, const std::string& path, double* seconds = nullptr) {
  DeadbandOptions o;
  o.sweep_rate_rad_per_s2 = deg_per_h_to_rad_per_s(1.2e-4);
  o.trace_path = path;
  run_deadband(c, o);
  const auto start = std::chrono::steady_clock::now();
  LogOptions lo;
  lo.path = path;
  lo.max_rows = kDefaultAnalyzeMaxRows;
  const AnalyzeResult r = analyze_log(read_sweep_log(lo), {}, nullptr);
  if (seconds) *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.method, AnalyzeMethod::kFit);
  return {*r.half_width_rad_per_s, *r.half_width_sd_rad_per_s, *r.center_rad_per_s, *r.center_sd_rad_per_s,
          *r.time_constant_s, *r.time_constant_sd_s};
}

double sample_sd(const std::vector<double>& x) {
  double m = 0.0;
  for (double v : x) m += v / static_cast<double>(x.size());
  double s = 0.0;
  for (double v : x) s += (v - m) * (v - m);
  return std::sqrt(s / static_cast<double>(x.size() - 1));
}

TEST(LogAnalysisSeeds, PaperSelfTestFromTheLogAlone) {
  const GyroConfig paper = load_gyro_config(std::string(FOGLAB_SOURCE_DIR) + "/examples/chen2020.toml");
  const auto band = lock_interval_rate_rad_per_s(paper);
  const double half = 0.5 * (band->upper_rad - band->lower_rad);
  const double tc = derive(paper).tau_s / paper.crosstalk.k;
  test::TempDir dir;

  double seconds = 0.0;
  const Reading clean = analyse_trace(paper, (dir / "paper.csv").string(), &seconds);
  EXPECT_NEAR(clean.half, half, 0.02 * half);
  EXPECT_NEAR(clean.center, 0.0, 0.02 * half);
  EXPECT_NEAR(clean.tc, tc, 0.02 * tc);
  EXPECT_LT(seconds, 2.0);

  std::vector<Reading> seeds;
  for (int seed = 1; seed <= 6; ++seed) {
    GyroConfig c = paper;
    c.noise.arw_deg_per_sqrt_h = 0.0003;
    c.noise.seed = seed;
    seeds.push_back(analyse_trace(c, (dir / ("seed" + std::to_string(seed) + ".csv")).string()));
  }
  std::vector<double> halves, tcs;
  for (const Reading& r : seeds) {
    halves.push_back(r.half);
    tcs.push_back(r.tc);
    EXPECT_LE(std::abs(r.half - half), 3.0 * r.half_sd);
    EXPECT_LE(std::abs(r.center), 3.0 * r.center_sd);
    EXPECT_LE(std::abs(r.tc - tc), 3.0 * r.tc_sd);
  }
  const double half_scatter = sample_sd(halves);
  const double tc_scatter = sample_sd(tcs);
  for (const Reading& r : seeds) {
    EXPECT_GE(r.half_sd, 0.4 * half_scatter);
    EXPECT_LE(r.half_sd, 2.5 * half_scatter);
    EXPECT_GE(r.tc_sd, 0.4 * tc_scatter);
    EXPECT_LE(r.tc_sd, 2.5 * tc_scatter);
  }
}

}  // namespace
}  // namespace foglab
