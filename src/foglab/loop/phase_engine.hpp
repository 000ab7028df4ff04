// The phase engine: the digital closed loop one transit time tau per step (PHYSICS.md section 3).
//
// State at step n: ramp register R_n, rate register s_n (the step that took R_{n-1} to R_n), DAC code c_n = Q(R_n).
//   d_n     = phi_s(t_n) + Delta_n + Delta^inj_n + e(c_n LSB) + w_n     demodulated error, register units
//             Delta_n = LSB wrap(c_n - c_{n-1}): the DAC step the interferometer sees (a 2 pi reset is invisible)
//             Delta^inj_n = the injector's DAC step through the adder (PHYSICS.md section 8; 0 without injector):
//                       wrap_pi(g LSB (j_n - j_{n-1})), j its DAC code, g = (1 + gain_error)(1 + adder_mismatch);
//                       its steps come from the SigmaDeltaInjector, its rate word set once per block from the
//                       injected-rate profile. e is evaluated at c_n (source = "feedback") or at c_n + j_n
//                       (source = "drive", the summed drive), plus the injector DAC's own crosstalk k_inj g j_n LSB.
//             phi_s = K_s Omega(t_n), Omega the applied rate plus the earth-rate component of [site]/[mount]
//             w_n   = white phase noise, sigma = N K_s / sqrt(tau) for an ARW N (rad/sqrt(s))
//   s_{n+1} = s_n - K d_n                                       rate register (RateIntegrator)
//   R_{n+1} = reset(R_n + s_{n+1})                              ramp register (RampAccumulator)
// Suppression ([suppression], loop/suppression.hpp) acts on R or on the DAC level e sees: phase jumps reload R every
// J steps and blank the next d (the loop reads the rate from the other slots); zero-mean-2pi evaluates e at c_n or
// c_n - 2^N; dither adds D_n to R's step and takes D_{n-1} out of d. None of it enters s. random-walk-modulation
// is the sample engine's and is rejected here.
// Output over a period of M steps (M = round(1 / (output_rate tau))): Omega_out = -(sum of s) / (M K_s), i.e. the
// net ramp travel over the period; time_s is the centre of the period. Initial state: R = s = 0, c = 0.
// With d replaced by its continuous slow-time limit this is the paper's eq. (2), tau dR/dt + phi_s + e(R) = 0.
//
// One step is the shared loop step (loop/phase_loop.hpp) with the injector's path (loop/injector_path.hpp) and the
// suppression as a policy (loop/suppression_policy.hpp). Variation (reset architecture, crosstalk on/off, drive
// buffered or affine, injector on/off, suppression method) is resolved once per block of transit times; the
// per-step loop has no virtual call, no allocation and no exception.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "foglab/config/derived.hpp"
#include "foglab/config/gyro_config.hpp"
#include "foglab/core/phase_units.hpp"
#include "foglab/core/rng.hpp"
#include "foglab/loop/injector_path.hpp"
#include "foglab/loop/output_period.hpp"
#include "foglab/loop/phase_loop.hpp"
#include "foglab/loop/suppression_policy.hpp"
#include "foglab/plant/crosstalk_code_table.hpp"
#include "foglab/stimulus/rate_source.hpp"

namespace foglab {

struct PhaseEngineOptions {
  // Add the earth-rate component of [site]/[mount] to the source. A turntable source that computes the whole
  // inertial rate itself turns this off.
  bool include_earth_rate = true;
  // The simulated rate the injector applies (rad/s, nominal: as if its gain were exact); none when null.
  RateSourcePtr injected_rate;
};

class PhaseEngine {
 public:
  PhaseEngine(const GyroConfig& config, RateSourcePtr applied_rate, PhaseEngineOptions options = {});

  // Runs one output period and returns its sample.
  OutputSample next_output();
  // Runs `steps` transit times; the output accumulators keep running (next_output() continues the period).
  void advance(std::int64_t steps);

  std::int64_t steps() const { return step_; }
  double time_s() const { return static_cast<double>(step_) * derived_.tau_s; }
  std::int64_t steps_per_output() const { return derived_.steps_per_output; }
  const DerivedQuantities& derived() const { return derived_; }

  double ramp_phase_rad() const;
  double rate_register_rad() const;
  // The ramp without its resets and suppression moves: R + 2 pi (net resets) - (jumps and dither added to R), the
  // integrated feedback phase (sum of s) since the start.
  double unwrapped_ramp_rad() const;
  std::int64_t total_resets() const { return total_resets_; }  // ramp periods (loop/ramp.hpp)
  std::int64_t total_wraps() const { return total_wraps_; }    // every 2 pi jump, chatter included
  std::int64_t net_resets() const { return net_resets_; }

 private:
  static constexpr std::int64_t kBlock = 2048;

  void run(std::int64_t steps);
  void check_dither(double max_phi_s_rad) const;
  // One block of `count` steps: the drive phi_s + w per step from BufferedDrive (drive_buffer_) or AffineDrive.
  template <bool kCrosstalk, bool kInject, class Drive, class Suppress, class Loop>
  void kernel(Loop& loop, Drive drive, std::int64_t count) noexcept;

  DerivedQuantities derived_;
  RateSourcePtr source_;
  double earth_rate_rad_per_s_ = 0.0;
  double max_phase_rad_ = 0.0;  // max_input_phase_rad of the gyro
  double noise_sigma_units_ = 0.0;
  GaussianStream noise_;

  AnyPhaseLoop loop_;
  std::shared_ptr<const CrosstalkCodeTable> crosstalk_;  // immutable, shared by copies

  RateSourcePtr injected_;
  InjectorPath injector_;
  bool drive_crosstalk_ = false;  // e at c + j

  SuppressionState suppression_;

  std::int64_t step_ = 0;
  std::int64_t total_resets_ = 0;
  std::int64_t total_wraps_ = 0;
  std::int64_t net_resets_ = 0;

  OutputPeriod period_;  // the current output period

  std::vector<double> rate_buffer_;
  std::vector<std::int64_t> drive_buffer_;
  std::vector<double> noise_buffer_;
};

}  // namespace foglab
