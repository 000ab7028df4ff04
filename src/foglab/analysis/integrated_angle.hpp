// The integrated angle of a rate series, the input of every Allan estimator, built while the log streams past:
//   x_0 = 0,  x_{k+1} = x_k + (y_k - y_ref)        (rate units x samples; the physical angle is tau0 x)
// y_ref is the first sample: a constant offset does not change any Allan deviation, and removing it keeps x small
// enough that second differences of x keep their digits (an OCXO log sits at 1e7 Hz). The sum is compensated
// (Kahan), so x_k carries the exact partial sum to about one rounding of x_k. One double per sample.
#pragma once

#include <span>
#include <vector>

namespace foglab {

class IntegratedAngle {
 public:
  void reserve(std::size_t samples) { x_.reserve(samples + 1); }

  void add(double rate) {
    if (x_.empty()) {
      reference_ = rate;
      x_.push_back(0.0);
    }
    const double y = (rate - reference_) - carry_;
    const double t = sum_ + y;
    carry_ = (t - sum_) - y;
    sum_ = t;
    x_.push_back(sum_);
  }

  std::span<const double> angle() const { return x_; }
  std::size_t samples() const { return x_.empty() ? 0 : x_.size() - 1; }
  double reference() const { return reference_; }
  double mean_rate() const { return samples() ? reference_ + sum_ / static_cast<double>(samples()) : 0.0; }

 private:
  std::vector<double> x_;
  double reference_ = 0.0;
  double sum_ = 0.0;
  double carry_ = 0.0;
};

}  // namespace foglab
