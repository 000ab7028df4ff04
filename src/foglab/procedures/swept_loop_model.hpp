// The slow-time model of the loop under a time-varying input, for fitting a recorded sweep (PHYSICS.md section 5):
//   tau dR/dt = -(K_s (Omega_in(t) + b) + s e0(R)),   R reset by 2 pi per the architecture,
//   Omega_out = -(tau / K_s) dR/dt = (Omega_in + b) + s e0(R) / K_s
// with e0 the configured crosstalk shape (linear: e0 = R, so s = k; sine: e0 = sin(R + theta), s = A; table: the
// table, s = 1 for the configured table), b a rate bias and s the crosstalk scale. It is integrated by RK4 with
// steps far below both the lock time constant tau / (s max|e0'|) and the reset period, the input interpolated
// linearly between the block centres, from a given initial ramp (R = 0 at the start of the record, as in the engine,
// or the value just after a reset when a fit window starts at one). The model predicts the block means of the
// output: -(tau / K_s) (R_unwrapped(end) - R_unwrapped(start)) / block.
#pragma once

#include <span>
#include <vector>

#include "foglab/config/gyro_config.hpp"
#include "foglab/procedures/sweep_record.hpp"

namespace foglab {

struct SweptModelParams {
  double scale = 0.0;           // s
  double bias_rad_per_s = 0.0;  // b
};

class SweptLoopModel {
 public:
  explicit SweptLoopModel(const GyroConfig& config);

  // Block means of the output over blocks [first, last) of the record, the ramp starting at R(start of block
  // `first`) = initial_ramp_rad (0 for the whole record, as in the engine).
  std::vector<double> predict(const SweepRecord& record, SweptModelParams p) const;
  std::vector<double> predict(const SweepRecord& record, SweptModelParams p, std::size_t first, std::size_t last,
                              double initial_ramp_rad) const;
  // The ramp just after a reset: +1 when the ramp rose to its top and dropped by 2 pi, -1 when it fell and rose.
  double ramp_after_reset(int direction) const;

  // e0 and its largest slope, for step sizing and the lock rule.
  double shape(double ramp_phase_rad) const;
  double shape_max_slope() const { return max_slope_; }
  // The scale s the configuration itself has (k, A or 1); 0 when it configures no phase-domain e(R) (none, circuit),
  // which the model then fits with the linear shape.
  double configured_scale() const { return configured_scale_; }
  // Input-rate lock interval [lower, upper] (rad/s) for scale s and bias b: the lock rule on s e0, shifted by -b.
  bool lock_interval(SweptModelParams p, double& lower_rad_per_s, double& upper_rad_per_s) const;

 private:
  GyroConfig config_;  // with the crosstalk scale set to 1 (the shape)
  double tau_s_;
  double ks_;
  double max_slope_ = 1.0;
  double configured_scale_ = 1.0;
};

}  // namespace foglab
