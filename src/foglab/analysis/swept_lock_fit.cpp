#include "foglab/analysis/swept_lock_fit.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "foglab/analysis/levenberg_marquardt.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"

namespace foglab {
namespace {

struct Range {
  double lo, hi;  // u stays in [lo, hi) (bipolar: (lo, hi))
};

Range range_of(LockArchitecture arch, double h) {
  switch (arch) {
    case LockArchitecture::kBipolar: return {-h, h};
    case LockArchitecture::kCentered: return {-0.5 * h, 0.5 * h};
    case LockArchitecture::kWrap: return {0.0, h};
  }
  return {-h, h};
}

// u after a reset at the boundary `at_hi` of the range.
double after_reset(LockArchitecture arch, double h, bool at_hi) {
  const Range r = range_of(arch, h);
  if (arch == LockArchitecture::kBipolar) return 0.0;
  return at_hi ? r.lo : r.hi - 1e-12 * h;
}

double wrap_into(LockArchitecture arch, double h, double u) {
  const Range r = range_of(arch, h);
  if (u >= r.lo && u < r.hi) return u;
  const double span = r.hi - r.lo;
  double v = std::fmod(u - r.lo, span);
  if (v < 0.0) v += span;
  return r.lo + v;
}

// Integrates one linear piece of applied rate, Omega_in(s) = al + c s for s in [0, len), returning the change of u
// without resets. Each step counts against `budget` (steps left, shared by one model evaluation); at 0 the
// integration stops and leaves budget negative.
double integrate_piece(LockArchitecture arch, double h, double T, double al, double c, double len, double& u,
                       long& budget) {
  const Range r = range_of(arch, h);
  auto exact = [&](double u0, double s, double a0) {
    return -(a0 + c * s) + c * T + (u0 + a0 - c * T) * std::exp(-s / T);
  };
  double unwrapped = 0.0;
  double done = 0.0;
  while (done < len) {
    if (--budget < 0) return unwrapped;
    const double a0 = al + c * done;
    const double speed = std::abs(a0 + u) / T;
    // Steps short enough that u moves by at most h/16 (resets are then caught one at a time).
    double step = len - done;
    if (speed > 0.0) step = std::min(step, std::max(0.0625 * h / speed, len * 1e-6));
    double next = exact(u, step, a0);
    const bool over = next >= r.hi;
    const bool under = arch == LockArchitecture::kBipolar ? next <= r.lo : next < r.lo;
    if (over || under) {
      const double boundary = over ? r.hi : r.lo;
      double lo = 0.0, hi = step;  // bisection for the crossing time
      for (int it = 0; it < 40; ++it) {
        const double mid = 0.5 * (lo + hi);
        const double v = exact(u, mid, a0);
        if ((over && v >= boundary) || (under && v <= boundary)) hi = mid;
        else lo = mid;
      }
      unwrapped += boundary - u;
      u = after_reset(arch, h, over);
      done += hi;
      continue;
    }
    unwrapped += next - u;
    u = next;
    done += step;
  }
  return unwrapped;
}

constexpr int kParams = 5;
using Vec = Eigen::Matrix<double, kParams, 1>;
using Mat = Eigen::Matrix<double, kParams, kParams>;

// The fit's coordinates: log h, log T, and t_r = lo + (hi - lo) (1/2 + atan(theta) / pi) inside its sample.
struct Coordinates {
  double lo = 0.0, hi = 1.0;
  Vec pack(const SweptLockParams& p) const {
    Vec v;
    const double f = std::clamp((p.start_time_s - lo) / (hi - lo), 1e-6, 1.0 - 1e-6);
    v << p.bias_rad_per_s, p.scale_error, std::log(p.span_rad_per_s), std::log(p.time_constant_s), std::tan(kPi * (f - 0.5));
    return v;
  }
  SweptLockParams unpack(const Vec& v) const {
    return {v(0), v(1), std::exp(v(2)), std::exp(v(3)), lo + (hi - lo) * (0.5 + std::atan(v(4)) / kPi)};
  }
  double dt_dtheta(const Vec& v) const { return (hi - lo) / (kPi * (1.0 + v(4) * v(4))); }
};

}  // namespace

std::pair<double, double> static_band(const SweptLockParams& p, LockArchitecture arch) {
  switch (arch) {
    case LockArchitecture::kBipolar: return {-p.span_rad_per_s - p.bias_rad_per_s, p.span_rad_per_s - p.bias_rad_per_s};
    case LockArchitecture::kCentered: return {-0.5 * p.span_rad_per_s - p.bias_rad_per_s, 0.5 * p.span_rad_per_s - p.bias_rad_per_s};
    case LockArchitecture::kWrap: return {-p.span_rad_per_s - p.bias_rad_per_s, -p.bias_rad_per_s};
  }
  return {0.0, 0.0};
}

namespace {

// The boundaries of sample i's period: midpoints to its neighbours (half the neighbouring interval at the ends).
double left_edge(std::span<const double> t, std::size_t i) {
  return i == 0 ? t[0] - 0.5 * (t[1] - t[0]) : 0.5 * (t[i] + t[i - 1]);
}
double right_edge(std::span<const double> t, std::size_t i) {
  const std::size_t n = t.size();
  return i + 1 == n ? t[n - 1] + 0.5 * (t[n - 1] - t[n - 2]) : 0.5 * (t[i] + t[i + 1]);
}

// Applied rate piecewise linear through the samples, extended with the end slopes: the piece [t_j, t_{j+1}] that
// holds time x (j clamped to the ends).
std::size_t piece_of(std::span<const double> t, double x) {
  const auto it = std::upper_bound(t.begin(), t.end(), x);
  const auto j = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, (it - t.begin()) - 1));
  return std::min(j, t.size() - 2);
}

