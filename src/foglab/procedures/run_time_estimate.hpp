// How long a simulation will take on the wall clock, known before it starts, and the policy for long runs.
//   t_run = steps / R_phase                      phase engine: one step per transit time
//   t_run = steps * samples_per_tau / R_sample   sample engine: every ADC sample of each transit time
// R_phase = 5e7 steps/s and R_sample = 2e7 samples/s are about half and a quarter of the engines' single-core
// throughput in bench/ (BM_PhaseEngine 1.05e8 steps/s with noise, 2e8 without; BM_SampleEngine 5.7e7 to 1e8
// samples/s): the estimate errs long on a slower or busy machine. Policy: an hours-long run is deliberate, never
// the accident of a mistyped unit.
//  - estimated beyond kAnnounceRun_s (60 s): the estimate is announced (the CLI prints it on stderr, not with --quiet);
//  - estimated beyond kMaxRunWithoutConsent_s (1 h): refused, exit 2 naming the option, unless --allow-long.
#pragma once

#include <optional>
#include <string>

#include "foglab/config/gyro_config.hpp"
#include "foglab/loop/engine_kind.hpp"

namespace foglab {

inline constexpr double kPhaseStepsPerS = 5e7;
inline constexpr double kSampleSamplesPerS = 2e7;
inline constexpr double kAnnounceRun_s = 60.0;
inline constexpr double kMaxRunWithoutConsent_s = 3600.0;

double estimated_run_s(double transit_times, EngineKind engine, const GyroConfig& config);

// Applies the policy to a run of `transit_times` on `engine`: throws InputError("<option>: ...") when it is too long
// for consent (allow_long false); returns the announcement ("<gyro s> s of gyro time (...): estimated run time ...")
// when the run is long enough to announce.
std::optional<std::string> check_run_time_consent(const std::string& option, double transit_times, EngineKind engine,
                                                  const GyroConfig& config, bool allow_long);

}  // namespace foglab
