#include "foglab/procedures/swept_fit.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Dense>

#include "foglab/analysis/levenberg_marquardt.hpp"
#include "foglab/analysis/long_run_covariance.hpp"

namespace foglab {

namespace {

// Huber's loss with threshold c: r^2 / 2 inside, c |r| - c^2 / 2 outside; its IRLS weight min(1, c / |r|).
double huber_cost(const Eigen::VectorXd& r, double c) {
  double sum = 0.0;
  for (Eigen::Index i = 0; i < r.size(); ++i) {
    const double a = std::abs(r[i]);
    sum += a <= c ? 0.5 * a * a : c * a - 0.5 * c * c;
  }
  return sum;
}

Eigen::VectorXd huber_weights(const Eigen::VectorXd& r, double c) {
  Eigen::VectorXd w(r.size());
  for (Eigen::Index i = 0; i < r.size(); ++i) w[i] = std::abs(r[i]) <= c ? 1.0 : c / std::abs(r[i]);
  return w;
}

// The inverse of a symmetric positive semi-definite A through its scaled form C = D A D, D = diag(A)^(-1/2) (unit
// diagonal, so the test is independent of the parameters' units): false when a diagonal is not positive or C is
// singular to 1e-12 in its determinant (a parameter that the data do not determine).
template <int N>
bool scaled_inverse(const Eigen::Matrix<double, N, N>& a, Eigen::Matrix<double, N, N>& inverse) {
  const Eigen::Matrix<double, N, 1> diag = a.diagonal();
  if (!a.allFinite() || !(diag.minCoeff() > 0.0)) return false;
  const Eigen::Matrix<double, N, 1> d = diag.cwiseSqrt().cwiseInverse();
  const Eigen::Matrix<double, N, N> c = d.asDiagonal() * a * d.asDiagonal();
  Eigen::Matrix<double, N, N> c_inv;
  bool ok = false;
  c.computeInverseWithCheck(c_inv, ok, 1e-12);
  if (ok) inverse = d.asDiagonal() * c_inv * d.asDiagonal();
  return ok;
}

// The fit's covariance at its end x (Jacobian j, residuals res): the scale's and bias's sds, their covariance, the
// span's relative sd (N = 4) and whether the covariance is degenerate.
template <int N>
void fill_covariance(const SweptLoopModel& model, const SweepRecord& rec, const FitWindow& w,
                     const Eigen::Matrix<double, N, 1>& x, const Eigen::VectorXd& res, const Eigen::MatrixXd& j,
                     double c_huber, SweptFit& fit) {
  using Mat = Eigen::Matrix<double, N, N>;
  constexpr int kRamp = N - 1;
  const Eigen::Index n = res.size();
  // The M-estimator's sandwich covariance A^-1 B A^-1: A = sum psi'(r_i) J_i J_i^T (psi' = 1 within Huber's threshold,
  // 0 beyond), B the long-run covariance of the scores g_i = psi(r_i) J_i with Bartlett weights 1 - l / (L + 1) up
  // to lag L (Newey-West). The residuals are not independent: the ramp's noise is correlated over the lock time
  // constant tau / (s max|e0'|), and with noise the exit from lock comes at a random time, which moves a whole run
  // of blocks. L spans twice that time constant (at least 5 blocks, at most half the window).
  Mat a = Mat::Zero();
  Eigen::Matrix<double, Eigen::Dynamic, N> g(n, N);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double r = res[i];
    const bool inside = std::abs(r) <= c_huber;
    if (inside) a += j.row(i).transpose() * j.row(i);
    g.row(i) = (inside ? r : std::copysign(c_huber, r)) * j.row(i);
  }
  const Mat b = long_run_covariance<N>(g, newey_west_lag(model.lock_time_constant_s(x[0]), rec.block_s, n));
  // An initial ramp held at the edge of its range is not a free parameter: leave it out of the covariance.
  const bool pinned = w.initial_ramp_span_rad <= 0.0 ||
                      std::abs(std::abs(x[kRamp] - w.initial_ramp_rad) - w.initial_ramp_span_rad) <
                          1e-9 * (1.0 + w.initial_ramp_span_rad);
  Mat cov = Mat::Zero();
  bool invertible = false;
  if (pinned) {
    Eigen::Matrix<double, N - 1, N - 1> a_inv;
    invertible = scaled_inverse<N - 1>(a.template topLeftCorner<N - 1, N - 1>(), a_inv);
    if (invertible) cov.template topLeftCorner<N - 1, N - 1>() = a_inv * b.template topLeftCorner<N - 1, N - 1>() * a_inv;
  } else {
    Mat a_inv;
    invertible = scaled_inverse<N>(a, a_inv);
    if (invertible) cov = a_inv * b * a_inv;
  }
  fit.scale_sd = std::sqrt(std::max(cov(0, 0), 0.0));
  fit.bias_sd_rad_per_s = std::sqrt(std::max(cov(1, 1), 0.0));
  fit.scale_bias_cov_rad_per_s = cov(0, 1);
  if constexpr (N == 4) {
    // The span s / g: var ln(s / g) = var s / s^2 + var g / g^2 - 2 cov(s, g) / (s g); its covariance with b, times g:
    // cov(s, b) - (s / g) cov(g, b).
    const double rel = cov(0, 0) / (x[0] * x[0]) + cov(2, 2) / (x[2] * x[2]) - 2.0 * cov(0, 2) / (x[0] * x[2]);
    fit.span_rel_sd = std::sqrt(std::max(rel, 0.0));
    fit.scale_bias_cov_rad_per_s = cov(0, 1) - x[0] / x[2] * cov(2, 1);
  }
  fit.degenerate = !invertible || !std::isfinite(fit.scale_sd) || !std::isfinite(fit.bias_sd_rad_per_s) ||
                   !std::isfinite(fit.span_rel_sd) || !x.allFinite() || !std::isfinite(fit.residual_rms_rad_per_s);
  if (fit.degenerate) fit.scale_sd = fit.bias_sd_rad_per_s = fit.span_rel_sd = fit.scale_bias_cov_rad_per_s = 0.0;
}

// The fit with N parameters: scale, bias, (with N = 4) the K_s factor g, and last the initial ramp.
template <int N>
SweptFit fit_n(const SweptLoopModel& model, const SweepRecord& rec, SweptModelParams initial, FitWindow w,
               double noise_rad_per_s, int max_iterations, const std::function<void(int)>& on_iteration) {
  using Vec = Eigen::Matrix<double, N, 1>;
  using Mat = Eigen::Matrix<double, N, N>;
  constexpr int kRamp = N - 1;
  const auto params_of = [](const Vec& v) {
    return SweptModelParams{v[0], v[1], N == 4 ? v[2] : 1.0};
  };
  w.last = std::min(w.last, rec.size());
  SweptFit fit;
  fit.window = w;
  fit.params = initial;
  if (w.last < w.first + 3) return fit;
  const auto n = static_cast<Eigen::Index>(w.last - w.first);
  const Eigen::Map<const Eigen::VectorXd> data(rec.output_rad_per_s.data() + w.first, n);
  auto eval = [&](const Vec& v) {
    const std::vector<double> p = model.predict(rec, params_of(v), w.first, w.last, v[kRamp]);
    return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(p.data(), n));
  };
  Vec typical;
  typical[0] = std::max(std::abs(initial.scale), 1e-30);
  typical[1] = std::max(std::abs(initial.bias_rad_per_s), 1e-12);
  if constexpr (N == 4) typical[2] = 1e-2;
  typical[kRamp] = 1e-2;
  // Central differences; forward ones for the density model, whose predictions cost 30x more (levenberg_marquardt.hpp).
  const bool forward = model.diffusion() > 0.0;
  auto jacobian = [&](const Vec& x, const Eigen::VectorXd& at_x) {
    std::array<double, N> h{};
    for (int j = 0; j < N; ++j) h[static_cast<std::size_t>(j)] = 1e-4 * std::max(std::abs(x[j]), typical[j]);
    auto predict = [&](const Vec& v, Eigen::VectorXd& out) {
      out = eval(v);
      return true;
    };
    Eigen::MatrixXd jac(n, N);
    lm::jacobian<N>(predict, x, h, forward ? &at_x : nullptr, jac);
    return jac;
  };

