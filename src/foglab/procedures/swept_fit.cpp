#include "foglab/procedures/swept_fit.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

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

}  // namespace

SweptFit fit_swept_model(const SweptLoopModel& model, const SweepRecord& rec, SweptModelParams initial,
                         FitWindow w, double noise_rad_per_s) {
  w.last = std::min(w.last, rec.size());
  SweptFit fit;
  fit.window = w;
  fit.params = initial;
  if (w.last < w.first + 3) return fit;
  const auto n = static_cast<Eigen::Index>(w.last - w.first);
  const Eigen::Map<const Eigen::VectorXd> data(rec.output_rad_per_s.data() + w.first, n);
  auto eval = [&](const Eigen::Vector3d& v) {
    const std::vector<double> p = model.predict(rec, {v[0], v[1]}, w.first, w.last, v[2]);
    return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(p.data(), n));
  };
  const Eigen::Vector3d typical(std::max(std::abs(initial.scale), 1e-30),
                                std::max(std::abs(initial.bias_rad_per_s), 1e-12), 1e-2);
  auto jacobian = [&](const Eigen::Vector3d& x) {
    Eigen::MatrixXd jac(n, 3);
    for (int j = 0; j < 3; ++j) {
      const double h = 1e-4 * std::max(std::abs(x[j]), typical[j]);
      Eigen::Vector3d xp = x;
      Eigen::Vector3d xm = x;
      xp[j] += h;
      xm[j] -= h;
      jac.col(j) = (eval(xp) - eval(xm)) / (2.0 * h);
    }
    return jac;
  };

  Eigen::Vector3d x(initial.scale, initial.bias_rad_per_s, w.initial_ramp_rad);
  Eigen::VectorXd model_out = eval(x);
  const double c_huber = 2.5 * std::max(noise_rad_per_s, 1e-15);
  double cost = huber_cost(data - model_out, c_huber);
  double lambda = 1e-3;
  Eigen::MatrixXd jac = jacobian(x);
  for (fit.iterations = 0; fit.iterations < 100; ++fit.iterations) {
    const Eigen::VectorXd res = data - model_out;
    const Eigen::VectorXd wt = huber_weights(res, c_huber);
    const Eigen::Matrix3d jtj = jac.transpose() * wt.asDiagonal() * jac;
    const Eigen::Vector3d jtr = jac.transpose() * wt.asDiagonal() * res;
    bool improved = false;
    for (int tries = 0; tries < 16 && !improved; ++tries) {
      Eigen::Matrix3d a = jtj;
      a.diagonal() *= 1.0 + lambda;
      const Eigen::Vector3d step = a.ldlt().solve(jtr);
      Eigen::Vector3d xn = x + step;
      xn[2] = std::clamp(xn[2], w.initial_ramp_rad - w.initial_ramp_span_rad, w.initial_ramp_rad + w.initial_ramp_span_rad);
      const Eigen::VectorXd trial = eval(xn);
      const double c = huber_cost(data - trial, c_huber);
      if (std::isfinite(c) && c < cost) {
        const double gain = (cost - c) / std::max(cost, 1e-300);
        x = xn;
        model_out = trial;
        cost = c;
        lambda = std::max(lambda / 10.0, 1e-12);
        improved = true;
        if (gain < 1e-12 || step.cwiseQuotient(typical).cwiseAbs().maxCoeff() < 1e-10) fit.converged = true;
      } else {
        lambda *= 10.0;
      }
    }
    if (!improved || fit.converged) {
      fit.converged = true;
      break;
    }
    jac = jacobian(x);
  }
  fit.params = {x[0], x[1]};
  const Eigen::VectorXd res = data - model_out;
  fit.residual_rms_rad_per_s = std::sqrt(res.squaredNorm() / static_cast<double>(n));
  fit.window.initial_ramp_rad = x[2];
  // Huber's covariance: (sum psi^2 / (n - p)) / (fraction of inliers)^2 (J^T W J)^-1.
  double psi2 = 0.0;
  double inliers = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double a = std::abs(res[i]);
    psi2 += a <= c_huber ? a * a : c_huber * c_huber;
    inliers += a <= c_huber ? 1.0 : 0.0;
  }
  const double frac = std::max(inliers / static_cast<double>(n), 1.0 / static_cast<double>(n));
  const double sigma2 = psi2 / std::max<double>(1.0, static_cast<double>(n) - 3.0) / (frac * frac);
  const Eigen::MatrixXd j = jacobian(x);
  const Eigen::VectorXd wt = huber_weights(res, c_huber);
  const Eigen::Matrix3d cov = sigma2 * (j.transpose() * wt.asDiagonal() * j).inverse();
  fit.scale_sd = std::sqrt(std::max(cov(0, 0), 0.0));
  fit.bias_sd_rad_per_s = std::sqrt(std::max(cov(1, 1), 0.0));
  return fit;
}

}  // namespace foglab
