#include "foglab/cli/option_checks.hpp"

#include <cmath>
#include <functional>

#include <fmt/format.h>

#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/core/quantity.hpp"
#include "foglab/io/trace_writer.hpp"

namespace foglab::cli {
CLI::Validator whole_number_in(std::int64_t min, std::int64_t max) {
  const std::string range = fmt::format("must be a whole number in [{}, {}]", min, max);
  return CLI::Validator(
      [min, max, range](std::string& text) {
        std::int64_t v = 0;
        if (!parse_decimal(text, v) || v < min || v > max) return range + " (got '" + text + "')";
        return std::string();
      },
      fmt::format("INT in [{}, {}]", min, max));
}

CLI::Validator number_in(NumberRange r) {
  const std::string range = number_range_text(r);
  return CLI::Validator(
      [r, range](std::string& text) {
        double v = 0.0;
        const bool ok = parse_decimal(text, v) && number_in_range(v, r);
        return ok ? std::string() : range + " (got '" + text + "')";
      },
      range.substr(std::string("must lie ").size()));  // the help shows "Z:in (0, 10]"
}

namespace {

// The parser's message without its "<what>: " (CLI11 puts the option's name in front).
std::string rewritten(std::string& text, const std::function<double(const std::string&)>& parse) {
  try {
    text = fmt::format("{}", parse(text));  // the shortest form that reads back to the same double
    return std::string();
  } catch (const InputError& e) {
    const std::string message = e.what();
    return message.substr(message.find(": ") + 2);
  }
}

// A bare number is left as typed (it is in the option's own unit), so it converts bit for bit.
bool is_bare_number(const std::string& text) {
  double v = 0.0;
  return parse_decimal(text, v);
}

}  // namespace

CLI::Validator duration_in_seconds() {
  return CLI::Validator(
      [](std::string& text) {
        if (is_bare_number(text)) return std::string();
        return rewritten(text, [](const std::string& t) { return parse_duration_s(t, "duration"); });
      },
      "");
}

CLI::Validator angle_in(AngleUnit unit) {
  return CLI::Validator(
      [unit](std::string& text) {
        if (is_bare_number(text)) return std::string();
        return rewritten(text, [unit](const std::string& t) {
          const double deg = parse_angle_deg(t, "angle");
          return unit == AngleUnit::kRadian ? deg * kRadPerDeg : deg;
        });
      },
      "");
}

// No description: the option's type name already says FILE.
CLI::Validator non_empty_file_name() {
  return CLI::Validator([](std::string& v) { return v.empty() ? std::string("empty file name") : std::string(); },
                        "");
}

CLI::Validator trace_file_name() {
  return CLI::Validator(
      [](std::string& v) { return v.empty() ? std::string("empty file name") : trace_extension_problem(v); }, "");
}

}  // namespace foglab::cli
