// What a parameter struct says about each of its fields, for the visitors that load, validate and print it
// (STYLE.md point 4: one field list serves TOML loading, validation, `info` printing and later the bindings).
//
// A section struct provides
//   static constexpr std::string_view kSection = "optics";
//   template <class V> void visit(V& v) { v("coil_length_m", coil_length_m, {.doc = "coil length L", ...}); ... }
// Field types: double, std::int64_t, int, bool, std::string, and enums with an `enum_names(E)` table found by ADL.
#pragma once

#include <limits>
#include <string_view>

#include "foglab/core/enum_names.hpp"

namespace foglab {

struct FieldInfo {
  std::string_view doc;
  std::string_view unit = "";
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;  // min itself is not allowed
  bool max_open = false;
  bool required = false;
  bool is_path = false;   // a string that names a file, relative to the config file
};

}  // namespace foglab
