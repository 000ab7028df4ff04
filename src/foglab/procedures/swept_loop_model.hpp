// The slow-time model of the loop under a time-varying input, for fitting a recorded sweep (PHYSICS.md section 5):
//   tau dR/dt = -(K_s (Omega_in(t) + b) + s e0(R)),   R reset by 2 pi per the architecture,
//   Omega_out = -(tau / K_s) dR/dt = (Omega_in + b) + s e0(R) / K_s
// (K_s times the factor g of SweptModelParams, 1 but for a log's stand-in gyro)
// with e0 the configured crosstalk shape (linear: e0 = R, so s = k; sine: e0 = sin(R + theta), s = A; table: the
// table, s = 1 for the configured table), b a rate bias and s the crosstalk scale. It is integrated by RK4 with
// steps far below both the lock time constant tau / (s max|e0'|) and the reset period, the input interpolated
// linearly between the block centres, from a given initial ramp (R = 0 at the start of the record, as in the engine,
// or the value just after a reset when a fit window starts at one). The model predicts the block means of the
// output: -(tau / K_s) (R_unwrapped(end) - R_unwrapped(start)) / block.
//
// With white phase noise (set_diffusion) the ramp is a random process: it fluctuates about the locked point by
// sigma_R = sqrt(D tau / k) and leaves lock before the static edge, at a random time. The model then predicts the
// expected output, from the density of the ramp (ramp_density.hpp): Omega_out = Omega_in + b + s <e0(R)> / K_s, the
// density starting as a narrow peak at the initial ramp. This is the model a noisy record must be fitted with: the
// deterministic one reads the early exits as a narrower band.
#pragma once

#include <span>
#include <vector>

#include "foglab/config/gyro_config.hpp"
#include "foglab/procedures/sweep_record.hpp"

namespace foglab {

struct SweptModelParams {
  double scale = 0.0;           // s
  double bias_rad_per_s = 0.0;  // b
  // g: the model's K_s is g times the config's, and its diffusion g^2 times the one set (the block noise fixes
  // D / K_s^2). 1 for a gyro's own config; a log's stand-in (log_gyro.hpp) fits it, so that the band's span
  // s / (g K_s) and T = tau / s are fitted apart.
  double ks_factor = 1.0;
  bool operator==(const SweptModelParams&) const = default;
};

// The part of a record a prediction covers: blocks [first, last), the ramp at initial_ramp_rad at the start.
struct SweptRecordView {
  const SweepRecord& record;
  std::size_t first;
  std::size_t last;
  double initial_ramp_rad;
};

class SweptLoopModel {
 public:
  explicit SweptLoopModel(const GyroConfig& config);

  // Block means of the output over blocks [first, last) of the record, the ramp starting at R(start of block
  // `first`) = initial_ramp_rad (0 for the whole record, as in the engine).
  std::vector<double> predict(const SweepRecord& record, SweptModelParams p) const;
  std::vector<double> predict(const SweepRecord& record, SweptModelParams p, std::size_t first, std::size_t last,
                              double initial_ramp_rad) const;
  // The diffusion constant D (rad^2/s) of the ramp: D = sigma_phi^2 / (2 tau) for white phase noise of sigma_phi per
  // transit time. 0 (the default) is the deterministic model; it is also used while the locked ramp's spread
  // sqrt(D tau / s) stays below min_spread_rad, where the two agree.
  // The density's grid and time step are sized for reference_scale, and then held, so that a fit sees a cost that
  // is smooth in the parameters.
  void set_diffusion(double diffusion_rad2_per_s, double reference_scale);
  double diffusion() const { return diffusion_; }
  // Sizes the density model's time steps block by block for a fit over blocks [first, last) of the record, from a
  // prediction at the reference parameters: a drift of at most two cells per step where the density actually is.
  // A locked ramp moves slowly, so the lock needs far fewer steps than the resets. Later predictions of the same
  // blocks keep this schedule (a cost smooth in the parameters).
  void prepare_schedule(const SweepRecord& record, std::size_t first, std::size_t last, double initial_ramp_rad,
                        SweptModelParams reference);
  // sqrt(D tau / (s max|e0'|)): the locked ramp's standard deviation for diffusion D and scale s.
  double locked_spread_rad(double diffusion_rad2_per_s, double scale) const;
  // Below this spread the deterministic model is used. At 0.02 the paper's gyro at sigma_R 0.02 took the
  // deterministic fit on three seeds of six (spread estimates 0.019-0.020), which read the entry edge +0.9 to +1.4 %
  // of h inside at an sd of 0.3 %; the noise-aware fit reads them -0.18 to +0.07 % (and at sigma_R 0.012 all six
  // within 1.1 sd), the density model's cells (at most 2048) still 0.6 spreads or finer.
  static constexpr double kMinSpreadRad = 0.01;

  // The standard deviation (s) of the time of the first reset at or after block `from`, in blocks [first, last)
  // from a ramp at initial_ramp_rad, under the density model: the exit from lock comes at a random time, which no
  // fit to one record can see in its residuals. 0 without diffusion, or when the exit is not inside the blocks.
  double first_reset_time_sd_s(const SweepRecord& record, std::size_t first, std::size_t last, double initial_ramp_rad,
                               SweptModelParams p, std::size_t from) const;

  // The ramp just after a reset: +1 when the ramp rose to its top and dropped by 2 pi, -1 when it fell and rose.
  double ramp_after_reset(int direction) const;

  // e0 and its largest slope, for step sizing and the lock rule.
  double shape(double ramp_phase_rad) const;
  double shape_max_slope() const { return max_slope_; }
  // tau / (s max|e0'|): the time constant of the approach to lock.
  double lock_time_constant_s(double scale) const { return tau_s_ / std::max(std::abs(scale) * max_slope_, 1e-30); }
  // The scale s the configuration itself has (k, A or 1); 0 when it configures no phase-domain e(R) (none, circuit),
  // which the model then fits with the linear shape.
  double configured_scale() const { return configured_scale_; }
  // Input-rate lock interval [lower, upper] (rad/s) for scale s and bias b: the lock rule on s e0, shifted by -b.
  bool lock_interval(SweptModelParams p, double& lower_rad_per_s, double& upper_rad_per_s) const;

 private:
  // schedule_out: make the step schedule; survival_out: run with absorbing resets and return the probability, at
  // each block's end, that no reset has happened since the start.
  std::vector<double> predict_density(const SweptRecordView& view, SweptModelParams p,
                                      std::vector<int>* schedule_out = nullptr,
                                      std::vector<double>* survival_out = nullptr) const;
  std::vector<double> predict_deterministic(const SweptRecordView& view, SweptModelParams p) const;

  GyroConfig config_;  // with the crosstalk scale set to 1 (the shape)
  double diffusion_ = 0.0;
  double reference_scale_ = 0.0;
  std::vector<int> schedule_;  // time steps per block of [schedule_first_, schedule_first_ + size)
  std::size_t schedule_first_ = 0;
  double max_abs_shape_ = 1.0;
  double tau_s_;
  double ks_;
  double max_slope_ = 1.0;
  double configured_scale_ = 1.0;
};

}  // namespace foglab
