// The result of `allan` on a log: one AllanAxisResult per rate column (analysis/allan_analysis.hpp), the log's
// timestamps and what they warn of. The top-level fields of the JSON are the first column's; "axes" holds every
// column when there are several.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "foglab/analysis/allan_analysis.hpp"
#include "foglab/io/timestamp_check.hpp"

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

}  // namespace foglab
