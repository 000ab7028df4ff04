// The dead-band procedures of issue 4 (PHYSICS.md sections 5 and 8), both run on the phase engine:
//  - injected (the self-test): the injector sweeps a simulated rate from `from` to `to` at `sweep rate` on top of
//    a constant true rate; the gyro needs no turntable.
//  - turntable: a table turning about the vertical at W sweeps the level axis through east over `span`, so the
//    earth-rate component crosses zero at Omega_e cos(lat) W.
// Both record block means of input (true + nominal injected rate) and output, then
//  1. read the zero-output interval model-free (zero_output.hpp): the raw reading, and k from the plateau;
//  2. fit the swept-loop model (crosstalk scale, bias) to the whole record: the best estimate of the static edges,
//     with uncertainties (swept_fit.hpp). lower/upper/half_width/center are the fit's unless the fit failed.
// The turntable also reports the paper's eq. 10 reading Omega_e cos(lat) sin(alpha), alpha = W T_zero / 2.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "foglab/config/gyro_config.hpp"
#include "foglab/procedures/sweep_record.hpp"
#include "foglab/procedures/swept_fit.hpp"
#include "foglab/procedures/zero_output.hpp"

namespace foglab {

enum class DeadbandMethod { kInjected, kTurntable };

struct DeadbandOptions {
  DeadbandMethod method = DeadbandMethod::kInjected;
  // injected: simulated rate from -> to (rad/s) at sweep_rate (rad/s^2), over a true applied rate
  double from_rad_per_s = 0.0;
  double to_rad_per_s = 0.0;
  double sweep_rate_rad_per_s2 = 0.0;
  double true_rate_rad_per_s = 0.0;
  // turntable
  double table_rate_deg_per_s = 0.001;
  double span_deg = 0.0;
  double tilt_deg = 0.0;
  // the sample engine instead of the phase engine
  bool sample_engine = false;
  // analysis blocks (0: automatic) and an optional trace of the engine's output samples
  double block_s = 0.0;
  std::string trace_path;
  // Called once per analysis block of the recording with the gyro time done and the sweep's total (s); may be empty.
  std::function<void(double done_s, double total_s)> progress;
};

struct DeadbandResult {
  DeadbandMethod method = DeadbandMethod::kInjected;
  // Best estimate (input rates, rad/s) and where it came from: "fit" or "zero-output".
  double lower_rad_per_s = 0.0;
  double upper_rad_per_s = 0.0;
  std::string source = "fit";
  double k_estimate = 0.0;
  double gyro_time_s = 0.0;
  ZeroOutputReading raw;
  double k_plateau = 0.0;
  SweptFit fit;
  bool fit_ok = false;
  double fit_lower_rad_per_s = 0.0;
  double fit_upper_rad_per_s = 0.0;
  double fit_half_width_sd_rad_per_s = 0.0;
  std::optional<double> theory_lower_rad_per_s;
  std::optional<double> theory_upper_rad_per_s;
  double eq10_half_width_rad_per_s = 0.0;  // turntable only
  // The ramp's diffusion constant estimated from the record's noise (0: no noise seen), and the fit model it chose.
  double diffusion_rad2_per_s = 0.0;
  double locked_spread_rad = 0.0;            // sqrt(D tau / k) at the fitted scale
  double exit_time_sd_s = 0.0;               // the noise-aware model's spread of the exit time
  std::string fit_model = "deterministic";  // or "noise-aware" (the ramp density, swept_loop_model.hpp)
  SweepRecord record;
};

// Fills the options left at zero with defaults from the configuration (see the .cpp).
DeadbandOptions with_defaults(const GyroConfig& config, DeadbandOptions options);

DeadbandResult run_deadband(const GyroConfig& config, const DeadbandOptions& options);

// Runs `engine` (anything with derived() and next_output(), e.g. PhaseEngine) over `duration` seconds and keeps
// block means of input (true + nominal injected) and output, with a trace at o.trace_path if set. Instantiated in
// the .cpp for the phase, sample and board-axis engines.
template <class Engine>
SweepRecord record_sweep(Engine& engine, double duration, const DeadbandOptions& o);

// Steps 1 and 2 on a record already taken (also for the analysis of logs).
DeadbandResult analyze_sweep(const GyroConfig& config, SweepRecord record, DeadbandMethod method);

}  // namespace foglab
