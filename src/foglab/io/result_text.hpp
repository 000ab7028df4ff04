// Any result with a visit() (core/result_field.hpp) as the text summary of a command: one line per field marked
// `summary`, "  <doc padded>  <value> <unit>", doubles to the field's significant digits, in visiting order. A
// nested result marked `summary` contributes its own summary lines. Empty optionals read "none". A double (or a set
// optional double) with an sd (ResultField::sd >= 0) reads "value ± sd", the sd to 2 significant digits.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <fmt/format.h>

#include "foglab/core/enum_names.hpp"
#include "foglab/core/result_field.hpp"

namespace foglab {

template <class T>
std::string summary_text(const T& result);

namespace result_text_detail {

using result_traits::IsOptional;
using result_traits::IsSequence;
using result_traits::Visitable;

template <class T>
std::string value_text(const T& value, const ResultField& f) {
  if constexpr (IsOptional<T>::value) {
    return value ? value_text(*value, f) : std::string("none");
  } else if constexpr (IsSequence<T>::value) {
    std::string s = "[";
    for (const auto& x : value) s += (s.size() > 1 ? ", " : "") + value_text(x, f);
    return s + "]";
  } else if constexpr (Visitable<T>) {
    return "\n" + summary_text(value);  // an element of an array of results
  } else if constexpr (std::is_enum_v<T>) {
    return std::string(enum_to_name(value));
  } else if constexpr (std::is_same_v<T, bool>) {
    return value ? "yes" : "no";
  } else if constexpr (std::is_floating_point_v<T>) {
    return fmt::format("{:.{}g}", f.scale * static_cast<double>(value), f.digits);
  } else if constexpr (std::is_integral_v<T>) {
    return fmt::format("{}", value);
  } else {
    return std::string(value);
  }
}

struct TextVisitor {
  std::string* out;
  template <class T>
  void operator()(std::string_view key, const T& value, const ResultField& f) {
    if (!f.summary) return;
    if constexpr (Visitable<T>) {
      *out += summary_text(value);
    } else {
      const std::string_view label = f.doc.empty() ? key : f.doc;
      std::string text = value_text(value, f);
      if constexpr (std::is_floating_point_v<T>) {
        if (f.sd >= 0.0) text += fmt::format(" ± {:.2g}", f.scale * f.sd);
      } else if constexpr (IsOptional<T>::value) {
        if constexpr (std::is_floating_point_v<typename T::value_type>) {
          if (value && f.sd >= 0.0) text += fmt::format(" ± {:.2g}", f.scale * f.sd);
        }
      }
      *out += fmt::format("  {:<30} {}{}{}\n", label, text, f.unit.empty() ? "" : " ", f.unit);
    }
  }
};

}  // namespace result_text_detail

template <class T>
std::string summary_text(const T& result) {
  std::string s;
  result_text_detail::TextVisitor v{&s};
  result.visit(v);
  return s;
}

}  // namespace foglab
