// A recorded log (analysis/sweep_log.hpp) as the dead-band procedures record a sweep (sweep_record.hpp): block means
// of about 3000 blocks of time, with the ramp's resets per block. The one way `analyze` turns samples into the record
// that procedures/deadband_procedure.hpp analyze_sweep reads, so that a `deadband --out` trace gives back deadband's
// own record (the same blocks: max(one sample, duration / 3000) rounded to whole samples).
//  - Blocks by time, not by sample count: sample i (time t_i) falls in block floor((t_i - t_0 + dt / 2) / block_s),
//    dt the segment's mean interval (t_last - t_0) / (n - 1); jitter does not accumulate. A block is the mean of the
//    samples that fall in it (the previous block's values when jitter leaves it none).
//  - Gaps: an interval longer than 2.5 median intervals (io/timestamp_check.hpp's definition) is a gap. No block
//    spans one: the record is the longest gap-free segment, and every gap is reported with the segment kept.
//  - Resets: the log's `resets` column summed per block; a log without one has them inferred from the output, where a
//    reset shows as a jump of the sample output by about the band's span h (the crosstalk error u jumps by h,
//    swept_loop_model.hpp), when the sample noise leaves the jump visible: sigma_sample <= h / 10, so that a
//    threshold of h / 2 is 5 sigma from both no jump and a jump. h is the model-free reading's half width on the
//    record without resets (zero_output.hpp's slope criterion). Otherwise the record has no resets and the reading
//    uses the slope criterion.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>
#include <utility>
#include <vector>

#include "foglab/analysis/sweep_log.hpp"
#include "foglab/core/enum_names.hpp"
#include "foglab/core/result_field.hpp"
#include "foglab/procedures/sweep_record.hpp"

namespace foglab {

// A hole in the log's time column: the samples at start_s and end_s are neighbours.
struct LogGap {
  double start_s = 0.0;
  double end_s = 0.0;

  template <class V>
  void visit(V& v) const {
    v("start_s", start_s, {.doc = "gap from", .unit = "s"});
    v("end_s", end_s, {.doc = "gap to", .unit = "s"});
  }
};

enum class ResetSource { kColumn, kInferred, kNone };
inline constexpr std::array kResetSourceNames{
    std::pair{std::string_view("resets column"), ResetSource::kColumn},
    std::pair{std::string_view("inferred from the output's jumps"), ResetSource::kInferred},
    std::pair{std::string_view("none (noise hides the jumps)"), ResetSource::kNone}};
constexpr EnumNames<ResetSource> enum_names(ResetSource) { return kResetSourceNames; }

struct LogRecord {
  SweepRecord record;
  std::vector<LogGap> gaps;
  std::size_t first_sample = 0;  // the segment kept: samples [first_sample, end_sample)
  std::size_t end_sample = 0;
  double sample_interval_s = 0.0;  // the segment's mean interval
  std::size_t samples_per_block = 0;
  ResetSource resets = ResetSource::kNone;
  std::vector<std::size_t> reset_samples;  // the samples whose period holds a reset (column or inferred), in order
};

// Throws InputError (naming log.source) when the segment kept has fewer than 30 samples.
LogRecord record_of_log(const SweepLog& log);

}  // namespace foglab
