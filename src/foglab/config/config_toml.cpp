#include "foglab/config/config_toml.hpp"

#include <cstdint>
#include <type_traits>

#include <fmt/format.h>

#include "foglab/core/enum_names.hpp"

namespace foglab {
namespace {

struct TomlWriter {
  std::string* out;
  template <class T>
  void operator()(std::string_view key, T& value, const FieldInfo&) {
    *out += fmt::format("{} = {}\n", key, toml_value(value));
  }
};

}  // namespace

std::string toml_quoted(std::string_view text) {
  std::string s = "\"";
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      s += '\\';
      s += ch;
    } else if (c < 0x20 || c == 0x7f) {
      s += fmt::format("\\u{:04X}", c);
    } else {
      s += ch;
    }
  }
  return s + "\"";
}

std::string toml_float(double x) {
  std::string s = fmt::format("{}", x);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // "2200" would read as an integer
  return s;
}

std::string config_to_toml(const GyroConfig& config) {
  GyroConfig copy = config;  // the section visitors take their fields by reference (nothing is written)
  std::string out = "name = " + toml_quoted(copy.name) + "\n";
  copy.for_each_section([&](auto& section) {
    out += fmt::format("\n[{}]\n", std::remove_reference_t<decltype(section)>::kSection);
    TomlWriter w{&out};
    section.visit(w);
  });
  return out;
}

}  // namespace foglab
