// `allan` on a log file: the log streams through (per rate column one double per sample, the integrated angle, stays
// in memory; time is checked on the fly; rates are converted to deg/h as they are read), then each column's
// overlapping Allan deviation and noise terms (analysis/allan_analysis.hpp). tau0 is 1 / rate_hz when given, else
// the time column's mean interval.
// The result of `allan` on a log: one AllanAxisResult per rate column (analysis/allan_analysis.hpp), the log's
// timestamps and what they warn of. The top-level fields of the JSON are the first column's; "axes" holds every
// column when there are several.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "foglab/analysis/allan_analysis.hpp"
#include "foglab/io/timestamp_check.hpp"
#include "foglab/procedures/rate_log.hpp"

namespace foglab {

struct AllanLogResult {
  std::string log;
  std::string units_in;
  std::vector<AllanAxisResult> axes;
  std::optional<TimestampReport> timestamps;
  std::string tau0_source;  // "--rate-hz" or "time column (mean interval)"
  std::vector<std::string> warnings;

  template <class V>
  void visit(V& v) const {
    v("log", log, {.doc = "log", .summary = true});
    v("units_in", units_in, {});
    if (!axes.empty()) axes.front().visit(v);
    v("timestamps", timestamps, {});
    v("tau0_source", tau0_source, {});
    v("warnings", warnings, {});
    if (axes.size() > 1) v("axes", axes, {});
  }
};

// --taus: "octave", "decade", "all" or a list of durations ("0.1,1,10", s unless suffixed) into options' grid or
// taus_s. InputError naming --taus otherwise.
void parse_allan_taus(const std::string& text, AllanOptions& options);

// InputError for a log without a time column and without rate_hz, and as analyze_allan_axis. `progress` (may be
// empty) is called with the rows read and the rows the format states (.npy only; never called otherwise).
AllanLogResult analyze_allan_log(const LogOptions& log, const AllanOptions& options,
                                 const std::function<void(double done, double total)>& progress = {});

}  // namespace foglab
