// `foglab init`: a commented gyro configuration written from the section visitors (config/gyro_config.hpp), so it
// holds every key foglab reads, with its unit, meaning, default and range, and cannot drift from the loader.
//  - chen2020: the paper's gyro (Chen et al. 2020, examples/chen2020.toml): every key set, linear crosstalk
//    k = 1.6e-7 (+-0.058 deg/h).
//  - minimal: the required keys set (the paper's coil), every other key commented out at its default, no crosstalk:
//    a start for one's own gyro.
// Both read back (load_gyro_config) to their preset_config.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <utility>

#include "foglab/config/gyro_config.hpp"
#include "foglab/core/enum_names.hpp"

namespace foglab {

enum class ConfigPreset { kChen2020, kMinimal };
inline constexpr std::array kConfigPresetNames{std::pair{std::string_view("chen2020"), ConfigPreset::kChen2020},
                                               std::pair{std::string_view("minimal"), ConfigPreset::kMinimal}};
constexpr EnumNames<ConfigPreset> enum_names(ConfigPreset) { return kConfigPresetNames; }

// The values the preset's file holds.
GyroConfig preset_config(ConfigPreset preset);

// The file's text: a header saying what it is, then `name` and one table per section, each key as
// `key = value  # unit; meaning; default D; range [a, b]` (commented out where the preset leaves the default).
std::string config_template(ConfigPreset preset);

}  // namespace foglab
