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

#include <array>
#include <optional>
#include <string_view>
#include <type_traits>
#include <vector>

#include "foglab/core/constants.hpp"

namespace foglab {

struct ResultField {
  std::string_view doc = "";   // what the value is: the text summary's label
  double scale = 1.0;          // written value = scale * stored value (doubles and arrays of doubles only)
  std::string_view unit = "";  // the unit of the written value, as printed after it in text
  bool summary = false;        // one of the lines of the text summary
  int digits = 6;              // significant digits in the text summary
  double sd = -1.0;            // >= 0: the value's standard deviation (stored units), printed "value ± sd" in text
};

// A rate stored in rad/s and written in deg/h (a rate of change in rad/s^2 written in (deg/h)/s: pass that unit).
constexpr ResultField deg_per_h(std::string_view doc, bool summary = false, int digits = 6,
                                std::string_view unit = "deg/h") {
  return {.doc = doc, .scale = kDegPerHPerRadPerS, .unit = unit, .summary = summary, .digits = digits};
}

// What the writers dispatch on: optionals, sequences (vector, array) and nested results (anything with a visit()).
namespace result_traits {

template <class T>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};
template <class T>
struct IsSequence : std::false_type {};
template <class T, class A>
struct IsSequence<std::vector<T, A>> : std::true_type {};
template <class T, std::size_t N>
struct IsSequence<std::array<T, N>> : std::true_type {};

struct Probe {
  template <class U>
  void operator()(std::string_view, const U&, const ResultField&) {}
};
template <class T>
concept Visitable = requires(const T& t, Probe& p) { t.visit(p); };

}  // namespace result_traits

}  // namespace foglab
