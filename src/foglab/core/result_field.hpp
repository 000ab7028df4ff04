// What a result struct says about each of its fields, for the writers that turn any result into SPEC.md's JSON, the
// text summary and the report's number table (io/result_json.hpp, io/result_text.hpp). The results' counterpart of
// config/field.hpp: one field list serves every output.
//
// A result struct (procedures/*_result.hpp) stores SI values with the unit in each member's name and provides
//   template <class V> void visit(V& v) const {
//     v("lower_deg_per_h", lower_rad_per_s, {.doc = "lower edge", .scale = kDegPerHPerRadPerS, .unit = "deg/h",
//                                            .summary = true});
//     v("fit", fit, {});  // a nested result: a JSON object
//   }
// The first argument is the binding JSON key (SPEC.md); `scale` converts the stored value to the key's unit
// (kDegPerHPerRadPerS of core/constants.hpp: rad/s to deg/h, and rad/s^2 to (deg/h)/s).
// Value types: double, integers, bool, std::string, enums with an `enum_names(E)` table found by ADL (written by
// name), std::optional<T> (null when empty), std::vector<T> and std::array<T, N> of those (arrays), and nested
// structs with a visit() of their own (objects; a vector of them is an array of objects).
#pragma once

#include <string_view>

#include "foglab/core/constants.hpp"

namespace foglab {

struct ResultField {
  std::string_view doc = "";   // what the value is: the text summary's label
  double scale = 1.0;          // written value = scale * stored value (doubles and arrays of doubles only)
  std::string_view unit = "";  // the unit of the written value, as printed after it in text
  bool summary = false;        // one of the lines of the text summary
  int digits = 6;              // significant digits in the text summary
};

}  // namespace foglab
