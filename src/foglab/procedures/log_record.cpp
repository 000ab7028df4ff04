#include "foglab/procedures/log_record.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "foglab/core/error.hpp"
#include "foglab/core/median.hpp"
#include "foglab/procedures/zero_output.hpp"

namespace foglab {
namespace {

// A gap: an interval beyond 2.5 median intervals (io/timestamp_check.hpp).
constexpr double kGapIntervals = 2.5;
// The procedures' record: about this many blocks (deadband_procedure.cpp record_sweep).
constexpr double kRecordBlocks = 3000.0;

// The longest run of samples without a gap, and every gap.
void keep_longest_segment(const SweepLog& s, LogRecord& out) {
  std::vector<double> intervals;
  intervals.reserve(s.size());
  for (std::size_t i = 1; i < s.size(); ++i) intervals.push_back(s.time_s[i] - s.time_s[i - 1]);
  const double reference = median(intervals);
  std::size_t start = 0;
  out.first_sample = 0;
  out.end_sample = 0;
  for (std::size_t i = 1; i <= s.size(); ++i) {
    const bool gap = i < s.size() && s.time_s[i] - s.time_s[i - 1] > kGapIntervals * reference;
    if (gap) out.gaps.push_back({s.time_s[i - 1], s.time_s[i]});
    if (gap || i == s.size()) {
      if (i - start > out.end_sample - out.first_sample) {
        out.first_sample = start;
        out.end_sample = i;
      }
      start = i;
    }
  }
}

// Block means by time over samples [a, b) (see the header); resets summed when the log has them.
SweepRecord blocks_by_time(const SweepLog& s, std::size_t a, std::size_t b, double dt, std::size_t per_block) {
  SweepRecord rec;
  rec.block_s = dt * static_cast<double>(per_block);
  const double t0 = s.time_s[a] - 0.5 * dt;
  const auto blocks = static_cast<std::size_t>(std::floor((s.time_s[b - 1] + 0.5 * dt - t0) / rec.block_s + 1e-9));
  std::vector<double> in(blocks, 0.0), out(blocks, 0.0);
  std::vector<std::int64_t> resets(blocks, 0);
  std::vector<std::size_t> count(blocks, 0);
  const bool with_resets = s.resets.size() == s.size();
  for (std::size_t i = a; i < b; ++i) {
    const auto j = static_cast<std::size_t>(std::max(0.0, std::floor((s.time_s[i] - t0) / rec.block_s)));
    if (j >= blocks) continue;  // the partial block at the end, as the procedures drop it
    in[j] += s.applied_rad_per_s[i];
    out[j] += s.output_rad_per_s[i];
    if (with_resets) resets[j] += s.resets[i];
    ++count[j];
  }
  for (std::size_t j = 0; j < blocks; ++j) {
    rec.time_s.push_back(t0 + (static_cast<double>(j) + 0.5) * rec.block_s);
    if (count[j] == 0) {  // jitter left this block empty: hold the previous one
      rec.input_rad_per_s.push_back(j > 0 ? rec.input_rad_per_s.back() : s.applied_rad_per_s[a]);
      rec.output_rad_per_s.push_back(j > 0 ? rec.output_rad_per_s.back() : s.output_rad_per_s[a]);
    } else {
      rec.input_rad_per_s.push_back(in[j] / static_cast<double>(count[j]));
      rec.output_rad_per_s.push_back(out[j] / static_cast<double>(count[j]));
    }
    rec.resets.push_back(resets[j]);
  }
  return rec;
}

// Resets from the output's jumps (see the header).
bool infer_resets(const SweepLog& s, std::size_t a, std::size_t b, double dt, SweepRecord& rec,
                  std::vector<std::size_t>& samples) {
  const ZeroOutputReading raw = read_zero_output(rec);
  const double h = 0.5 * (raw.upper_rad_per_s - raw.lower_rad_per_s);
  const double tc = raw.sweep_rate_rad_per_s2 != 0.0 ? raw.plateau_rad_per_s / raw.sweep_rate_rad_per_s2 : 0.0;
  if (!raw.found || !(h > 0.0) || !(tc > 0.0)) return false;
  std::vector<double> diffs;
  diffs.reserve(b - a);
  for (std::size_t i = a + 1; i < b; ++i) diffs.push_back(std::abs(s.output_rad_per_s[i] - s.output_rad_per_s[i - 1]));
  const double sigma = 1.4826 * median(diffs) / std::sqrt(2.0);
  // Groups of m samples: sigma / sqrt(m) <= h / 14 puts the threshold h / 2 five sigma of a difference from both.
  const double m_noise = std::ceil(std::pow(14.0 * sigma / h, 2.0));
  // The shortest period, at the record's largest |input|: the sawtooth must not move by h / 10 within a group.
  double w_max = 0.0;
  for (std::size_t i = a; i < b; ++i) w_max = std::max(w_max, std::abs(s.applied_rad_per_s[i]));
  const double p_min = w_max > h ? tc * std::log(w_max / (w_max - h)) : tc;
  const auto m = static_cast<std::size_t>(std::max(1.0, m_noise));
  if (static_cast<double>(m) * dt > 0.1 * p_min || b - a < 4 * m) return false;
  std::vector<double> groups;
  for (std::size_t i = a; i + m <= b; i += m) {
    double sum = 0.0;
    for (std::size_t k = i; k < i + m; ++k) sum += s.output_rad_per_s[k];
    groups.push_back(sum / static_cast<double>(m));
  }
  // A reset in group g steps the output between groups g - 1 and g + 1 (a reset inside a sample splits its jump
  // between two differences); the next two groups see the same step.
  const double t0 = s.time_s[a] - 0.5 * dt;
  for (std::size_t g = 1; g + 1 < groups.size(); ++g) {
    if (std::abs(groups[g + 1] - groups[g - 1]) <= 0.5 * h) continue;
    const std::size_t i = a + g * m + m / 2;
    const auto j = static_cast<std::size_t>(std::max(0.0, std::floor((s.time_s[i] - t0) / rec.block_s)));
    if (j < rec.size()) ++rec.resets[j];
    samples.push_back(i);
    g += 2;
  }
  return true;
}

}  // namespace

LogRecord record_of_log(const SweepLog& s) {
  LogRecord out;
  keep_longest_segment(s, out);
  const std::size_t a = out.first_sample;
  const std::size_t b = out.end_sample;
  if (b - a < 30) {
    throw InputError(fmt::format("{}: the longest stretch without a gap in the time column holds {} samples; analyze "
                                 "needs at least 30",
                                 s.source, b - a));
  }
  const double dt = (s.time_s[b - 1] - s.time_s[a]) / static_cast<double>(b - a - 1);
  out.sample_interval_s = dt;
  const double duration = dt * static_cast<double>(b - a);
  const double block = std::max(dt, duration / kRecordBlocks);
  out.samples_per_block = static_cast<std::size_t>(std::max<long long>(1, std::llround(block / dt)));
  out.record = blocks_by_time(s, a, b, dt, out.samples_per_block);
  if (s.resets.size() == s.size()) {
    out.resets = ResetSource::kColumn;
    for (std::size_t i = a; i < b; ++i) {
      if (s.resets[i] != 0) out.reset_samples.push_back(i);
    }
  } else {
    const bool inferred = infer_resets(s, a, b, dt, out.record, out.reset_samples);
    out.resets = inferred ? ResetSource::kInferred : ResetSource::kNone;
    if (out.resets == ResetSource::kNone) out.record.resets.assign(out.record.size(), 0);
  }
  return out;
}

}  // namespace foglab