// Integrates u from time x0 to x1 through the pieces of applied rate; returns the change of u without resets.
double integrate_span(LockArchitecture arch, const SweptLockParams& p, std::span<const double> t,
                      std::span<const double> a, double x0, double x1, double& u, long& budget) {
  double du = 0.0;
  double x = x0;
  while (x < x1 && budget >= 0) {
    const std::size_t j = piece_of(t, x);
    const double c = (a[j + 1] - a[j]) / (t[j + 1] - t[j]);
    const double end = (j + 2 < t.size() && t[j + 1] > x) ? std::min(x1, t[j + 1]) : x1;
    const double al = a[j] + c * (x - t[j]) + p.bias_rad_per_s;
    du += integrate_piece(arch, p.span_rad_per_s, p.time_constant_s, al, c, end - x, u, budget);
    x = end;
  }
  return du;
}

}  // namespace

SweepStart find_sweep_start(std::span<const double> y, std::size_t lock_first, double span, double sweep_sign,
                            int wanted) {
  SweepStart s;
  int resets = 0;
  for (std::size_t i = std::min(lock_first, y.size() - 1); i >= 1; --i) {
    // Sweeping up, the loop enters lock from below: u rises to its upper end and drops, so the output drops.
    if (-sweep_sign * (y[i] - y[i - 1]) > 0.5 * span && ++resets == wanted) {
      s.first_sample = i + 1;
      s.after_reset = true;
      s.at_upper = sweep_sign > 0.0;
      return s;
    }
  }
  if (resets > 0) {  // fewer than three: the earliest
    for (std::size_t i = std::min(lock_first, y.size() - 1), seen = 0; i >= 1; --i) {
      if (-sweep_sign * (y[i] - y[i - 1]) > 0.5 * span && static_cast<int>(++seen) == resets) {
        s.first_sample = i + 1;
        s.after_reset = true;
        s.at_upper = sweep_sign > 0.0;
        return s;
      }
    }
  }
  s.first_sample = lock_first;
  return s;
}

std::size_t find_sweep_end(std::span<const double> y, std::size_t lock_last, double span, double sweep_sign) {
  int resets = 0;
  for (std::size_t i = lock_last + 1; i < y.size(); ++i) {
    if (sweep_sign * (y[i] - y[i - 1]) > 0.5 * span && ++resets == 3) return i + 1;
  }
  return y.size();
}

