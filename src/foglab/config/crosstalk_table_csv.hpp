// Reader of a crosstalk table (SPEC.md [crosstalk] table): CSV with the header `ramp_phase_rad,error_rad`, one row
// per sample of e(R) over one ramp period [0, 2 pi). Rows are sorted by phase on return. Errors name the line.
#pragma once

#include <string>

#include "foglab/config/gyro_config.hpp"

namespace foglab {

CrosstalkTableData read_crosstalk_table_csv(const std::string& path);

}  // namespace foglab
