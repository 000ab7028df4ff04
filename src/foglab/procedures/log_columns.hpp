// What a log's column names say (SPEC.md "Log files"): the column's role and unit, as DAQ software writes them.
// A name is "<base><unit>" with the unit as a suffix "_<unit>" (time_s, rate_deg_per_h, injected_lsb,
// table_angle_deg), in brackets "<base> [<unit>]" or in parentheses "<base> (<unit>)" (t [s], rate [dph],
// applied (deg/s)); case and surrounding blanks do not matter. Units:
//   rates  deg/h dph deg_per_h, deg/s dps deg_per_s, rad/s rad_per_s, lsb (needs the gyro's LSB: --gyro)
//   times  s, ms, us, min, h          angles  deg, rad
// (a rate column's unit holds unless --units is given: procedures/rate_log.hpp).
// A bracketed unit that is none of these is an error naming the column and the unit. Roles by base name:
//   time: t, time, timestamp;  output: rate, output, out, omega, gyro, measured;
//   applied: applied, input, reference, ref, injected;  table angle: table_angle, angle, azimuth, table_azimuth;
//   resets: resets.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace foglab {

enum class ColumnRole { kTime, kOutput, kApplied, kAngle, kResets, kOther };

struct ColumnName {
  std::string base;  // lower case, without the unit
  std::string unit;  // as written ("" when none)
  ColumnRole role = ColumnRole::kOther;
};

// InputError "path: column 'name': unknown unit 'u' (...)" for a bracketed unit none of the lists above knows.
ColumnName parse_column_name(std::string_view name, const std::string& path);

// Factors to deg/h, s and deg for a unit ("" : nullopt, the caller's default); InputError naming the column when the
// unit is not of that kind. lsb_to_deg_per_h: the gyro's LSB (0: none given, so lsb is an error saying --gyro).
std::optional<double> rate_factor_of(const ColumnName& c, std::string_view column, const std::string& path,
                                     double lsb_to_deg_per_h);
std::optional<double> time_factor_of(const ColumnName& c, std::string_view column, const std::string& path);
// A unit as messages write it (dph, deg_per_h: deg/h).
std::string_view written_unit(std::string_view unit);
std::optional<double> angle_factor_of(const ColumnName& c, std::string_view column, const std::string& path);

}  // namespace foglab
