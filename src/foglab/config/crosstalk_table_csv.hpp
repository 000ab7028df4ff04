// Reader of a crosstalk table (SPEC.md [crosstalk] table): CSV with the header `ramp_phase_rad,error_rad`, one row
// per sample of e(R) over one ramp period [0, 2 pi). Rows are sorted by phase on return. Errors name the line.
#pragma once

#include <cstddef>
#include <string>

#include "foglab/config/gyro_config.hpp"

namespace foglab {

// The largest table read (read_bounded_file): one row per DAC code of the widest ramp (ramp_bits <= 20, 2^20 rows of
// about 40 bytes) is ~42 MB; 64 MiB holds that with room for comments.
inline constexpr std::size_t kMaxCrosstalkTableBytes = std::size_t{64} << 20;
CrosstalkTableData read_crosstalk_table_csv(const std::string& path);

}  // namespace foglab
