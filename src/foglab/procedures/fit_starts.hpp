// Where the swept-model fit starts (swept_fit.hpp). The cost over (s, b) is smooth within a cell but has a local
// minimum for each block the exit may fall in: the exit's reset moves the block means abruptly as it crosses a block
// boundary, and a fit started a block's worth of bias away stops in the wrong cell (a 13-bit wrap gyro's fit stopped
// with its exit one block early, k -0.6 % at 5 sd; a tabulated crosstalk's at +13 % of h). So the fit runs from
// several starts, and the one that ends with the least loss is kept.
#pragma once

#include <vector>

#include "foglab/procedures/swept_fit.hpp"
#include "foglab/procedures/zero_output.hpp"

namespace foglab {

struct FitStart {
  SweptModelParams params;
  double initial_ramp_rad = 0.0;  // within the window's span of its post-reset value
  bool operator==(const FitStart&) const = default;
};

// The starts, each a grid's best (by the sum of squared residuals over the window), the first with the post-reset
// ramp:
//  - the scale from the plateau's k where the model is linear (k_plateau, tau/k dOmega/dt), else the configured one
//    scaled by the zero-output width (k > 0; a k < 0 configuration's as it is: that reading's entry comes up to a
//    cycle late, the lock starting at the first wrap past the edge), and 0.8x to 1.25x of that for a non-linear
//    shape; a k < 0 stand-in (fit_ks_factor: span s / g, T = tau / s) its span 0.92x to 1.08x (through g) and T
//    0.98x to 1.02x, its T from the reset periods and its span from the raw width; the centre from the exit, the
//    first reset after the locked core, which comes when the input has passed the static edge by the exit's lag,
//    the plateau for k > 0, exit_lag.hpp's for k < 0 (edge = Omega_exit - lag, centre = edge -+ the half width the
//    scale gives; the entry is no guide: the last sawtooth cycle before lock ends anywhere near the edge); around
//    it a grid of biases in steps of 2 % of h (a wrong count of resets in the window is a local minimum) and of
//    initial ramps (the ramp has travelled up to a block from its post-reset value, the way the output before the
//    window shows);
//  - for the best two scales, that grid refined: biases in steps of a block's sweep |S| T_b over one coarse step,
//    then of an eighth of it over a block, each with the initial ramp a quarter of its travel either way.
// Empty when the reading found no band or the model has no lock at the start's scale.
std::vector<FitStart> fit_starts(const SweptLoopModel& model, const SweepRecord& record,
                                 const ZeroOutputReading& raw, double k_plateau, const FitWindow& window,
                                 bool fit_ks_factor = false);

// fit_swept_model from each start (the window's initial ramp the start's), the fit with the least loss among the
// non-degenerate ones (when all are degenerate, among them). on_iteration counts the iterations of all the fits in turn.
SweptFit fit_from_starts(const SweptLoopModel& model, const SweepRecord& record, const std::vector<FitStart>& starts,
                         const FitWindow& window, double noise_rad_per_s, int max_iterations,
                         const std::function<void(int iterations)>& on_iteration, bool fit_ks_factor);

}  // namespace foglab
