// A range an option's number must lie in, and its one message: "must lie in (0, 100] deg/s". The CLI checks it as
// the option is parsed (cli/option_checks.hpp number_in); the library's argument conversions (procedures/
// *_arguments.hpp) check it again with the same words, for a front end without that parser (the Python package).
#pragma once

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "foglab/core/error.hpp"

namespace foglab {

struct NumberRange {
  double min = 0.0;
  double max = 0.0;
  bool min_open = false;
  bool max_open = false;
  const char* unit = "";  // appended to the message: "must lie in (0, 10] s"
};

inline std::string number_range_text(const NumberRange& r) {
  return fmt::format("must lie in {}{:g}, {:g}{}{}{}", r.min_open ? '(' : '[', r.min, r.max, r.max_open ? ')' : ']',
                     *r.unit ? " " : "", r.unit);
}

// Finite and within the range.
inline bool number_in_range(double v, const NumberRange& r) {
  return std::isfinite(v) && (r.min_open ? v > r.min : v >= r.min) && (r.max_open ? v < r.max : v <= r.max);
}

// InputError("<option>: must lie in ... (got '<value>')") unless `value` is in the range.
inline void check_number_in(double value, const std::string& option, const NumberRange& range) {
  if (!number_in_range(value, range)) {
    throw InputError(fmt::format("{}: {} (got '{}')", option, number_range_text(range), value));
  }
}

}  // namespace foglab
