// A gyro configuration as TOML text that load_gyro_config / parse_gyro_config read back to the same values: the
// name, then one table per section (config/gyro_config.hpp for_each_section) with every field of its visitor, in
// visiting order. Doubles are written in the shortest form that parses back to the same double (fmt's "{}"), enums
// by name, paths as stored (already resolved against the file they came from). The Python package's Gyro.to_toml()
// and every changed copy (Gyro.with_) go through it.
#pragma once

#include <string>
#include <type_traits>

#include <fmt/format.h>

#include "foglab/config/gyro_config.hpp"

namespace foglab {

std::string config_to_toml(const GyroConfig& config);

// A TOML basic string: quoted, with backslash, quote and control characters escaped.
std::string toml_quoted(std::string_view text);

// A double as a TOML float that reads back bit for bit (always with a '.' or an exponent).
std::string toml_float(double x);

// A field's value as TOML: bools, quoted strings, enums by name, integers, floats (toml_float).
template <class T>
std::string toml_value(const T& value) {
  if constexpr (std::is_same_v<T, bool>) return value ? "true" : "false";
  else if constexpr (std::is_same_v<T, std::string>) return toml_quoted(value);
  else if constexpr (std::is_enum_v<T>) return toml_quoted(enum_to_name(value));
  else if constexpr (std::is_integral_v<T>) return fmt::format("{}", value);
  else return toml_float(value);
}

}  // namespace foglab
