// The sample engine: the digital closed-loop FOG one ADC sample at a time (PHYSICS.md section 7), so that the
// crosstalk's e(R) emerges from the detection board instead of being given. The chain, in the fixed order of
// SampleEngine::kernel(); slot n is one transit time tau = M ADC samples (two segments of M/2 for four-state):
//
//   per slot   ModulationSlot m_n = modulation.step()                       square | four-state | random-walk
//              DAC code c = ramp.code() + m_n.code  (dac_wrap = "total": wrapped into the architecture's range)
//              J_n = 2 pi wraps of the DAC step (DacStep: the ideal DAC's wrap into +-pi), for the gain loop
//   per sample v_fb    = FeedbackDac.step()                                  N bits, settling, glitch, trim
//              v_drive = DriveAdder.step(v_fb, v_injected)                   the adder; v_injected = 0 (no injector)
//              u       = Interferometer.step(pi / Vpi v_drive, phi_s)       U0 (1 + cos(phi_s + phi_PM - phi_PM,-tau))
//              u       = FrontEnd.step(u)                                    AC coupling, anti-alias low-pass
//              u      += CircuitCrosstalk.step(v_fb or v_drive)              gamma (h*V) + beta (h*V^2)
//              u      += noise (sigma_u per sample, plant/detector_noise.hpp)
//              code    = Adc.step(u);  S += code for the samples after the first N_skip of the segment
//   end of slot d_n = demodulator(S) (+ the phase-domain e(c) for model linear / sine / table), register units
//              w = J_n + J_{n-1}: d_n holds a slot with a 2 pi jump. Such a d_n feeds the gain loop (square,
//              random-walk) and the first loop holds for it; four-state feeds the gain loop its continuous gain
//              signal every slot
//              step_{n+1} = FirstLoop.step(w ? 0 : d_n) (RateIntegrator, optional PI);  R_{n+1} = reset(R_n + step)
//
// The ramp and rate registers are the phase engine's kernels (RampAccumulator, RateIntegrator, DacStep); the output
// is defined as there: Omega_out = -(sum of steps) / (M K_s) over an output period. The feedback phase the fibre sees
// is the step times the DAC's true gain, so with the reset slots held out of the first loop a DAC 2 pi error eps reads
// as a scale-factor error -eps until the gain loop trims it. Initial state: R = s = 0, two warm-up slots (loops held)
// that fill the delay line with the modulation; filters start at the bias point.
// Variation (ramp architecture, modulation) is resolved once per block of slots; no allocation per step.
#pragma once

#include <cstdint>
#include <memory>
#include <variant>
#include <vector>

#include "foglab/config/derived.hpp"
#include "foglab/config/gyro_config.hpp"
#include "foglab/core/rng.hpp"
#include "foglab/loop/dac_step.hpp"
#include "foglab/loop/demodulator.hpp"
#include "foglab/loop/first_loop.hpp"
#include "foglab/loop/gain_loop.hpp"
#include "foglab/loop/injector_path.hpp"
#include "foglab/loop/modulation.hpp"
#include "foglab/loop/output_period.hpp"
#include "foglab/loop/phase_engine.hpp"
#include "foglab/loop/ramp.hpp"
#include "foglab/plant/adc.hpp"
#include "foglab/plant/circuit_crosstalk.hpp"
#include "foglab/plant/crosstalk_code_table.hpp"
#include "foglab/plant/drive_adder.hpp"
#include "foglab/plant/feedback_dac.hpp"
#include "foglab/plant/front_end.hpp"
#include "foglab/plant/interferometer.hpp"
#include "foglab/stimulus/rate_source.hpp"

namespace foglab {

struct SampleEngineOptions {
  // As PhaseEngineOptions: add the earth-rate component of [site]/[mount] to the source.
  bool include_earth_rate = true;
  // As PhaseEngineOptions: the simulated rate the injector applies (rad/s, nominal); none when null. Its DAC code j
  // drives the adder with V_injected = v V_code g_inj (v = j, or j - 2^(N-1) for an offset-binary injector DAC), g_inj = (1 + injector.gain_error)(1 + adder_mismatch), where
  // V_code is the gyro DAC's trimmed volts per code when [injector] track_vpi (its full scale follows the gain loop),
  // else the untrimmed V_lsb (1 + sample.dac_gain_error) of a DAC built like the gyro's.
  RateSourcePtr injected_rate;
};

// Open-loop means over a frozen ramp (characterize).
struct OpenLoopResult {
  double error_rad = 0.0;        // mean demodulated error d: e(R) at zero rate
  double gain_signal_rad = 0.0;  // mean four-state gain signal G (-pi eps); 0 for the other schemes
};

class SampleEngine {
 public:
  using Ramp = AnyRampAccumulator;
  using Modulator = std::variant<SquareModulation, FourStateModulation, RandomWalkModulation>;

