// A rate held at a level that its owner changes between engine blocks: the injector's level in a search that a
// procedure steps (the adaptive edge search, the self-test firmware). Omega(t) = *level for every t; affine with
// slope 0. The level is shared, so the procedure keeps writing it while the engine holds the source.
#pragma once

#include <memory>
#include <span>

#include "foglab/stimulus/rate_source.hpp"

namespace foglab {

class HeldRate final : public RateSource {
 public:
  explicit HeldRate(std::shared_ptr<const double> level) : level_(std::move(level)) {}
  void sample(double, double, std::span<double> out) const override {
    for (double& x : out) x = *level_;
  }
  bool affine(double, double, double& rate0, double& slope) const override {
    rate0 = *level_;
    slope = 0.0;
    return true;
  }

 private:
  std::shared_ptr<const double> level_;
};

}  // namespace foglab
