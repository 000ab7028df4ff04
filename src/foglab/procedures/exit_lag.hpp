// The exit's lag behind the static edge of a k = -m < 0 lock under a sweep S (loop/lock_theory.hpp; PHYSICS.md
// section 5). Locked, the ramp chatters at the wrap (no plateau: the output is 0); past the edge by
// delta = K_s S t it leaves the wrap, x its distance from it, as
//   tau dx/dt = delta + m x,  x(0) = 0:  x = (K_s S tau / m^2) (e^u - 1 - u),  u = t / T,  T = tau / m,
// and resets at x = 2 pi: e^u - 1 - u = Q, Q = 2 pi m / (K_s S T) = span / (|S| T) (the span 2 pi m / K_s is twice
// the half width on a wrap or a centered ramp). The lag is |S| T u, u solving that (u = ln(1 + u + Q) is a
// contraction from u = ln(1 + Q)); for k > 0 the lag is the plateau |S| T itself.
#pragma once

namespace foglab {

// lag_scale = |S| T (rad/s), span = 2 pi m / K_s (rad/s); 0 when either is not positive.
double negative_k_exit_lag(double lag_scale_rad_per_s, double span_rad_per_s);

}  // namespace foglab