  SampleEngine(const GyroConfig& config, RateSourcePtr applied_rate, SampleEngineOptions options = {});

  OutputSample next_output();
  void advance(std::int64_t steps);

  std::int64_t steps() const { return step_; }
  std::int64_t samples() const { return step_ * samples_per_tau_; }
  double time_s() const { return static_cast<double>(step_) * derived_.tau_s; }
  std::int64_t steps_per_output() const { return derived_.steps_per_output; }
  const DerivedQuantities& derived() const { return derived_; }

  double ramp_phase_rad() const;
  double rate_register_rad() const { return units_to_phase(first_loop_.integrator.rate); }
  double unwrapped_ramp_rad() const;
  std::int64_t total_resets() const { return total_resets_; }  // ramp periods (loop/ramp.hpp)
  std::int64_t total_wraps() const { return total_wraps_; }    // every 2 pi jump, chatter included
  std::int64_t net_resets() const { return net_resets_; }
  double dac_gain_trim() const { return dac_.trim; }  // the gain loop's correction (1 + trim)
  std::int64_t adc_clipped() const { return adc_.clipped; }
  double noise_sigma_v() const { return noise_sigma_v_; }
  double demodulator_duty() const { return duty_; }

  // Open loop: the ramp frozen at `ramp_phase_rad` (DAC-quantised), first and gain loops held; runs `settle_taus`
  // slots, then returns the mean demodulated signals over `taus` slots. The loop state is left as it was.
  OpenLoopResult open_loop(double ramp_phase_rad, std::int64_t settle_taus, std::int64_t taus);

 private:
  void run(std::int64_t steps, bool open);
  template <class R, class M>
  void kernel(R& ramp, M& modulation, std::int64_t count, bool open);
  std::int64_t segment(int length, double sagnac_rad, const double* noise);

  DerivedQuantities derived_;
  RateSourcePtr source_;
  double earth_rate_rad_per_s_ = 0.0;
  int samples_per_tau_ = 16;
  int skip_ = 3;
  bool total_wrap_ = false;
  bool gain_loop_on_ = false;
  bool crosstalk_from_drive_ = false;
  double rad_per_v_ = 0.0;
  double duty_ = 1.0;
  double noise_sigma_v_ = 0.0;
  GaussianStream noise_;

  Ramp ramp_;
  Modulator modulation_;
  FeedbackDac dac_;
  DriveAdder adder_;
  Interferometer interferometer_;
  FrontEnd front_end_;
  CircuitCrosstalk crosstalk_;
  Adc adc_;
  PairDemodulator pair_demodulator_;
  FourStateDemodulator four_state_demodulator_;
  GainLoop gain_loop_;
  FirstLoop first_loop_;
  DacStep dac_step_;
  std::shared_ptr<const CrosstalkCodeTable> phase_crosstalk_;  // immutable, shared by copies
  int previous_wraps_ = 0;             // J_{n-1}
  int previous_modulation_wraps_ = 0;  // the part of J_{n-1} from the modulation's own wraps
  std::int64_t previous_total_wraps_ = 0;
  double injected_v_ = 0.0;  // V_injected at the adder: 0 without an injector
  RateSourcePtr injected_;
  InjectorPath injector_;  // its steps and DAC code j (the adder takes j in volts)
  double injector_gain_ = 1.0;       // g_inj
  double injector_untracked_v_ = 0.0;  // V_lsb (1 + dac_gain_error) g_inj, when it does not track Vpi
  bool injector_tracks_vpi_ = true;

  std::int64_t step_ = 0;
  std::int64_t total_resets_ = 0;
  std::int64_t total_wraps_ = 0;
  std::int64_t net_resets_ = 0;

  OutputPeriod period_;  // the current output period

  int128 open_sum_error_ = 0;
  int128 open_sum_gain_ = 0;

  std::int64_t block_taus_ = 256;
  std::vector<double> rate_buffer_;
  std::vector<double> noise_buffer_;
};

}  // namespace foglab
