// The rate input of an engine: the true inertial rate about the sensitive axis as a function of time,
// Omega(t) in rad/s. Engines ask for it a block at a time (one virtual call per block, not per transit time):
//   sample(t0, dt, out): out[i] = Omega(t0 + i dt)
// Sources are immutable values of time, so engines share them and a copied engine continues identically.
// Injectors, rate profiles and the turntable plug in here without touching the engines.
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <utility>
#include <vector>

namespace foglab {

class RateSource {
 public:
  virtual ~RateSource() = default;
  virtual void sample(double t0_s, double dt_s, std::span<double> rate_rad_per_s) const = 0;
  // A source that is affine in time over [t0, t0 + n dt) may say so: Omega(t0 + i dt) = rate0 + slope_per_step i.
  // Engines then skip the per-step buffer. The default says no.
  virtual bool affine(double t0_s, double dt_s, double& rate0_rad_per_s, double& slope_rad_per_s_per_step) const {
    (void)t0_s;
    (void)dt_s;
    (void)rate0_rad_per_s;
    (void)slope_rad_per_s_per_step;
    return false;
  }
};

using RateSourcePtr = std::shared_ptr<const RateSource>;

// Omega(t) = c.
class ConstantRate final : public RateSource {
 public:
  explicit ConstantRate(double rate_rad_per_s) : rate_(rate_rad_per_s) {}
  void sample(double, double, std::span<double> out) const override {
    for (double& x : out) x = rate_;
  }
  bool affine(double, double, double& rate0, double& slope) const override {
    rate0 = rate_;
    slope = 0.0;
    return true;
  }

 private:
  double rate_;
};

// Omega(t) = Omega_0 + slope t.
class LinearRate final : public RateSource {
 public:
  LinearRate(double rate0_rad_per_s, double slope_rad_per_s2) : rate0_(rate0_rad_per_s), slope_(slope_rad_per_s2) {}
  void sample(double t0, double dt, std::span<double> out) const override {
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = rate0_ + slope_ * (t0 + static_cast<double>(i) * dt);
  }
  bool affine(double t0, double dt, double& rate0, double& slope) const override {
    rate0 = rate0_ + slope_ * t0;
    slope = slope_ * dt;
    return true;
  }

 private:
  double rate0_;
  double slope_;
};

// Omega(t) = f(t), for tests and one-off studies.
class FunctionRate final : public RateSource {
 public:
  explicit FunctionRate(std::function<double(double)> f) : f_(std::move(f)) {}
  void sample(double t0, double dt, std::span<double> out) const override {
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = f_(t0 + static_cast<double>(i) * dt);
  }

 private:
  std::function<double(double)> f_;
};

}  // namespace foglab