std::optional<SteadyState> steady_state(double w, double h, double T, LockArchitecture arch) {
  const double aw = std::abs(w);
  double ratio = 0.0;  // P / T
  switch (arch) {
    case LockArchitecture::kBipolar:
      if (aw <= h) return std::nullopt;
      ratio = std::log(aw / (aw - h));
      break;
    case LockArchitecture::kCentered:
      if (aw <= 0.5 * h) return std::nullopt;
      ratio = std::log((aw + 0.5 * h) / (aw - 0.5 * h));
      break;
    case LockArchitecture::kWrap:
      if (w > 0.0) ratio = std::log((w + h) / w);
      else if (w < -h) ratio = std::log(aw / (aw - h));
      else return std::nullopt;
      break;
  }
  if (!(ratio > 0.0) || !std::isfinite(ratio)) return std::nullopt;
  return SteadyState{(w > 0.0 ? 1.0 : -1.0) * h / ratio, T * ratio};
}

std::vector<double> swept_lock_model(const SweptLockParams& p, LockArchitecture arch, std::span<const double> t,
                                     std::span<const double> a, const SweepStart& start, long max_steps) {
  FOGLAB_CHECK(t.size() == a.size() && t.size() >= 2, "model needs two samples");
  FOGLAB_CHECK(p.span_rad_per_s > 0.0 && p.time_constant_s > 0.0 && std::isfinite(p.span_rad_per_s) && std::isfinite(p.time_constant_s),
               "positive span and time constant");
  FOGLAB_CHECK(start.first_sample < t.size(), "start inside the record");
  const std::size_t n = t.size();
  const std::size_t i0 = start.first_sample;
  double x = left_edge(t, i0);
  double u = 0.0;
  long budget = max_steps;
  if (start.after_reset && i0 >= 1) {
    const double tr = std::clamp(p.start_time_s, left_edge(t, i0 - 1), x);  // the fit keeps it inside
    u = after_reset(arch, p.span_rad_per_s, start.at_upper);
    integrate_span(arch, p, t, a, tr, x, u, budget);
  } else {
    const std::size_t j = piece_of(t, x);
    const double c = (a[j + 1] - a[j]) / (t[j + 1] - t[j]);
    u = wrap_into(arch, p.span_rad_per_s, -(a[j] + c * (x - t[j]) + p.bias_rad_per_s) + c * p.time_constant_s);
  }
  std::vector<double> out(n - i0);
  for (std::size_t i = i0; i < n; ++i) {
    const double x1 = right_edge(t, i);
    const double du = integrate_span(arch, p, t, a, x, x1, u, budget);
    if (budget < 0) return {};
    out[i - i0] = -(1.0 + p.scale_error) * p.time_constant_s * du / (x1 - x);
    x = x1;
  }
  return out;
}

namespace {

// A block mean outside the fit's sample window, compared with the steady state of its mean input.
struct FarBlock {
  double applied, output, duration;
};

// Far blocks: outside the window [start.first_sample - 1, end), whole blocks only.
std::vector<FarBlock> far_blocks(std::span<const double> t, std::span<const double> a, std::span<const double> y,
                                 const SweepStart& start, std::size_t end, std::size_t block) {
  std::vector<FarBlock> far;
  auto add_blocks = [&](std::size_t from, std::size_t to) {
    for (std::size_t b = from; b + block <= to; b += block) {
      double sa = 0.0, sy = 0.0;
      for (std::size_t i = b; i < b + block; ++i) {
        sa += a[i];
        sy += y[i];
      }
      const double nb = static_cast<double>(block);
      far.push_back({sa / nb, sy / nb, right_edge(t, b + block - 1) - left_edge(t, b)});
    }
  };
  add_blocks(0, start.first_sample > 0 ? start.first_sample - 1 : 0);
  add_blocks(end, y.size());
  return far;
}

// The fit's cost and its state between stages: the window's first n samples, their unit (the window's residual
// rms, once known), the far blocks and their weight.
struct SweptLockProblem {
  std::span<const double> t, a, y;
  LockArchitecture arch;
  SweepStart start;
  std::size_t block = 1;
  std::vector<FarBlock> far;
  Coordinates coords;
  Eigen::Index n = 0;
  double sample_sigma = 1.0;
  bool use_far = false;
  std::size_t far_used = 0;
  double window_eps = 0.0;
  double far_sigma = 0.0;