  Vec x;
  x[0] = initial.scale;
  x[1] = initial.bias_rad_per_s;
  if constexpr (N == 4) x[2] = initial.ks_factor;
  x[kRamp] = w.initial_ramp_rad;
  Eigen::VectorXd model_out = eval(x);
  const double c_huber = 2.5 * std::max(noise_rad_per_s, 1e-15);
  double cost = huber_cost(data - model_out, c_huber);
  double lambda = 1e-3;
  if (on_iteration) on_iteration(0);
  Eigen::MatrixXd jac = jacobian(x, model_out);
  for (fit.iterations = 0; fit.iterations < max_iterations; ++fit.iterations) {
    if (on_iteration && fit.iterations > 0) on_iteration(fit.iterations);
    const Eigen::VectorXd res = data - model_out;
    const Eigen::VectorXd wt = huber_weights(res, c_huber);
    const Mat jtj = jac.transpose() * wt.asDiagonal() * jac;
    const Vec jtr = jac.transpose() * wt.asDiagonal() * res;
    bool improved = false;
    for (int tries = 0; tries < 16 && !improved; ++tries) {
      const Vec step = lm::damped_step<N>(jtj, jtr, lambda);
      const Vec xo = x;
      Vec xn = x + step;
      xn[kRamp] = std::clamp(xn[kRamp], w.initial_ramp_rad - w.initial_ramp_span_rad,
                             w.initial_ramp_rad + w.initial_ramp_span_rad);
      if constexpr (N == 4) xn[2] = std::max(xn[2], 1e-3);  // K_s stays positive
      const Eigen::VectorXd trial = eval(xn);
      const double c = huber_cost(data - trial, c_huber);
      if (std::isfinite(c) && c < cost) {
        const double gain = (cost - c) / std::max(cost, 1e-300);
        x = xn;
        model_out = trial;
        cost = c;
        lambda = std::max(lambda / 10.0, 1e-12);
        improved = true;
        // Converged when the step is a hundredth of each parameter's standard error (sigma^2 (J^T W J)^-1, sigma^2
        // from the cost), or the cost stops moving.
        const Vec se = (2.0 * cost / std::max(1.0, static_cast<double>(n) - N) * jtj.inverse().diagonal())
                           .cwiseAbs()
                           .cwiseSqrt();
        bool small = true;
        for (int j = 0; j < N; ++j) small = small && std::abs(xn[j] - xo[j]) <= 1e-2 * se[j];
        if (gain < 1e-12 || small) fit.converged = true;
      } else {
        lambda *= 10.0;
      }
    }
    if (!improved || fit.converged) {
      fit.converged = true;
      break;
    }
    jac = jacobian(x, model_out);
  }
  fit.params = params_of(x);
  const Eigen::VectorXd res = data - model_out;
  fit.residual_rms_rad_per_s = std::sqrt(res.squaredNorm() / static_cast<double>(n));
  fit.loss = cost;
  fit.window.initial_ramp_rad = x[kRamp];
  fill_covariance<N>(model, rec, w, x, res, jacobian(x, model_out), c_huber, fit);
  return fit;
}

}  // namespace

SweptFit fit_swept_model(const SweptLoopModel& model, const SweepRecord& rec, SweptModelParams initial,
                         FitWindow w, double noise_rad_per_s, int max_iterations,
                         const std::function<void(int iterations)>& on_iteration, bool fit_ks_factor) {
  return fit_ks_factor ? fit_n<4>(model, rec, initial, w, noise_rad_per_s, max_iterations, on_iteration)
                       : fit_n<3>(model, rec, initial, w, noise_rad_per_s, max_iterations, on_iteration);
}

}  // namespace foglab
