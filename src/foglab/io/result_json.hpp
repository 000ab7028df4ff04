// Any result with a visit() (core/result_field.hpp) as the JSON object of SPEC.md: keys in visiting order, values
// scaled to their keys' units, enums by name, empty optionals as null. The one writer of every command's --json
// (and of the Python package's to_dict()).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

#include "foglab/core/enum_names.hpp"
#include "foglab/core/result_field.hpp"

namespace foglab {

template <class T>
nlohmann::ordered_json to_json(const T& result);

namespace result_json_detail {

using result_traits::IsOptional;
using result_traits::IsSequence;
using result_traits::Visitable;

template <class T>
nlohmann::ordered_json value_json(const T& value, double scale) {
  if constexpr (IsOptional<T>::value) {
    if (!value) return nullptr;
    return value_json(*value, scale);
  } else if constexpr (IsSequence<T>::value) {
    nlohmann::ordered_json a = nlohmann::ordered_json::array();
    for (const auto& x : value) a.push_back(value_json(x, scale));
    return a;
  } else if constexpr (Visitable<T>) {
    return to_json(value);
  } else if constexpr (std::is_enum_v<T>) {
    return std::string(enum_to_name(value));
  } else if constexpr (std::is_same_v<T, bool>) {
    return value;
  } else if constexpr (std::is_floating_point_v<T>) {
    return scale * static_cast<double>(value);
  } else if constexpr (std::is_integral_v<T>) {
    return value;
  } else {
    return std::string(value);
  }
}

struct JsonVisitor {
  nlohmann::ordered_json* out;
  template <class T>
  void operator()(std::string_view key, const T& value, const ResultField& field) {
    (*out)[std::string(key)] = value_json(value, field.scale);
  }
};

}  // namespace result_json_detail

template <class T>
nlohmann::ordered_json to_json(const T& result) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  result_json_detail::JsonVisitor v{&j};
  result.visit(v);
  return j;
}

}  // namespace foglab