  // The cost, +inf where the parameters leave the model's domain (h or T not positive and finite) or the model
  // needs more than kStepsPerSample integration steps per sample (many resets per sample: not a lock's entry).
  double residuals(const Vec& v, Eigen::VectorXd& res) {
    const SweptLockParams p = coords.unpack(v);
    const auto nf = static_cast<Eigen::Index>(use_far ? far.size() : 0);
    res.setZero(n + nf);
    const double inf = std::numeric_limits<double>::infinity();
    if (!v.allFinite() || !(p.span_rad_per_s > 0.0) || !(p.time_constant_s > 0.0) || !std::isfinite(p.span_rad_per_s) ||
        !std::isfinite(p.time_constant_s)) {
      return inf;
    }
    const std::size_t i0 = start.first_sample;
    const std::size_t m_end = std::min(t.size(), i0 + static_cast<std::size_t>(n) + 1);
    const auto m = swept_lock_model(p, arch, t.first(m_end), a.first(m_end), start,
                                    kStepsPerSample * static_cast<long>(m_end - i0) + 4096);
    if (m.empty()) return inf;
    // The model carries (1 + eps); the window is held at the eps of the stage's start (see below).
    const double window_scale = (1.0 + window_eps) / (1.0 + p.scale_error);
    for (Eigen::Index i = 0; i < n; ++i) {
      res(i) = (y[i0 + static_cast<std::size_t>(i)] - window_scale * m[static_cast<std::size_t>(i)]) / sample_sigma;
    }
    far_used = 0;
    for (Eigen::Index k = 0; k < nf; ++k) {
      const FarBlock& f = far[static_cast<std::size_t>(k)];
      const auto ss = steady_state(f.applied + p.bias_rad_per_s, p.span_rad_per_s, p.time_constant_s, arch);
      if (!ss || ss->period_s * 10.0 > f.duration) continue;
      const double sigma = far_sigma > 0.0 ? far_sigma
                                           : std::max(p.span_rad_per_s * ss->period_s / f.duration,
                                                      sample_sigma / std::sqrt(static_cast<double>(block)));
      res(n + k) = (f.output - (1.0 + p.scale_error) * ss->output_rad_per_s) / sigma;
      ++far_used;
    }
    const double cost = res.squaredNorm();
    return std::isfinite(cost) ? cost : inf;
  }

