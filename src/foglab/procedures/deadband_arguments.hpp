// `deadband`'s options as text, as the CLI's options and the Python keywords give them, and the library's
// DeadbandOptions from them: rates parsed against the gyro (procedures/rate_arguments.hpp), the gyro's defaults
// filled in (with_defaults) and checked (check_deadband_options).
#pragma once

#include <string>

#include "foglab/config/gyro_config.hpp"
#include "foglab/core/number_range.hpp"
#include "foglab/procedures/deadband_options.hpp"
#include "foglab/procedures/rate_arguments.hpp"

namespace foglab {

// A rate table turns at most ~100 deg/s while still resolving the earth rate's sine; the span is at most a turn; a
// tilt beyond +-90 deg turns the axis over.
inline constexpr NumberRange kTableRateRange{.min = 0.0, .max = 100.0, .min_open = true, .unit = "deg/s"};
inline constexpr NumberRange kSpanRange{.min = 0.0, .max = 360.0, .unit = "deg"};
inline constexpr NumberRange kTiltRange{.min = -90.0, .max = 90.0, .unit = "deg"};

struct DeadbandArguments {
  std::string method = "injected";  // injected | turntable
  SweepArguments sweep;
  std::string true_rate = "0";      // deg/h unless suffixed
  double table_rate_deg_per_s = 0.0;  // 0: from the gyro (with_defaults)
  double span_deg = 0.0;            // 0: from the expected band
  double tilt_deg = 0.0;
  std::string block;                // analysis block length, s unless suffixed ("" = automatic)
  std::string out;                  // the output trace (.csv or .npy)
  std::string strategy = "linear";  // linear | adaptive | firmware
  std::string engine;               // phase | sample; "": sample for the firmware strategy, else phase
};

// InputError naming the option (--true-rate, --from, --strategy, ...) for a value the run cannot take.
DeadbandOptions deadband_options_from(const DeadbandArguments& arguments, const GyroConfig& config);

}  // namespace foglab
