#include "foglab/analysis/envelope_decimator.hpp"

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

EnvelopeDecimator EnvelopeDecimator::growing(std::size_t max_points) {
  if (max_points < 2) throw InternalError("EnvelopeDecimator::growing: max_points must be >= 2");
  EnvelopeDecimator d(1, max_points);
  d.capacity_ = max_points - max_points % 2;
  d.finites_.reserve(d.capacity_);
  return d;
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
  const bool complete = count_ == out_.bucket;
  if (capacity_ > 0 && complete) finites_.push_back(static_cast<double>(finite_));
  count_ = finite_ = 0;
  sum_x_ = sum_y_ = 0.0;
  if (capacity_ > 0 && complete && out_.size() == capacity_) merge_pairs();
}

void EnvelopeDecimator::merge_pairs() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto pick = [](double a, double b, bool low) {
    if (std::isnan(a)) return b;
    if (std::isnan(b)) return a;
    return low ? std::min(a, b) : std::max(a, b);
  };
  const std::size_t half = out_.size() / 2;
  for (std::size_t j = 0; j < half; ++j) {
    const std::size_t a = 2 * j, b = 2 * j + 1;
    const double fa = finites_[a], fb = finites_[b];
    out_.x[j] = 0.5 * (out_.x[a] + out_.x[b]);
    out_.y[j] = fa + fb > 0.0 ? ((fa > 0.0 ? fa * out_.y[a] : 0.0) + (fb > 0.0 ? fb * out_.y[b] : 0.0)) / (fa + fb) : nan;
    out_.min[j] = pick(out_.min[a], out_.min[b], true);
    out_.max[j] = pick(out_.max[a], out_.max[b], false);
    finites_[j] = fa + fb;
  }
  for (auto* v : {&out_.x, &out_.y, &out_.min, &out_.max, &finites_}) v->resize(half);
  out_.bucket *= 2;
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
