// Name tables of enums: an enum E provides `constexpr EnumNames<E> enum_names(E)` (found by ADL), a span of
// {name, value} pairs, and config keys, CLI choices and result fields are written and read by those names.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include "foglab/core/error.hpp"

namespace foglab {

template <class E>
using EnumNames = std::span<const std::pair<std::string_view, E>>;

template <class E>
std::string_view enum_to_name(E value) {
  for (const auto& [name, v] : enum_names(E{})) {
    if (v == value) return name;
  }
  return "?";
}

// The value named `name`, or nothing when the table has no such name.
template <class E>
std::optional<E> enum_from_name(std::string_view name) {
  for (const auto& [n, v] : enum_names(E{})) {
    if (n == name) return v;
  }
  return std::nullopt;
}

// The value named `text`; InputError("<option>: '<text>' is not one of a, b, c") otherwise.
template <class E>
E parse_enum(std::string_view text, std::string_view option) {
  if (const auto v = enum_from_name<E>(text)) return *v;
  std::string names;
  for (const auto& [n, v] : enum_names(E{})) names += (names.empty() ? "" : ", ") + std::string(n);
  throw InputError(std::string(option) + ": '" + std::string(text) + "' is not one of " + names);
}

}  // namespace foglab
