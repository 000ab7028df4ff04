#include "foglab/core/quantity.hpp"

#include <charconv>
#include <cmath>
#include <utility>

#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"

namespace foglab {
namespace {

// Splits "3e-5deg/s" into 3e-5 and "deg/s". The number must be finite and followed only by a suffix.
std::pair<double, std::string_view> split_number(std::string_view text, const std::string& what) {
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr == begin) {
    throw InputError(what + ": '" + std::string(text) + "' is not a number");
  }
  if (!std::isfinite(value)) throw InputError(what + ": '" + std::string(text) + "' is not finite");
  std::string_view suffix(ptr, static_cast<std::size_t>(end - ptr));
  // "0,05": a European decimal comma reads as the number 0 and a unit ",05"; say what was meant.
  if (suffix.size() > 1 && suffix.front() == ',' && suffix[1] >= '0' && suffix[1] <= '9') {
    std::string dotted(text);
    dotted[static_cast<std::size_t>(ptr - begin)] = '.';
    throw InputError(what + ": '" + std::string(text) + "': the decimal separator is '.' ('" + dotted + "')");
  }
  while (!suffix.empty() && suffix.front() == ' ') suffix.remove_prefix(1);
  return {value, suffix};
}

}  // namespace

std::optional<RateUnit> rate_unit_from_name(std::string_view name) {
  if (name == "deg/h" || name == "dph") return RateUnit::kDegPerHour;
  if (name == "deg/s" || name == "dps") return RateUnit::kDegPerSecond;
  if (name == "rad/s") return RateUnit::kRadPerSecond;
  if (name == "lsb") return RateUnit::kLsbPerTau;
  return std::nullopt;
}

std::string_view rate_unit_name(RateUnit unit) {
  switch (unit) {
    case RateUnit::kDegPerHour: return "deg/h";
    case RateUnit::kDegPerSecond: return "deg/s";
    case RateUnit::kRadPerSecond: return "rad/s";
    case RateUnit::kLsbPerTau: return "lsb";
  }
  return "?";
}

RateUnit parse_rate_unit(std::string_view text, const std::string& what) {
  if (auto u = rate_unit_from_name(text)) return *u;
  throw InputError(what + ": unknown rate unit '" + std::string(text) + "' (" + std::string(kRateUnitSpellings) + ")");
}

double RateQuantity::to_rad_per_s(double lsb_rate_rad_per_s) const {
  switch (unit) {
    case RateUnit::kDegPerHour: return deg_per_h_to_rad_per_s(value);
    case RateUnit::kDegPerSecond: return deg_per_s_to_rad_per_s(value);
    case RateUnit::kRadPerSecond: return value;
    case RateUnit::kLsbPerTau: return value * lsb_rate_rad_per_s;
  }
  return value;
}

RateQuantity parse_rate(std::string_view text, const std::string& what, RateUnit bare_unit) {
  auto [value, suffix] = split_number(text, what);
  if (suffix.empty()) return {value, bare_unit};
  if (auto u = rate_unit_from_name(suffix)) return {value, *u};
  throw InputError(what + ": unknown rate unit '" + std::string(suffix) + "' (" + std::string(kRateUnitSpellings) +
                   ")");
}

double parse_angle_deg(std::string_view text, const std::string& what) {
  auto [value, suffix] = split_number(text, what);
  if (suffix.empty() || suffix == "deg") return value;
  if (suffix == "rad") return value * kDegPerRad;
  if (suffix == "mrad") return value * 1e-3 * kDegPerRad;
  throw InputError(what + ": unknown angle unit '" + std::string(suffix) + "' (" + std::string(kAngleUnitSpellings) +
                   ")");
}

double parse_duration_s(std::string_view text, const std::string& what) {
  auto [value, suffix] = split_number(text, what);
  double scale = 0.0;
  if (suffix.empty() || suffix == "s") scale = 1.0;
  else if (suffix == "ms") scale = 1e-3;
  else if (suffix == "min") scale = 60.0;
  else if (suffix == "h") scale = 3600.0;
  else throw InputError(what + ": unknown duration unit '" + std::string(suffix) + "' (" + std::string(kDurationUnitSpellings) + ")");
  // A finite number times 60 or 3600 can overflow ("1e308h"): the result must be finite too.
  const double seconds = value * scale;
  if (!std::isfinite(seconds)) throw InputError(what + ": '" + std::string(text) + "' is too long to be a duration");
  return seconds;
}

}  // namespace foglab
