// Physical constants and unit conversions. Units live in names (STYLE.md point 5): convert at the edges.
#pragma once

#include <numbers>

namespace foglab {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;
inline constexpr double kSpeedOfLight_m_per_s = 299'792'458.0;
// Sidereal rotation rate of the earth (IERS): 7.292115e-5 rad/s = 15.041 deg/h.
inline constexpr double kEarthRate_rad_per_s = 7.292115e-5;

inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;
inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;
inline constexpr double kSecondsPerHour = 3600.0;

constexpr double deg_per_h_to_rad_per_s(double x) { return x * kRadPerDeg / kSecondsPerHour; }
// 1 rad/s in deg/h; the result writers scale by it too (core/result_field.hpp), so both give the same bits.
inline constexpr double kDegPerHPerRadPerS = kDegPerRad * kSecondsPerHour;
constexpr double rad_per_s_to_deg_per_h(double x) { return x * kDegPerHPerRadPerS; }
constexpr double deg_per_s_to_rad_per_s(double x) { return x * kRadPerDeg; }
// Angle random walk: 1 deg/sqrt(h) = (pi/180) / 60 rad/sqrt(s).
constexpr double deg_per_sqrt_h_to_rad_per_sqrt_s(double x) { return x * kRadPerDeg / 60.0; }
constexpr double rad_per_sqrt_s_to_deg_per_sqrt_h(double x) { return x * kDegPerRad * 60.0; }

}  // namespace foglab
