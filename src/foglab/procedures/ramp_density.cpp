#include "foglab/procedures/ramp_density.hpp"

#include <algorithm>
#include <cmath>

#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"

namespace foglab {
namespace {

// B(x) = x / (e^x - 1), the Bernoulli function (B(0) = 1).
double bernoulli(double x) {
  if (std::abs(x) < 1e-8) return 1.0 - 0.5 * x;
  if (x > 700.0) return 0.0;
  return x / std::expm1(x);
}

// Scharfetter-Gummel coefficients of J = a p_left - b p_right over a distance h: a = (D/h) B(-P), b = (D/h) B(P).
// D = 0 is pure upwinding.
void sg_coefficients(double v, double diffusion, double h, double& a, double& b) {
  if (diffusion <= 0.0) {
    a = std::max(v, 0.0);
    b = std::max(-v, 0.0);
    return;
  }
  const double pe = v * h / diffusion;
  b = diffusion / h * bernoulli(pe);
  a = b + v;  // B(-x) = B(x) + x
}

// Solves the tridiagonal system a_i x_{i-1} + b_i x_i + c_i x_{i+1} = r_i (a_0 = c_{n-1} = 0), overwriting c and r.
void thomas(const std::vector<double>& a, const std::vector<double>& b, std::vector<double>& c, std::vector<double>& r,
            std::vector<double>& x) {
  const std::size_t n = b.size();
  double beta = b[0];
  c[0] /= beta;
  r[0] /= beta;
  for (std::size_t i = 1; i < n; ++i) {
    beta = b[i] - a[i] * c[i - 1];
    if (i + 1 < n) c[i] /= beta;
    r[i] = (r[i] - a[i] * r[i - 1]) / beta;
  }
  x[n - 1] = r[n - 1];
  for (std::size_t i = n - 1; i-- > 0;) x[i] = r[i] - c[i] * x[i + 1];
}

}  // namespace

RampDensity::RampDensity(RampReset architecture, const std::function<double(double)>& e, int cells, bool absorbing)
    : arch_(architecture), periodic_(architecture != RampReset::kBipolar && !absorbing), absorbing_(absorbing) {
  if (cells < 16) throw InternalError("RampDensity: at least 16 cells");
  if (!periodic_ && cells % 2 != 0) ++cells;  // R = 0 on a face: the reinjection goes to the two cells beside it
  double span = kTwoPi;
  switch (arch_) {
    case RampReset::kWrap: lower_ = 0.0; break;
    case RampReset::kCentered: lower_ = -kPi; break;
    case RampReset::kBipolar:
      lower_ = -kTwoPi;
      span = 2.0 * kTwoPi;
      break;
  }
  const auto n = static_cast<std::size_t>(cells);
  dx_ = span / static_cast<double>(n);
  p_.assign(n, 0.0);
  e_face_.resize(n + 1);
  e_centre_.resize(n);
  // Faces just inside the domain at its ends, where a periodic shape may jump (the linear shape at the wrap).
  const double inside = 1e-9 * dx_;
  for (std::size_t i = 0; i <= n; ++i) {
    double r = lower_ + static_cast<double>(i) * dx_;
    if (i == 0) r += inside;
    if (i == n) r -= inside;
    e_face_[i] = e(r);
  }
  for (std::size_t i = 0; i < n; ++i) e_centre_[i] = e(lower_ + (static_cast<double>(i) + 0.5) * dx_);
  sub_.resize(n);
  diag_.resize(n);
  sup_.resize(n);
  work_a_.resize(n);
  work_b_.resize(n);
  work_c_.resize(n);
  work_r_.resize(n);
  work_x_.resize(n);
  work_z_.resize(n);
}

void RampDensity::set_gaussian(double mean, double sigma) {
  sigma = std::max(sigma, dx_);
  const double span = dx_ * static_cast<double>(p_.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const double r = lower_ + (static_cast<double>(i) + 0.5) * dx_;
    double d = r - mean;
    if (periodic_) d -= span * std::round(d / span);
    p_[i] = std::exp(-0.5 * d * d / (sigma * sigma));
    sum += p_[i] * dx_;
  }
  for (double& v : p_) v /= sum;
}

void RampDensity::assemble(double phi, double tau, double diffusion) {
  const std::size_t n = p_.size();
  std::fill(sub_.begin(), sub_.end(), 0.0);
  std::fill(diag_.begin(), diag_.end(), 0.0);
  std::fill(sup_.begin(), sup_.end(), 0.0);
  corner_low_ = corner_high_ = 0.0;
  const double inv_dx = 1.0 / dx_;
  // Interior faces: face i lies between cells i-1 and i.
  for (std::size_t i = 1; i < n; ++i) {
    double a = 0.0;
    double b = 0.0;
    sg_coefficients(-(phi + e_face_[i]) / tau, diffusion, dx_, a, b);
    diag_[i - 1] -= a * inv_dx;
    sup_[i - 1] += b * inv_dx;
    sub_[i] += a * inv_dx;
    diag_[i] -= b * inv_dx;
  }
  if (periodic_) {
    // The wrap face, between cell n-1 (left) and cell 0 (right). The shape may jump there: take the drift of the side
    // the flow comes from; where the two sides flow apart, no flow but diffusion crosses.
    const double v_left = -(phi + e_face_[n]) / tau;
    const double v_right = -(phi + e_face_[0]) / tau;
    double v = 0.0;
    if (v_left > 0.0 && v_right > 0.0) v = v_left;
    else if (v_left < 0.0 && v_right < 0.0) v = v_right;
    double a = 0.0;
    double b = 0.0;
    sg_coefficients(v, diffusion, dx_, a, b);
    diag_[n - 1] -= a * inv_dx;
    corner_high_ += b * inv_dx;  // cell n-1's row, coefficient of p_0
    corner_low_ += a * inv_dx;   // cell 0's row, coefficient of p_{n-1}
    diag_[0] -= b * inv_dx;
  } else {
    // Absorbing ends half a cell from the end cells' centres.
    double a = 0.0;
    double b = 0.0;
    sg_coefficients(-(phi + e_face_[0]) / tau, diffusion, 0.5 * dx_, a, b);
    diag_[0] -= b * inv_dx;  // J = a 0 - b p_0: an outflow b p_0
    sg_coefficients(-(phi + e_face_[n]) / tau, diffusion, 0.5 * dx_, a, b);
    diag_[n - 1] -= a * inv_dx;
  }
}

void RampDensity::step(double phi, double dt, double tau, double diffusion, bool backward_euler) {
  const std::size_t n = p_.size();
  assemble(phi, tau, diffusion);
  const double theta = backward_euler ? 1.0 : 0.5;
  const double explicit_part = (1.0 - theta) * dt;
  // Right-hand side (I + (1 - theta) dt L) p, and the implicit matrix I - theta dt L.
  for (std::size_t i = 0; i < n; ++i) {
    double lp = diag_[i] * p_[i];
    if (i > 0) lp += sub_[i] * p_[i - 1];
    if (i + 1 < n) lp += sup_[i] * p_[i + 1];
    work_r_[i] = p_[i] + explicit_part * lp;
    work_a_[i] = -theta * dt * sub_[i];
    work_b_[i] = 1.0 - theta * dt * diag_[i];
    work_c_[i] = -theta * dt * sup_[i];
  }
  work_a_[0] = 0.0;
  work_c_[n - 1] = 0.0;
  if (periodic_) {
    work_r_[0] += explicit_part * corner_low_ * p_[n - 1];
    work_r_[n - 1] += explicit_part * corner_high_ * p_[0];
    // Cyclic system by Sherman-Morrison: A = T + u v^T with the corners -theta dt corner_low_ (row 0, column n-1)
    // and -theta dt corner_high_ (row n-1, column 0).
    const double alpha = -theta * dt * corner_high_;  // A[n-1][0]
    const double beta = -theta * dt * corner_low_;    // A[0][n-1]
    const double gamma = -work_b_[0];
    work_b_[0] -= gamma;
    work_b_[n - 1] -= alpha * beta / gamma;
    // T y = r and T z = u, u = (gamma, 0, ..., 0, alpha); thomas() consumes c and the right-hand side.
    work_u_.assign(n, 0.0);
    work_u_[0] = gamma;
    work_u_[n - 1] = alpha;
    work_c2_ = work_c_;
    thomas(work_a_, work_b_, work_c_, work_r_, work_x_);
    thomas(work_a_, work_b_, work_c2_, work_u_, work_z_);
    const std::vector<double>& y = work_x_;
    const std::vector<double>& z = work_z_;
    const double fact = (y[0] + beta * y[n - 1] / gamma) / (1.0 + z[0] + beta * z[n - 1] / gamma);
    for (std::size_t i = 0; i < n; ++i) p_[i] = y[i] - fact * z[i];
  } else {
    double mass_before = 0.0;
    for (double v : p_) mass_before += v;
    thomas(work_a_, work_b_, work_c_, work_r_, work_x_);
    p_.swap(work_x_);
    // The resets: what left through the ends re-enters at R = 0.
    double mass_after = 0.0;
    for (double v : p_) mass_after += v;
    const double lost = absorbing_ ? 0.0 : mass_before - mass_after;
    p_[n / 2 - 1] += 0.5 * lost;
    p_[n / 2] += 0.5 * lost;
  }
}

double RampDensity::max_speed_rad_per_s(double phi, double tau, double mass_fraction) const {
  const double peak = *std::max_element(p_.begin(), p_.end());
  double v = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (p_[i] >= mass_fraction * peak) v = std::max(v, std::abs(phi + e_centre_[i]) / tau);
  }
  return v;
}

double RampDensity::mass() const {
  double sum = 0.0;
  for (double v : p_) sum += v;
  return sum * dx_;
}

double RampDensity::mean_error_rad() const {
  double sum = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i) sum += p_[i] * e_centre_[i];
  return sum * dx_;
}

}  // namespace foglab
