// A recorded rate sweep at sample resolution, as `analyze` reads it: per sample the time, the applied rate (what the
// gyro should read: a column of the log, or a profile interpolated onto the log's times) and the output, in SI
// units, with the ramp's reset count per sample when the log has one (a simulated trace's `resets` column).
// Reading a file into a SweepLog is separate (the CLI's log options; later the Python package): the analysis
// (procedures/log_analysis.hpp) takes the samples only.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace foglab {

struct SweepLog {
  std::string source;  // where the samples came from (a file name), for the result
  std::vector<double> time_s;
  std::vector<double> applied_rad_per_s;
  std::vector<double> output_rad_per_s;
  std::vector<std::int64_t> resets;  // per sample, or empty
  std::string assumed;               // what the reader assumed of unnamed columns ("" when nothing), for a warning
  std::size_t size() const { return output_rad_per_s.size(); }
};

}  // namespace foglab
