// A gyro configuration as TOML text that load_gyro_config / parse_gyro_config read back to the same values: the
// name, then one table per section (config/gyro_config.hpp for_each_section) with every field of its visitor, in
// visiting order. Doubles are written in the shortest form that parses back to the same double (fmt's "{}"), enums
// by name, paths as stored (already resolved against the file they came from). The Python package's Gyro.to_toml()
// and every changed copy (Gyro.with_) go through it.
#pragma once

#include <string>

#include "foglab/config/gyro_config.hpp"

namespace foglab {

std::string config_to_toml(const GyroConfig& config);

// A TOML basic string: quoted, with backslash, quote and control characters escaped.
std::string toml_quoted(std::string_view text);

// A double as a TOML float that reads back bit for bit (always with a '.' or an exponent).
std::string toml_float(double x);

}  // namespace foglab