  // The far blocks' residual rms at v (the second far pass weights them by it).
  double far_rms(const Vec& v) const {
    double sum = 0.0;
    const SweptLockParams p = coords.unpack(v);
    for (const FarBlock& f : far) {
      const auto ss = steady_state(f.applied + p.bias_rad_per_s, p.span_rad_per_s, p.time_constant_s, arch);
      if (!ss || ss->period_s * 10.0 > f.duration) continue;
      const double d = f.output - (1.0 + p.scale_error) * ss->output_rad_per_s;
      sum += d * d;
    }
    return std::sqrt(sum / static_cast<double>(far_used));
  }
};

// One stage of Levenberg-Marquardt on the problem's current window (levenberg_marquardt.hpp: central differences in
// the fit's coordinates, Marquardt's diagonal scaling). Returns false when the model's domain or its step budget ends within
// a difference step (the fit fails).
// on_iteration (may be empty) is told the iterations done in the stage, 0 at its start.
bool lm_stage(SweptLockProblem& pb, const std::array<double, kParams>& steps, Vec& v, double& cost,
              Eigen::MatrixXd& jac, double& lambda, SweptLockFit& fit,
              const std::function<void(int)>& on_iteration) {
  Eigen::VectorXd res;
  cost = pb.residuals(v, res);
  jac.resize(res.size(), kParams);
  fit.converged = false;
  for (int iter = 0; iter < 60; ++iter) {
    if (on_iteration) on_iteration(iter);
    ++fit.iterations;
    auto residuals = [&](const Vec& x, Eigen::VectorXd& out) { return std::isfinite(pb.residuals(x, out)); };
    if (!lm::jacobian<kParams>(residuals, v, steps, nullptr, jac)) return false;
    jac = -jac;  // d model / d v
    // eps is measured by the far blocks only: in the window it would absorb the sawtooth's phase error after the
    // exit (the window's rows of d/d eps are dropped; the window's residuals still use the current eps).
    jac.col(1).head(pb.n).setZero();
    if (!pb.start.after_reset) jac.col(4).setZero();
    const Mat jtj = jac.transpose() * jac;
    const Vec jtr = jac.transpose() * res;
    bool accepted = false;
    for (int tries = 0; tries < 12; ++tries) {
      const Vec trial = v + lm::damped_step<kParams>(jtj, jtr, lambda);
      Eigen::VectorXd rt;
      const double ct = pb.residuals(trial, rt);
      if (std::isfinite(ct) && ct < cost) {
        const double gain = cost - ct;
        v = trial;
        res = rt;
        cost = ct;
        lambda = std::max(lambda / 3.0, 1e-9);
        accepted = true;
        if (gain < 1e-10 * cost + 1e-300) fit.converged = true;
        break;
      }
      lambda *= 4.0;
    }
    if (!accepted) {
      fit.converged = true;  // no downhill step left: a minimum
      return true;
    }
    if (fit.converged) return true;
  }
  return true;
}

// The covariance (J^T J)^-1 s^2 back in (bias, eps, h, T, t_r), and the band's edges with their sigmas. The inverse
// is taken of the correlation form D J^T J D (D = diag(J^T J)^-1/2), so that what the pseudo-inverse drops as
// singular does not depend on the units of the log.
void set_uncertainties(SweptLockFit& fit, const Eigen::MatrixXd& jac, double s2, const Vec& v, const Coordinates& coords,
                       LockArchitecture arch) {
  const Mat jtj = jac.transpose() * jac;
  Vec scale;
  for (int j = 0; j < kParams; ++j) scale(j) = jtj(j, j) > 0.0 ? 1.0 / std::sqrt(jtj(j, j)) : 1.0;
  const Mat corr = scale.asDiagonal() * jtj * scale.asDiagonal();
  const Mat cov = scale.asDiagonal() * corr.completeOrthogonalDecomposition().pseudoInverse() * scale.asDiagonal() * s2;
  // Back to (bias, eps, h, T, u0): d h = h d log h, d T = T d log T.
  Vec d;
  d << 1.0, 1.0, fit.value.span_rad_per_s, fit.value.time_constant_s, coords.dt_dtheta(v);
  const Mat c = d.asDiagonal() * cov * d.asDiagonal();
  fit.sigma = {std::sqrt(c(0, 0)), std::sqrt(c(1, 1)), std::sqrt(c(2, 2)), std::sqrt(c(3, 3)), std::sqrt(c(4, 4))};
  const auto [lo, hi] = static_band(fit.value, arch);
  fit.lower_rad_per_s = lo;
  fit.upper_rad_per_s = hi;
  // An edge at f h - bias (f = -1 .. 1 per architecture): variance f^2 var h + var bias - 2 f cov(h, bias).
  auto edge_sigma = [&](double f) { return std::sqrt(std::max(0.0, f * f * c(2, 2) + c(0, 0) - 2.0 * f * c(0, 2))); };
  const double half = arch == LockArchitecture::kBipolar ? 1.0 : 0.5;  // half width / h
  const double f_lower = arch == LockArchitecture::kCentered ? -0.5 : -1.0;
  const double f_upper = arch == LockArchitecture::kBipolar ? 1.0 : arch == LockArchitecture::kCentered ? 0.5 : 0.0;
  fit.lower_sigma_rad_per_s = edge_sigma(f_lower);
  fit.upper_sigma_rad_per_s = edge_sigma(f_upper);
  fit.half_width_rad_per_s = half * fit.value.span_rad_per_s;
  fit.half_width_sigma_rad_per_s = half * fit.sigma.span_rad_per_s;
}

// The window's sample count at the first stage of the continuation (the first eighth, at least 10 samples).
Eigen::Index first_window(Eigen::Index total) { return std::min<Eigen::Index>(total, std::max<Eigen::Index>(10, total / 8)); }

}  // namespace

