// `foglab analyze` on a sweep the phase engine itself recorded: the fitted static band must be the simulation's own
// truth, lock_interval_rate_rad_per_s (loop/lock_theory.hpp), and the model-free zero-output interval must sit
// inside it (locking and unlocking take ~tau/k at each edge).
//
// Gyro: the paper's optics, bipolar ramp, linear crosstalk k = 1e-4 (band +-2 pi k / K_s = +-36.3 deg/h, tau/k =
// 0.108 s), no noise, 100 Hz output. Sweep: -3 to +3 half-widths in 60 s (3.6 deg/h/s: the band is crossed in
// 20 s = 186 tau/k; plateau (tau/k) dOmega/dt = 0.39 deg/h).
// Tolerance: the fit's own 4 sigma plus the model's error. The slow-time model drops terms of relative order k/K:
// the discrete loop (rate register s_{n+1} = (1-K) s_n - K (k R_n + phi), R_{n+1} = R_n + s_{n+1}) has its slow
// mode at (tau/k)(1 - k (1/K - 1) + ...), 3.5e-4 below tau/k here, and its mean output differs by O(k) (PHYSICS.md
// section 5, "Discrete map"). Budget 3 k/K relative, plus, for an edge reached at dOmega/dt, the integrator's lag of
// 1/K transit times, tau dOmega/dt / K.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/io/trace_writer.hpp"
#include "foglab/loop/lock_theory.hpp"
#include "foglab/loop/phase_engine.hpp"
#include "support/temp_log.hpp"

