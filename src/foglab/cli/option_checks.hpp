// Parse-time checks of command-line options, as CLI11 validators: they run on the option's text before it is
// converted, so a bad value ends the program with one line naming the option ("--z: must lie in (0, 10]") and exit
// status 2 before a config is loaded or a run starts. The ranges themselves come from each option's meaning and are
// stated where the option is added.
//  - whole_number_in: decimal digits only, checked before conversion (CLI11 itself reads "-1" into a size_t as
//    2^64 - 1, "010" as octal 8, and clamps 2^63 to 2^63 - 1 silently).
//  - number_in: a finite decimal number in a range whose ends may be open (nan, inf and 1e999 are refused).
//  - non_empty_file_name: an empty --out or --report is an error, not "no file".
//  - trace_file_name: a non-empty name with an extension the trace writers take (.csv, .npy).
#pragma once

#include <cstdint>
#include <limits>
#include <string>

#include <CLI/CLI.hpp>

#include "foglab/core/number_range.hpp"

namespace foglab::cli {

CLI::Validator whole_number_in(std::int64_t min, std::int64_t max);
// Decimal syntax only, any value of T: for a count whose range the library function it goes to checks.
template <class T>
CLI::Validator whole_number() {
  return whole_number_in(std::numeric_limits<T>::min(), std::numeric_limits<T>::max());
}

// NumberRange: core/number_range.hpp (the library checks the same ranges with the same words).
CLI::Validator number_in(NumberRange range);

// A duration ("90", "1.5min", "20ms") or an angle ("0.5", "30deg", "2mrad") rewritten to its number in the unit
// the option's variable holds (seconds; degrees or radians), for options bound to a double: the parser's message
// names the option ("--level-time: unknown duration unit 'x' (s, ms, min, h)").
CLI::Validator duration_in_seconds();
enum class AngleUnit { kDegree, kRadian };
CLI::Validator angle_in(AngleUnit unit);

CLI::Validator non_empty_file_name();
CLI::Validator trace_file_name();

}  // namespace foglab::cli
