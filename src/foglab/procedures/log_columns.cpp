#include "foglab/procedures/log_columns.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <utility>

#include <fmt/format.h>

#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"

namespace foglab {
namespace {

constexpr std::string_view kKnownUnits =
    "rates deg/h dph deg_per_h deg/s dps deg_per_s rad/s rad_per_s lsb; times s ms us min h; angles deg rad";

// Unit spellings to a canonical name and its kind.
enum class Kind { kRate, kTime, kAngle };
struct Unit {
  std::string_view spelling;
  Kind kind;
  double factor;             // to deg/h, s or deg; lsb: 0 (the gyro's)
  std::string_view written;  // as messages write it
};
constexpr std::array kUnits{
    Unit{"deg/h", Kind::kRate, 1.0, "deg/h"},
    Unit{"dph", Kind::kRate, 1.0, "deg/h"},
    Unit{"deg_per_h", Kind::kRate, 1.0, "deg/h"},
    Unit{"deg/s", Kind::kRate, 3600.0, "deg/s"},
    Unit{"dps", Kind::kRate, 3600.0, "deg/s"},
    Unit{"deg_per_s", Kind::kRate, 3600.0, "deg/s"},
    Unit{"rad/s", Kind::kRate, kDegPerRad * 3600.0, "rad/s"},
    Unit{"rad_per_s", Kind::kRate, kDegPerRad * 3600.0, "rad/s"},
    Unit{"lsb", Kind::kRate, 0.0, "lsb"},
    Unit{"s", Kind::kTime, 1.0, "s"},
    Unit{"ms", Kind::kTime, 1e-3, "ms"},
    Unit{"us", Kind::kTime, 1e-6, "us"},
    Unit{"min", Kind::kTime, 60.0, "min"},
    Unit{"h", Kind::kTime, 3600.0, "h"},
    Unit{"deg", Kind::kAngle, 1.0, "deg"},
    Unit{"rad", Kind::kAngle, kDegPerRad, "rad"}};

const Unit* find_unit(std::string_view u) {
  for (const Unit& x : kUnits) {
    if (x.spelling == u) return &x;
  }
  return nullptr;
}

std::string lower_trimmed(std::string_view s) {
  std::string out;
  for (char ch : s) out += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  const auto a = out.find_first_not_of(" \t");
  const auto b = out.find_last_not_of(" \t");
  return a == std::string::npos ? std::string() : out.substr(a, b - a + 1);
}

ColumnRole role_of(std::string_view base) {
  static constexpr std::array<std::pair<std::string_view, ColumnRole>, 19> kRoles{{
      {"t", ColumnRole::kTime},           {"time", ColumnRole::kTime},        {"timestamp", ColumnRole::kTime},
      {"rate", ColumnRole::kOutput},      {"output", ColumnRole::kOutput},    {"out", ColumnRole::kOutput},
      {"omega", ColumnRole::kOutput},     {"gyro", ColumnRole::kOutput},      {"measured", ColumnRole::kOutput},
      {"applied", ColumnRole::kApplied},  {"input", ColumnRole::kApplied},    {"reference", ColumnRole::kApplied},
      {"ref", ColumnRole::kApplied},      {"injected", ColumnRole::kApplied}, {"table_angle", ColumnRole::kAngle},
      {"angle", ColumnRole::kAngle},      {"azimuth", ColumnRole::kAngle},    {"table_azimuth", ColumnRole::kAngle},
      {"resets", ColumnRole::kResets}}};
  for (const auto& [name, role] : kRoles) {
    if (name == base) return role;
  }
  return ColumnRole::kOther;
}

std::string unit_error(std::string_view column, const std::string& path, std::string_view unit, std::string_view want) {
  return fmt::format("{}: column '{}': unit '{}' is not {} ({})", path, column, unit, want, kKnownUnits);
}

}  // namespace

std::string_view written_unit(std::string_view unit) {
  const Unit* u = find_unit(unit);
  return u ? u->written : unit;
}

ColumnName parse_column_name(std::string_view name, const std::string& path) {
  ColumnName c;
  const std::string s = lower_trimmed(name);
  const auto open = s.find_first_of("[(");
  if (open != std::string::npos && (s.back() == ']' || s.back() == ')')) {
    c.base = lower_trimmed(s.substr(0, open));
    c.unit = lower_trimmed(s.substr(open + 1, s.size() - open - 2));
    if (!find_unit(c.unit)) {
      throw InputError(fmt::format("{}: column '{}': unknown unit '{}' ({})", path, name, c.unit, kKnownUnits));
    }
  } else {
    c.base = s;
    // The longest unit spelling that ends the name after an underscore.
    std::size_t best = 0;
    for (const Unit& u : kUnits) {
      const std::size_t n = u.spelling.size() + 1;
      if (s.size() > n && n > best && s[s.size() - n] == '_' && s.compare(s.size() - n + 1, n - 1, u.spelling) == 0) {
        best = n;
      }
    }
    if (best > 0) {
      c.base = s.substr(0, s.size() - best);
      c.unit = s.substr(s.size() - best + 1);
    }
  }
  c.role = role_of(c.base);
  return c;
}

std::optional<double> rate_factor_of(const ColumnName& c, std::string_view column, const std::string& path,
                                     double lsb_to_deg_per_h) {
  if (c.unit.empty()) return std::nullopt;
  const Unit* u = find_unit(c.unit);
  if (!u || u->kind != Kind::kRate) throw InputError(unit_error(column, path, c.unit, "a rate unit"));
  if (u->factor > 0.0) return u->factor;
  if (!(lsb_to_deg_per_h > 0.0)) {
    throw InputError(fmt::format("{}: column '{}' is in LSB: needs --gyro GYRO.toml for the rate of one LSB", path,
                                 column));
  }
  return lsb_to_deg_per_h;
}

std::optional<double> time_factor_of(const ColumnName& c, std::string_view column, const std::string& path) {
  if (c.unit.empty()) return std::nullopt;
  const Unit* u = find_unit(c.unit);
  if (!u || u->kind != Kind::kTime) throw InputError(unit_error(column, path, c.unit, "a time unit"));
  return u->factor;
}

std::optional<double> angle_factor_of(const ColumnName& c, std::string_view column, const std::string& path) {
  if (c.unit.empty()) return std::nullopt;
  const Unit* u = find_unit(c.unit);
  if (!u || u->kind != Kind::kAngle) throw InputError(unit_error(column, path, c.unit, "an angle unit"));
  return u->factor;
}

}  // namespace foglab
