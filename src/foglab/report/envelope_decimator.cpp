#include "foglab/report/envelope_decimator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "foglab/core/error.hpp"

namespace foglab {

EnvelopeDecimator::EnvelopeDecimator(std::size_t total_samples, std::size_t max_points) {
  if (max_points < 1) throw InternalError("EnvelopeDecimator: max_points must be >= 1");
  out_.bucket = std::max<std::size_t>(1, (total_samples + max_points - 1) / max_points);
  const std::size_t buckets = (total_samples + out_.bucket - 1) / out_.bucket;
  out_.x.reserve(buckets);
  out_.y.reserve(buckets);
  out_.min.reserve(buckets);
  out_.max.reserve(buckets);
}

void EnvelopeDecimator::add(double x, double y) {
  sum_x_ += x;
  if (!std::isnan(y)) {
    if (finite_ == 0) min_ = max_ = y;
    min_ = std::min(min_, y);
    max_ = std::max(max_, y);
    sum_y_ += y;
    ++finite_;
  }
  if (++count_ == out_.bucket) flush();
}

void EnvelopeDecimator::flush() {
  if (count_ == 0) return;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out_.x.push_back(sum_x_ / static_cast<double>(count_));
  out_.y.push_back(finite_ ? sum_y_ / static_cast<double>(finite_) : nan);
  out_.min.push_back(finite_ ? min_ : nan);
  out_.max.push_back(finite_ ? max_ : nan);
  count_ = finite_ = 0;
  sum_x_ = sum_y_ = 0.0;
}

DecimatedSeries EnvelopeDecimator::finish() {
  flush();
  return out_;
}

DecimatedSeries decimate_envelope(std::span<const double> x, std::span<const double> y, std::size_t max_points) {
  if (x.size() != y.size()) throw InternalError("decimate_envelope: x and y differ in length");
  EnvelopeDecimator d(x.size(), max_points);
  for (std::size_t i = 0; i < x.size(); ++i) d.add(x[i], y[i]);
  return d.finish();
}

}  // namespace foglab
