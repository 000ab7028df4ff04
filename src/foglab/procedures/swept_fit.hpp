// Least-squares fit of the swept-loop model (swept_loop_model.hpp) to a recorded sweep: the crosstalk scale s and
// the rate bias b minimising sum_i (y_i - model_i)^2 over the block means y_i of a window.
//
// The window runs from the last reset before the locked interval to the second reset after it, and the model's ramp
// starts there near its value just after a reset: that initial ramp is a third, nuisance parameter of the fit (the
// reset happened somewhere in the block before). Outside such a window the block means follow the reset sawtooth,
// whose phase (and number of resets) the model would have to reproduce from the start of the record: that makes the
// cost rugged, with a local minimum at every change of the reset count. Inside it the model holds no reset until
// the exit, and the cost is smooth. The window carries the information: the decay into lock, the plateau
// tau/k dOmega/dt, and the exit reset at the static edge plus the plateau.
// The loss is Huber's (quadratic within 2.5 sigma of the block noise, linear beyond): with noise the exit from lock
// comes early and at a random time (the locked ramp fluctuates by sigma_phi / sqrt(2 k)), and the few blocks around
// it must not outweigh the plateau and the decay into lock. Levenberg-Marquardt (IRLS weights) with central
// differences, stopping when a step is a hundredth of each standard error. The covariance is the M-estimator's
// sandwich with a Newey-West long-run score covariance (see the .cpp): the residuals are correlated over the lock
// time constant, and with noise the exit from lock comes at a random time.
#pragma once

#include <functional>

#include "foglab/procedures/swept_loop_model.hpp"

namespace foglab {

struct FitWindow {
  std::size_t first = 0;
  std::size_t last = 0;  // exclusive
  double initial_ramp_rad = 0.0;
  double initial_ramp_span_rad = 0.0;  // the fit keeps the initial ramp within this of its start value
};

struct SweptFit {
  SweptModelParams params;
  double scale_sd = 0.0;
  double bias_sd_rad_per_s = 0.0;
  double span_rel_sd = 0.0;  // with the K_s factor fitted: the relative sd of the span s / g (the band's width)
  // Their covariance: an edge e0(s) - b moves with both. With the K_s factor fitted, that of the span s / g times g
  // (the scale at the fitted g that moves the edges as the span does) with b.
  double scale_bias_cov_rad_per_s = 0.0;
  double residual_rms_rad_per_s = 0.0;  // of the block means in the window
  double loss = 0.0;  // Huber's loss at the end, what the fit minimised (to compare fits from several starts)
  FitWindow window;  // with the fitted initial ramp
  int iterations = 0;
  bool converged = false;
  // The covariance was singular (a parameter the window does not determine) or the sds not finite: no estimate.
  bool degenerate = false;
};

// noise_rad_per_s: the block-mean noise, which sets Huber's threshold (2.5 of it). on_iteration (may be empty) is
// called with the iterations done, 0 before the first (a progress line's; the fit does not depend on it).
// fit_ks_factor: also fit the K_s factor g (SweptModelParams::ks_factor; a log's stand-in gyro, whose tau and K_s
// are not known), from initial.ks_factor; else it is held.
SweptFit fit_swept_model(const SweptLoopModel& model, const SweepRecord& record, SweptModelParams initial,
                         FitWindow window, double noise_rad_per_s, int max_iterations = 100,
                         const std::function<void(int iterations)>& on_iteration = {}, bool fit_ks_factor = false);

}  // namespace foglab
