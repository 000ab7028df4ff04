// Rates and sweeps given as text, as the CLI's options and the Python keywords take them: "0.11" (deg/h), "3e-5deg/s",
// "5e-7rad/s", "0.01lsb" (LSB per tau of this gyro); see core/quantity.hpp for every spelling.
#pragma once

#include <string>

#include "foglab/config/derived.hpp"
#include "foglab/config/gyro_config.hpp"
#include "foglab/procedures/deadband_options.hpp"

namespace foglab {

// A rate argument in rad/s for this gyro; InputError naming `option` when it does not parse.
double parse_rate_arg(const std::string& text, const std::string& option, const DerivedQuantities& derived);

// The closed loop is unambiguous only while |Omega_in| K_s <= pi - max|e| - 8 sigma_w (loop/drive_block.hpp: the
// Sagnac phase within one fringe, less the crosstalk and the noise): InputError("<option>: <text> ...") when the
// input rate `input_rad_per_s` that `text` leads to lies outside.
void check_unambiguous_rate(double input_rad_per_s, const std::string& option, const std::string& text,
                            const GyroConfig& config);

// An injected sweep's --from R1 --to R2 --sweep-rate S ("" = not given).
struct SweepArguments {
  std::string from;
  std::string to;
  std::string sweep_rate;
};

// The sweep's ends and rate in rad/s for this gyro (left at 0 when not given: with_defaults fills them): from and to
// go together, differ, and with `offset_rad_per_s` (true + earth rate) lie inside the loop's unambiguous range.
void parse_sweep_arguments(const SweepArguments& arguments, const DerivedQuantities& derived, double offset_rad_per_s,
                           const GyroConfig& config, DeadbandOptions& out);

}  // namespace foglab