int swept_lock_fit_stages(std::size_t first_sample, std::size_t end) {
  const auto total = static_cast<Eigen::Index>(end > first_sample ? end - first_sample : 0);
  int stages = 1;
  for (Eigen::Index n = first_window(total); n < total; n = std::min(total, 2 * n)) ++stages;
  return stages + 2;
}

SweptLockFit fit_swept_lock(std::span<const double> t, std::span<const double> a, std::span<const double> y,
                            LockArchitecture arch, const SweptLockParams& guess, const SweepStart& start,
                            std::size_t end, std::size_t block, const SweptLockFitObserver& observer) {
  FOGLAB_CHECK(t.size() == a.size() && a.size() == y.size(), "columns of equal length");
  FOGLAB_CHECK(start.first_sample + 10 <= end && end <= y.size(), "fit needs 10 samples");
  FOGLAB_CHECK(block >= 1, "block >= 1");
  FOGLAB_CHECK(guess.span_rad_per_s > 0.0 && guess.time_constant_s > 0.0, "positive guesses");
  SweptLockProblem pb{t, a, y, arch, start, block, far_blocks(t, a, y, start, end, block), {}};
  if (start.after_reset) {
    pb.coords.lo = left_edge(t, start.first_sample - 1);
    pb.coords.hi = left_edge(t, start.first_sample);
  }
  SweptLockParams first = guess;
  first.start_time_s = 0.5 * (pb.coords.lo + pb.coords.hi);
  const auto total = static_cast<Eigen::Index>(end - start.first_sample);
  pb.n = first_window(total);
  pb.window_eps = guess.scale_error;
  Vec v = pb.coords.pack(first);
  Eigen::VectorXd res;
  double cost = pb.residuals(v, res);
  SweptLockFit fit;
  fit.start = start;
  fit.end = end;
  if (!std::isfinite(cost)) {
    fit.failed = true;
    return fit;
  }
  const std::array<double, kParams> steps{1e-4 * guess.span_rad_per_s, 1e-6, 1e-5, 1e-5, 1e-3};
  Eigen::MatrixXd jac;
  double lambda = 1e-3;
  // Continuation: the sawtooth after the exit is a long oscillation whose phase the parameters move, so the cost
  // has many minima far from the lock. Fit the first eighth of the samples (entry and lock), then double the window.
  const int stages = swept_lock_fit_stages(start.first_sample, end);
  int stage = 0;
  std::function<void(int)> on_iteration;
  if (observer) on_iteration = [&](int iterations) { observer(stage, stages, iterations); };
  for (int far_passes = 0;;) {
    pb.window_eps = v(1);
    ++stage;
    if (!lm_stage(pb, steps, v, cost, jac, lambda, fit, on_iteration)) {
      fit.failed = true;
      return fit;
    }
    if (pb.n == total && pb.use_far) {
      // Second far pass: weight the far blocks by their own scatter instead of the partial-period bound.
      if (far_passes++ > 0 || pb.far_used < 3) break;
      pb.far_sigma = std::max(pb.far_rms(v), 1e-12 * guess.span_rad_per_s);
      continue;
    }
    if (pb.n == total) {
      // The window alone is fitted: its residual rms is the sample noise (model error included); add the far blocks.
      pb.sample_sigma = std::max(std::sqrt(cost / static_cast<double>(pb.n)) * pb.sample_sigma, 1e-12 * guess.span_rad_per_s);
      pb.use_far = true;
    }
    pb.n = std::min(total, 2 * pb.n);
  }
  fit.samples_fitted = static_cast<std::size_t>(pb.n);
  fit.far_blocks = pb.far_used;
  fit.value = pb.coords.unpack(v);
  const double dof = static_cast<double>(pb.n) + static_cast<double>(pb.far_used) - kParams;
  const double s2 = dof > 0.0 ? cost / dof : 0.0;
  pb.use_far = false;
  fit.residual_rms_rad_per_s = std::sqrt(pb.residuals(v, res) / static_cast<double>(pb.n)) * pb.sample_sigma;
  set_uncertainties(fit, jac, s2, v, pb.coords, arch);
  return fit;
}

}  // namespace foglab
