#include "foglab/io/timestamp_check.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "foglab/core/error.hpp"
#include "foglab/core/median.hpp"

namespace foglab {

TimestampCheck::TimestampCheck(std::string path, std::string column, double nominal_interval_s)
    : path_(std::move(path)), column_(std::move(column)) {
  r_.reference_interval_s = nominal_interval_s;
}

void TimestampCheck::add_slow(double t, long line) {
  if (r_.samples == 0) {
    r_.first_s = t;
  } else {
    const double dt = t - previous_;
    if (!(dt > 0.0)) {
      throw InputError(located_message(path_, line, column_,
                                       fmt::format("time is not increasing ({:.17g} s after {:.17g} s)", t, previous_)));
    }
    if (intervals_++ == 0) shift_ = dt;
    const double delta = dt - shift_;
    sum_ += delta;
    sum2_ += delta * delta;
    r_.min_interval_s = intervals_ == 1 ? dt : std::min(r_.min_interval_s, dt);
    r_.max_interval_s = std::max(r_.max_interval_s, dt);
    if (r_.reference_interval_s > 0.0) {
      count_gap(dt, line);
    } else {
      early_.emplace_back(dt, line);
      if (early_.size() == kReferenceIntervals) fix_reference();
    }
  }
  previous_ = t;
  r_.last_s = t;
  ++r_.samples;
}

void TimestampCheck::count_gap(double dt, long line) {
  if (dt > kGapFactor * r_.reference_interval_s) {
    if (r_.gaps == 0) r_.first_gap_line = line;
    ++r_.gaps;
    r_.largest_gap_s = std::max(r_.largest_gap_s, dt);
  }
}

void TimestampCheck::fix_reference() {
  std::vector<double> sorted;
  sorted.reserve(early_.size());
  for (const auto& e : early_) sorted.push_back(e.first);
  r_.reference_interval_s = median(std::move(sorted));
  for (const auto& [dt, line] : early_) count_gap(dt, line);
  early_.clear();
  early_.shrink_to_fit();
}

TimestampReport TimestampCheck::report() const {
  TimestampReport out = r_;
  if (out.reference_interval_s <= 0.0 && !early_.empty()) {
    TimestampCheck copy = *this;
    copy.fix_reference();
    out = copy.r_;
  }
  if (intervals_ > 0) {
    out.mean_interval_s = (out.last_s - out.first_s) / static_cast<double>(intervals_);
    const double n = static_cast<double>(intervals_);
    const double mean = sum_ / n;
    out.jitter_rms_s = std::sqrt(std::max(0.0, sum2_ / n - mean * mean));
  }
  return out;
}

std::vector<std::string> timestamp_warnings(const TimestampReport& t, double nominal) {
  std::vector<std::string> w;
  if (t.samples < 2) return w;
  if (t.jitter_rms_s > 0.01 * t.mean_interval_s) {
    w.push_back(fmt::format("time is jittered: interval rms {:.3g} s about a mean of {:.6g} s{}", t.jitter_rms_s,
                            t.mean_interval_s, nominal > 0.0 ? "" : "; tau0 is the mean interval (--rate-hz sets it)"));
  }
  if (t.gaps > 0) {
    w.push_back(fmt::format("{} gap(s) longer than {:g} x {:.6g} s, the largest {:.6g} s, the first ending at line "
                            "{}: Allan deviation assumes uniform sampling",
                            t.gaps, TimestampCheck::kGapFactor, t.reference_interval_s, t.largest_gap_s,
                            t.first_gap_line));
  }
  if (nominal > 0.0 && std::abs(t.mean_interval_s - nominal) > 0.01 * nominal) {
    w.push_back(fmt::format("the mean interval {:.6g} s differs from --rate-hz's {:.6g} s by more than 1%",
                            t.mean_interval_s, nominal));
  }
  return w;
}

}  // namespace foglab
