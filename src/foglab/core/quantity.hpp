// Parsing of the quantities users type on the command line (SPEC.md "Command line"):
//   rates:     "0.11" (deg/h), "0.11deg/h", "3e-5deg/s", "5e-7rad/s", "0.01lsb" (DAC LSB per transit time)
//   durations: "600" (s), "600s", "10min", "2h", "1.5ms"
// and the rate units of log files ("deg/h", "deg/s", "rad/s", "lsb").
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace foglab {

enum class RateUnit { kDegPerHour, kDegPerSecond, kRadPerSecond, kLsbPerTau };

// A rate as typed: a finite number and its unit. Converting "lsb" needs the gyro (Omega_LSB), so it is kept apart.
struct RateQuantity {
  double value = 0.0;
  RateUnit unit = RateUnit::kDegPerHour;
  // In rad/s; lsb_rate_rad_per_s is the rate of one DAC LSB per transit time (PHYSICS.md eq. 7).
  double to_rad_per_s(double lsb_rate_rad_per_s) const;
};

// Throw InputError("<what>: ...") on anything that is not a finite number with a known unit.
RateQuantity parse_rate(std::string_view text, const std::string& what);
double parse_duration_s(std::string_view text, const std::string& what);
RateUnit parse_rate_unit(std::string_view text, const std::string& what);
std::optional<RateUnit> rate_unit_from_name(std::string_view name);
std::string_view rate_unit_name(RateUnit unit);

}  // namespace foglab
