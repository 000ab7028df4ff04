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

#include "foglab/config/gyro_config.hpp"
#include "foglab/procedures/deadband_options.hpp"
#include "foglab/procedures/deadband_result.hpp"
#include "foglab/procedures/sweep_record.hpp"

namespace foglab {

// Fills the options left at zero with defaults from the configuration (see the .cpp).
DeadbandOptions with_defaults(const GyroConfig& config, DeadbandOptions options);

// The sweep's gyro time of options with their defaults: |to - from| / sweep rate, or span / table rate.
double sweep_duration_s(const DeadbandOptions& options);

// InputError, naming the option as the CLI spells it, for options (with defaults) that cannot run: a sweep rate,
// table rate or span that is not positive, equal ends, an end outside the loop's unambiguous range, more than 1e7 s
// of gyro time, or blocks outside [one output sample, 1/16 of the sweep]. run_deadband checks them first.
void check_deadband_options(const GyroConfig& config, const DeadbandOptions& options);

DeadbandResult run_deadband(const GyroConfig& config, const DeadbandOptions& options);

// Runs `engine` (anything with derived() and next_output(), e.g. PhaseEngine) over `duration` seconds and keeps
// block means of input (true + nominal injected) and output, with a trace at o.trace_path if set. Instantiated in
// the .cpp for the phase, sample and board-axis engines.
template <class Engine>
SweepRecord record_sweep(Engine& engine, double duration, const DeadbandOptions& o);

// Steps 1 and 2 on a record already taken (also for the analysis of logs). noise_free: the record was simulated
// from `config` without any random source ([noise] ARW 0, no random suppression), so the deterministic fit is the
// model, whatever the record's block differences (a sine's or a coarse ramp's structure) suggest; a log's analysis
// leaves it false and decides from the record's noise. observer (may be empty) follows the fit: "the swept loop",
// pass 1, then for a noisy record "the noise-aware model", pass 2 of 2 (iteration 0 also while the noise-aware
// model's time steps are sized). fit_ks_factor: the config is a log's stand-in (log_gyro.hpp), whose tau and K_s are
// not known: the fit frees K_s too (SweptModelParams::ks_factor), so that the band and T = tau / k are fitted apart.
DeadbandResult analyze_sweep(const GyroConfig& config, SweepRecord record, DeadbandMethod method,
                             bool noise_free = false, const FitObserver& observer = {}, bool fit_ks_factor = false);

// Whether a run of `config` draws no random number: no ARW, and no suppression that randomises the modulation.
bool simulation_is_noise_free(const GyroConfig& config);

}  // namespace foglab
