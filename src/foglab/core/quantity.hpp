// Parsing of the quantities users type on the command line (SPEC.md "Command line"):
//   rates:     "0.11" (deg/h), "0.11deg/h", "3e-5deg/s", "5e-7rad/s", "0.01lsb" (DAC LSB per transit time)
//   durations: "600" (s), "600s", "10min", "2h", "1.5ms"
//   angles:    "30" (deg), "30deg", "0.5rad", "2mrad"
// and the rate units of log files ("deg/h", "deg/s", "rad/s", "lsb"). The number is C's ("0.05", "5e-2"): a comma
// in its place ("0,05") is refused with a message saying the decimal separator is '.'.
#pragma once

#include <charconv>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>

namespace foglab {

enum class RateUnit { kDegPerHour, kDegPerSecond, kRadPerSecond, kLsbPerTau };

// A rate as typed: a finite number and its unit. Converting "lsb" needs the gyro (Omega_LSB), so it is kept apart.
struct RateQuantity {
  double value = 0.0;
  RateUnit unit = RateUnit::kDegPerHour;
  // In rad/s; lsb_rate_rad_per_s is the rate of one DAC LSB per transit time (PHYSICS.md eq. 7).
  double to_rad_per_s(double lsb_rate_rad_per_s) const;
};

// Every spelling each parser accepts, for --help and the messages: "deg/h (dph), deg/s (dps), rad/s, lsb".
inline constexpr std::string_view kRateUnitSpellings = "deg/h (dph), deg/s (dps), rad/s, lsb";
inline constexpr std::string_view kDurationUnitSpellings = "s, ms, min, h";
inline constexpr std::string_view kAngleUnitSpellings = "deg, rad, mrad";

// Throw InputError("<what>: ...") on anything that is not a finite number with a known unit. A bare number is in
// `bare_unit` (deg/h for the rates of SPEC.md; a turntable's rate is deg/s).
RateQuantity parse_rate(std::string_view text, const std::string& what, RateUnit bare_unit = RateUnit::kDegPerHour);
double parse_duration_s(std::string_view text, const std::string& what);
double parse_angle_deg(std::string_view text, const std::string& what);
RateUnit parse_rate_unit(std::string_view text, const std::string& what);
std::optional<RateUnit> rate_unit_from_name(std::string_view name);
std::string_view rate_unit_name(RateUnit unit);

// The whole of `text` as one decimal number of type T (an optional sign, no spaces, no 0x, no octal, no inf/nan
// spelled out for integers); false otherwise, `value` then unspecified.
template <class T>
bool parse_decimal(std::string_view text, T& value) {
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;  // from_chars takes '-' only
  if (first == last || (first != text.data() && *first == '-')) return false;
  const auto [end, ec] = std::from_chars(first, last, value);
  return ec == std::errc() && end == last;
}

}  // namespace foglab
