// Loading a gyro configuration from TOML (toml++). Every error is an InputError "file:line: key: message":
// TOML syntax, unknown sections or keys, wrong types, non-finite or out-of-range values, missing required keys,
// missing or malformed table files, and inconsistent combinations (validate_config).
#pragma once

#include <string>
#include <string_view>

#include "foglab/config/gyro_config.hpp"

namespace foglab {

// The largest gyro or board config read (read_bounded_file): a full config is a few kB; 1 MiB leaves room for
// comments and long tables, and keeps toml++'s whole-file parse (about 50x the text in memory) small.
inline constexpr std::size_t kMaxConfigFileBytes = std::size_t{1} << 20;

GyroConfig load_gyro_config(const std::string& path);
// The same from text; `source_name` stands for the file name in messages and relative paths resolve against
// `base_dir`.
GyroConfig parse_gyro_config(std::string_view toml_text, const std::string& source_name,
                             const std::string& base_dir = ".");
// Checks between fields (e.g. a table model needs its file). Throws InputError naming the file and key.
void validate_config(const GyroConfig& config);

}  // namespace foglab
