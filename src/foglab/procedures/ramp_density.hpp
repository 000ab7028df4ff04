// The probability density p(R, t) of the ramp phase of a noisy loop in slow time (PHYSICS.md sections 3, 5 and 6):
// the Fokker-Planck equation of  dR = v(R, t) dt + sqrt(2 D) dW,
//   dp/dt = -d/dR (v p - D dp/dR),   v = -(phi(t) + e(R)) / tau,   D = sigma_phi^2 / (2 tau),
// with sigma_phi the white phase noise per transit time. (The loop's integrator passes the noise on with unit DC gain
// whatever its per-tau gain K, so D does not depend on K.) The resets are the boundary conditions of the
// architecture:
//  - wrap [0, 2 pi) and centered [-pi, pi): R lives on a circle, p is periodic;
//  - bipolar (-2 pi, 2 pi): p = 0 at +-2 pi (a reset happens on reaching them) and the flux out of both ends comes back
//    in at R = 0, where the reset puts the ramp.
// The expected output then follows from the expected error: Omega_out = (phi + <e(R)>) / K_s.
//
// Discretisation: finite volumes of width dx, Scharfetter-Gummel fluxes
//   J_{i+1/2} = (D / dx) [B(-P) p_i - B(P) p_{i+1}],   P = v_{i+1/2} dx / D,   B(x) = x / (e^x - 1),
// exact for a constant drift over a cell in steady state, upwind where drift dominates and central where diffusion
// does. Time: Crank-Nicolson after two backward-Euler steps (which damp the start's sharp density). Mass is
// conserved to rounding: the bipolar reinjection puts back exactly what the two ends lost in the step.
#pragma once

#include <functional>
#include <vector>

#include "foglab/config/gyro_config.hpp"

namespace foglab {

class RampDensity {
 public:
  // e0: the crosstalk shape e(R) (rad) evaluated at the grid's cell faces and centres; cells: the grid size.
  // absorbing: a reset removes the density instead of putting it back (periodic domains are cut at the wrap), so
  // that the mass left is the probability that no reset has happened yet.
  RampDensity(RampReset architecture, const std::function<double(double)>& e, int cells, bool absorbing = false);

  double lower_rad() const { return lower_; }
  double cell_width_rad() const { return dx_; }
  int cells() const { return static_cast<int>(p_.size()); }

  // A normalised Gaussian of width sigma at R = mean (wrapped onto the domain; sigma at least one cell).
  void set_gaussian(double mean_rad, double sigma_rad);
  // Advances dt with the phase phi (rad per tau, constant over the step), loop time tau and diffusion D (rad^2/s).
  // backward_euler: a fully implicit step instead of Crank-Nicolson.
  void step(double phi_rad, double dt_s, double tau_s, double diffusion_rad2_per_s, bool backward_euler);
  // The largest drift speed |v| (rad/s) over the cells holding density above mass_fraction of the peak: what limits
  // the time step while the density sits in one place (locked) rather than sweeping round (resetting).
  double max_speed_rad_per_s(double phi_rad, double tau_s, double mass_fraction) const;
  // <e(R)> under the current density.
  double mean_error_rad() const;
  // The total probability (1 but for the absorbed part).
  double mass() const;
  const std::vector<double>& density() const { return p_; }

 private:
  // Fills the tridiagonal operator dp/dt = L p for drift from phi: sub_, diag_, sup_ (cyclic: the corners too).
  void assemble(double phi_rad, double tau_s, double diffusion);

  RampReset arch_;
  bool periodic_;
  bool absorbing_;
  double lower_ = 0.0;
  double dx_ = 0.0;
  std::vector<double> p_;
  std::vector<double> e_face_;    // e at face i, the left face of cell i; face n is the domain's right end
  std::vector<double> e_centre_;  // e at each cell centre
  // operator
  std::vector<double> sub_, diag_, sup_;
  double corner_low_ = 0.0;   // periodic: coefficient of p_{n-1} in cell 0's row
  double corner_high_ = 0.0;  // periodic: coefficient of p_0 in cell n-1's row
  std::vector<double> work_a_, work_b_, work_c_, work_c2_, work_r_, work_u_, work_x_, work_z_;
};

}  // namespace foglab
