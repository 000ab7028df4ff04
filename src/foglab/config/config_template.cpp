#include "foglab/config/config_template.hpp"

#include <cmath>
#include <type_traits>
#include <vector>

#include <fmt/format.h>

#include "foglab/config/config_toml.hpp"

namespace foglab {
namespace {

std::string range_text(const FieldInfo& info) {
  const bool low = std::isfinite(info.min);
  const bool high = std::isfinite(info.max);
  if (!low && !high) return "";
  return fmt::format("; range {}{:g}, {:g}{}", info.min_open ? '(' : '[', info.min, info.max,
                     info.max_open ? ')' : ']');
}

// Writes one key of a section: its value in the preset and what foglab's default is. A key that keeps its default
// is commented out in the minimal preset, so the file states only what the user chose.
struct TemplateWriter {
  std::string* out;
  bool comment_defaults;
  template <class T>
  void operator()(std::string_view key, T& value, const T& default_value, const FieldInfo& info) {
    const bool is_default = value == default_value;
    const std::string line = fmt::format("{}{} = {}", comment_defaults && is_default && !info.required ? "# " : "",
                                         key, toml_value(value));
    std::string note = info.unit.empty() ? std::string(info.doc) : fmt::format("{}; {}", info.unit, info.doc);
    if (info.required) note += "; required";
    else note += "; default " + toml_value(default_value);
    note += range_text(info);
    *out += fmt::format("{:<36} # {}\n", line, note);
  }
};

// Visits a section and its default-constructed twin together, field by field.
template <class S>
void write_section(S section, std::string* out, bool comment_defaults) {
  // Both visitors list the fields in the same order: the i-th field of the defaults is the i-th of the section.
  S defaults;
  std::vector<const void*> default_fields;
  std::size_t index = 0;
  auto collect = [&](std::string_view, auto& value, const FieldInfo&) { default_fields.push_back(&value); };
  defaults.visit(collect);
  TemplateWriter w{out, comment_defaults};
  auto write = [&](std::string_view key, auto& value, const FieldInfo& info) {
    using T = std::remove_reference_t<decltype(value)>;
    w(key, value, *static_cast<const T*>(default_fields[index++]), info);
  };
  section.visit(write);
}

}  // namespace

GyroConfig preset_config(ConfigPreset preset) {
  GyroConfig c;
  if (preset == ConfigPreset::kChen2020) {
    c.name = "chen2020";
    c.crosstalk.model = CrosstalkModel::kLinear;
    c.crosstalk.k = 1.6e-7;
  } else {
    c.name = "my_gyro";
  }
  return c;
}

std::string config_template(ConfigPreset preset) {
  GyroConfig c = preset_config(preset);
  const bool minimal = preset == ConfigPreset::kMinimal;
  std::string out = fmt::format(
      "# A foglab gyro configuration, written by `foglab init --preset {}`.\n"
      "# Every key foglab reads is here, one per line, with its unit, meaning, default and range (units are also in\n"
      "# the key names: _m, _nm, _deg, _hz, _s). {}\n"
      "# Check it with `foglab info FILE` (it marks the values left at their defaults), then `foglab plan FILE`.\n\n",
      enum_to_name(preset),
      minimal ? "The required keys are set (to the paper's coil: put your own);\n# a commented-out key keeps "
                "its default, shown after '='. Crosstalk is off: set [crosstalk] model and k."
              : "The values are the paper's gyro (Chen et al. 2020),\n# whose linear crosstalk k = 1.6e-7 gives a "
                "dead band of +-0.058 deg/h.");
  out += "name = " + toml_quoted(c.name) + "\n";
  c.for_each_section([&](auto& section) {
    out += fmt::format("\n[{}]\n", std::remove_reference_t<decltype(section)>::kSection);
    write_section(section, &out, minimal);
  });
  return out;
}

}  // namespace foglab