namespace foglab {
namespace {

struct CliResult {
  int status = 0;
  std::string out;
};

CliResult run_cli(const std::string& args) {
  CliResult r;
  const std::string cmd = std::string(FOGLAB_CLI) + " " + args + " 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) r.out.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

GyroConfig sweep_gyro() {
  GyroConfig c;
  c.name = "sweep";
  c.loop.ramp_reset = RampReset::kBipolar;
  c.crosstalk.model = CrosstalkModel::kLinear;
  c.crosstalk.k = 1e-4;
  c.mount.axis_azimuth_deg = 90.0;  // level, east: no earth rate
  return c;
}

// Runs the sweep from -3h to +3h (rad/s) and writes the simulator's trace columns.
void write_sweep(const GyroConfig& config, double half_width, double duration_s, const std::string& path) {
  const double from = -3.0 * half_width, to = 3.0 * half_width;
  PhaseEngine engine(config, std::make_shared<LinearRate>(from, (to - from) / duration_s));
  auto trace = make_trace_writer(path, {{"time_s"}, {"rate_deg_per_h"}, {"applied_deg_per_h"}, {"ramp_phase_rad"},
                                        {"resets", true}});
  while (engine.time_s() < duration_s) {
    const OutputSample s = engine.next_output();
    const double row[] = {s.time_s, rad_per_s_to_deg_per_h(s.rate_rad_per_s), rad_per_s_to_deg_per_h(s.input_rad_per_s),
                          s.ramp_phase_rad, static_cast<double>(s.resets)};
    trace->write_row(row);
  }
  trace->close();
}

TEST(AnalyzeSweep, FitReturnsTheSimulationsOwnBand) {
  const GyroConfig config = sweep_gyro();
  const DerivedQuantities d = derive(config);
  const auto band = lock_interval_rate_rad_per_s(config);
  ASSERT_TRUE(band.has_value());
  const double lower = rad_per_s_to_deg_per_h(band->lower_rad);
  const double upper = rad_per_s_to_deg_per_h(band->upper_rad);
  const double h = 0.5 * (upper - lower);
  const double duration = 60.0;
  testing::TempDir dir;
  const std::string trace = std::getenv("FOGLAB_KEEP_SWEEP") ? std::string(std::getenv("FOGLAB_KEEP_SWEEP"))
                                                              : dir.path("sweep.csv");
  write_sweep(config, band->upper_rad, duration, trace);

  const CliResult r = run_cli("analyze " + trace + " --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  const double sweep = 6.0 * h / duration;  // deg/h per s
  const double model_rel = 3.0 * config.crosstalk.k / config.loop.gain;
  const double model_error = model_rel * h + (1.0 / config.loop.gain) * d.tau_s * sweep;
  const double tol_lower = 4.0 * j["lower_sd_deg_per_h"].get<double>() + model_error;
  const double tol_upper = 4.0 * j["upper_sd_deg_per_h"].get<double>() + model_error;
  EXPECT_NEAR(j["lower_deg_per_h"].get<double>(), lower, tol_lower) << r.out.substr(0, 1500);
  EXPECT_NEAR(j["upper_deg_per_h"].get<double>(), upper, tol_upper);
  EXPECT_NEAR(j["half_width_deg_per_h"].get<double>(), h, 0.5 * (tol_lower + tol_upper));
  EXPECT_NEAR(j["bias_deg_per_h"].get<double>(), 0.0, tol_lower);
  // No scale error was simulated: the output is -<s>/K_s exactly. Budget: the model error relative to h.
  EXPECT_NEAR(j["scale_factor_error_ppm"].get<double>(), 0.0,
              4.0 * j["scale_factor_error_sd_ppm"].get<double>() + 1e6 * model_error / h);
  // tau / k from the fit.
  EXPECT_NEAR(j["time_constant_s"].get<double>(), d.tau_s / config.crosstalk.k,
              4.0 * j["time_constant_sd_s"].get<double>() + model_rel * d.tau_s / config.crosstalk.k);

  // The model-free interval. Entering lock takes a few tau/k, so its lower end sits above the static edge by up to
  // ~10 (tau/k) dOmega/dt plus a block. Locked, u trails -Omega_in by the plateau (tau/k) dOmega/dt, so the ramp
  // reaches its end, and the lock breaks, only at Omega_in = upper + (tau/k) dOmega/dt: the upper end lies past the
  // static edge by up to that, within a block.
  const auto& z = j["zero_output_interval"];
  ASSERT_FALSE(z.is_null());
  const double lag = d.tau_s / config.crosstalk.k * sweep;
  const double block = 6.0 * h / 400.0;
  EXPECT_GE(z["lower_deg_per_h"].get<double>(), lower - model_error);
  EXPECT_LE(z["lower_deg_per_h"].get<double>(), lower + 10.0 * lag + block);
  EXPECT_LE(z["upper_deg_per_h"].get<double>(), upper + lag + model_error);
  EXPECT_GE(z["upper_deg_per_h"].get<double>(), upper - block);
  EXPECT_NEAR(z["plateau_deg_per_h"].get<double>(), d.tau_s / config.crosstalk.k * sweep,
              0.01 * d.tau_s / config.crosstalk.k * sweep + 4.0 * z["plateau_se_deg_per_h"].get<double>());
}

// The same through the simulator's own command: `foglab deadband --out` writes the trace, `foglab analyze` reads it.
// Sweep -100 .. 100 deg/h at 4 (deg/h)/s; same gyro and tolerance budget as above.
TEST(AnalyzeSweep, DeadbandTraceGivesBackItsBand) {
  const GyroConfig config = sweep_gyro();
  const DerivedQuantities d = derive(config);
  const auto band = lock_interval_rate_rad_per_s(config);
  ASSERT_TRUE(band.has_value());
  const double lower = rad_per_s_to_deg_per_h(band->lower_rad);
  const double upper = rad_per_s_to_deg_per_h(band->upper_rad);
  const double h = 0.5 * (upper - lower);
  testing::TempDir dir;
  const std::string toml = dir.write("k.toml",
                                     "name = \"k1e-4\"\n[optics]\ncoil_length_m = 2200.0\ncoil_diameter_m = 0.120\n"
                                     "wavelength_nm = 1550.0\ngroup_index = 1.468\n[loop]\nramp_bits = 15\n"
                                     "ramp_reset = \"bipolar\"\ngain = 0.25\noutput_rate_hz = 100.0\n[crosstalk]\n"
                                     "model = \"linear\"\nk = 1e-4\n[mount]\naxis_azimuth_deg = 90.0\n");
  const std::string trace = dir.path("db.csv");
  const CliResult sim = run_cli("deadband " + toml + " --method injected --from -100 --to 100 --sweep-rate 4 --out " +
                                trace + " --json --no-points");
  ASSERT_EQ(sim.status, 0) << sim.out;
  const CliResult r = run_cli("analyze " + trace + " --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  const double sweep = 4.0;
  const double model_error = 3.0 * config.crosstalk.k / config.loop.gain * h + d.tau_s * sweep / config.loop.gain;
  EXPECT_NEAR(j["lower_deg_per_h"].get<double>(), lower, 4.0 * j["lower_sd_deg_per_h"].get<double>() + model_error);
  EXPECT_NEAR(j["upper_deg_per_h"].get<double>(), upper, 4.0 * j["upper_sd_deg_per_h"].get<double>() + model_error);
}

}  // namespace
}  // namespace foglab
