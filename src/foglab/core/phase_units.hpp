// The fixed-point phase scale shared by every digital register of the loop, as in the FPGA:
// one register unit = 2 pi / 2^48 rad (2.2e-14 rad). The ramp register of an N-bit DAC then carries 48 - N
// fractional bits below the DAC LSB (33 for the paper's 15-bit ramp), and the rate register is an int64 of the same
// scale, so sub-LSB rates appear as 0/1-LSB dithering of the DAC code, exactly as in hardware.
#pragma once

#include <cmath>
#include <cstdint>

#include "foglab/core/constants.hpp"

namespace foglab {

__extension__ using int128 = __int128;

inline constexpr int kPhaseBits = 48;
inline constexpr std::int64_t kTwoPiUnits = std::int64_t{1} << kPhaseBits;
inline constexpr std::int64_t kPiUnits = kTwoPiUnits / 2;
inline constexpr double kUnitsPerRad = static_cast<double>(kTwoPiUnits) / kTwoPi;
inline constexpr double kRadPerUnit = kTwoPi / static_cast<double>(kTwoPiUnits);

// Rounds a phase in rad to register units. |phase| must stay far below 2^15 * 2 pi (checked by callers at the edge).
inline std::int64_t phase_to_units(double phase_rad) { return std::llrint(phase_rad * kUnitsPerRad); }
inline double units_to_phase(std::int64_t units) { return static_cast<double>(units) * kRadPerUnit; }
inline double units_to_phase(int128 units) { return static_cast<double>(units) * kRadPerUnit; }

}  // namespace foglab
