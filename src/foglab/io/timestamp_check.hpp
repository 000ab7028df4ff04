// Checks the time column of a log as it streams past: strictly increasing (else InputError naming the line), and
// a summary of the sampling: mean interval (last - first) / (n - 1), its jitter (rms of interval - mean), and gaps.
// A gap is an interval longer than 2.5 reference intervals, the reference being the nominal one when the user gives
// it (--rate-hz) or else the median of the first 1000 intervals. Jitter of host timestamps does not accumulate, a
// lost sample does: 2.5 keeps a jittered stamp (up to 2x here, e.g. the KVH log) from counting as a gap.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace foglab {

struct TimestampReport {
  std::int64_t samples = 0;
  double first_s = 0.0;
  double last_s = 0.0;
  double mean_interval_s = 0.0;
  double min_interval_s = 0.0;
  double max_interval_s = 0.0;
  double jitter_rms_s = 0.0;
  double reference_interval_s = 0.0;  // the interval gaps are measured against
  std::int64_t gaps = 0;
  double largest_gap_s = 0.0;
  long first_gap_line = 0;

  template <class V>
  void visit(V& v) const {
    v("samples", samples, {});
    v("first_s", first_s, {});
    v("last_s", last_s, {});
    v("mean_interval_s", mean_interval_s, {});
    v("min_interval_s", min_interval_s, {});
    v("max_interval_s", max_interval_s, {});
    v("jitter_rms_s", jitter_rms_s, {});
    v("reference_interval_s", reference_interval_s, {});
    v("gaps", gaps, {});
    v("largest_gap_s", largest_gap_s, {});
    v("first_gap_line", first_gap_line, {});
  }
};

// What makes a log's time doubtful for an Allan deviation: jitter beyond 1 % of the mean interval, gaps, or a mean
// interval 1 % off the nominal one (nominal_interval_s > 0: --rate-hz).
std::vector<std::string> timestamp_warnings(const TimestampReport& report, double nominal_interval_s);

class TimestampCheck {
 public:
  static constexpr double kGapFactor = 2.5;
  static constexpr std::size_t kReferenceIntervals = 1000;

  // nominal_interval_s = 0: unknown, estimated from the data.
  TimestampCheck(std::string path, std::string column, double nominal_interval_s = 0.0);

  void add(double t_s, long line) {
    // The common case inline: increasing, reference known, no gap.
    const double dt = t_s - previous_;
    if (r_.samples > 1 && dt > 0.0 && r_.reference_interval_s > 0.0 && dt <= kGapFactor * r_.reference_interval_s) {
      const double delta = dt - shift_;
      sum_ += delta;
      sum2_ += delta * delta;
      ++intervals_;
      r_.min_interval_s = dt < r_.min_interval_s ? dt : r_.min_interval_s;
      r_.max_interval_s = dt > r_.max_interval_s ? dt : r_.max_interval_s;
      previous_ = t_s;
      r_.last_s = t_s;
      ++r_.samples;
      return;
    }
    add_slow(t_s, line);
  }
  TimestampReport report() const;

 private:
  void add_slow(double t_s, long line);
  void count_gap(double dt, long line);
  void fix_reference();

  std::string path_;
  std::string column_;
  TimestampReport r_;
  double previous_ = 0.0;
  // Sums of the intervals less the first one (shifted sums keep their digits, and cost no division per sample).
  std::int64_t intervals_ = 0;
  double shift_ = 0.0;
  double sum_ = 0.0;
  double sum2_ = 0.0;
  std::vector<std::pair<double, long>> early_;  // intervals seen before the reference was known
};

}  // namespace foglab
