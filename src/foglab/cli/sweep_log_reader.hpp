// Reads a recorded sweep (`analyze LOG`) into a SweepLog (analysis/sweep_log.hpp): the log's output, its applied
// rate (the column, or --profile's time_s, applied_deg_per_h interpolated onto the log's times by
// stimulus/rate_profile.hpp PiecewiseLinearRate), its times (the column, or --rate-hz) and its `resets`, converted
// from the log's unit to rad/s. The profile is read under the log's limits (--max-rows, the rate and time bounds of
// log_options.hpp).
#pragma once

#include <string>

#include "foglab/analysis/sweep_log.hpp"
#include "foglab/cli/log_options.hpp"

namespace foglab::cli {

SweepLog read_sweep_log(const LogOptions& options, const std::string& profile_path);

}  // namespace foglab::cli
