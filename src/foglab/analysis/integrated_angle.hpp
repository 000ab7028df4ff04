// The integrated angle of a rate series, the input of every Allan estimator, built while the log streams past:
//   x_0 = 0,  x_{k+1} = x_k + (y_k - y_ref)        (rate units x samples; the physical angle is tau0 x)
// y_ref is the first sample: a constant offset does not change any Allan deviation, and removing it keeps x small
// enough that second differences of x keep their digits (an OCXO log sits at 1e7 Hz). The sum is compensated
// (Kahan), so x_k carries the exact partial sum to about one rounding of x_k. One double per sample.
#pragma once

#include <algorithm>
#include <cstring>
#include <memory>
#include <span>

namespace foglab {

class IntegratedAngle {
 public:
  // Reserves room for `samples` and, for large logs, asks the kernel for huge pages (on Linux with transparent huge
  // pages on "madvise": a 1e7-sample log otherwise spends a quarter of its time in 4 KiB page faults).
  void reserve(std::size_t samples);

  void add(double rate) { add_strided(&rate, 1, 1); }

  // The same for rows[0], rows[stride], ... (a column of a row-major block).
  void add_strided(const double* rows, std::size_t count, std::size_t stride) {
    if (count == 0) return;
    if (size_ == 0) {
      reference_ = rows[0];
      grow(1);
      x_[size_++] = 0.0;
    }
    grow(count);
    double* x = x_.get() + size_;
    size_ += count;
    const double ref = reference_;
    double sum = sum_, carry = carry_;
    for (std::size_t i = 0; i < count; ++i) {
      const double y = (rows[i * stride] - ref) - carry;
      const double t = sum + y;
      carry = (t - sum) - y;
      sum = t;
      x[i] = sum;
    }
    sum_ = sum;
    carry_ = carry;
  }

  std::span<const double> angle() const { return {x_.get(), size_}; }
  std::size_t samples() const { return size_ == 0 ? 0 : size_ - 1; }
  double reference() const { return reference_; }
  double mean_rate() const { return samples() ? reference_ + sum_ / static_cast<double>(samples()) : 0.0; }

 private:
  // Room for `more` points: capacity doubles; the storage is not zero-filled (every point is written before use).
  void grow(std::size_t more) {
    if (size_ + more <= capacity_) return;
    reallocate(std::max(size_ + more, 2 * capacity_));
  }
  void reallocate(std::size_t capacity);

  std::unique_ptr<double[]> x_;
  std::size_t size_ = 0;
  std::size_t capacity_ = 0;
  double reference_ = 0.0;
  double sum_ = 0.0;
  double carry_ = 0.0;
};

}  // namespace foglab
