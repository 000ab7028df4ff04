// Decimation of the loop into output samples, shared by both engines. Over an output period of M transit times the
// gyro reports the mean feedback step as a rate, Omega_out = -(sum of s) / (M K_s) (the net ramp travel over the
// period), stamped at the period's centre, with the mean true input, the nominal injected rate (injector steps x
// Omega_LSB / M), the ramp at the period's end and the resets counted during it: ramp periods (loop/ramp.hpp's
// period(), what a reset counter reports) and every 2 pi jump of the ramp register (wraps, chatter included).
// sum_units is the period's sum of
// feedback steps as the FPGA holds it (register units, 2 pi = 2^48), the integer a gyro's processor reads (saturated
// to int64: |s| <= 2^47, so exact for periods of up to 2^16 transit times).
#pragma once

#include <cstdint>

#include "foglab/config/derived.hpp"
#include "foglab/core/phase_units.hpp"

namespace foglab {

struct OutputSample {
  double time_s = 0.0;              // centre of the output period
  double rate_rad_per_s = 0.0;      // gyro output, -(mean feedback step) / K_s
  double input_rad_per_s = 0.0;     // mean true input rate (applied + earth) over the period
  double injected_rad_per_s = 0.0;  // mean nominal injected rate: injector steps x Omega_LSB / steps
  double ramp_phase_rad = 0.0;      // R at the end of the period
  std::int64_t resets = 0;          // ramp periods completed during the period (chatter across a wrap not counted)
  std::int64_t net_resets = 0;      // the jumps with sign (+1: ramp dropped by 2 pi)
  std::int64_t sum_units = 0;       // sum of the feedback steps s over the period (register units)
  std::int64_t wraps = 0;           // every 2 pi jump of the ramp register, chatter included
};

// What one loop step did: its feedback step s_{n+1} (register units), the ramp's 2 pi jump (+1, -1 or 0) and the
// ramp period that jump completed (RampAccumulator::period: the jump, or 0 for chatter across the wrap).
struct LoopUpdate {
  std::int64_t s = 0;
  std::int64_t jump = 0;
  std::int64_t period = 0;
};

// The sums an output period takes from the loop, over a block of at most 2^11 steps: |s| <= pi = 2^47 (the rate
// register saturates), so the block's sum of s fits in 64 bits.
struct LoopTally {
  std::int64_t sum_s = 0;
  std::int64_t resets = 0;
  std::int64_t wraps = 0;
  std::int64_t net_resets = 0;
  void add(LoopUpdate u) noexcept {
    sum_s += u.s;
    resets += (u.period != 0);
    wraps += (u.jump != 0);
    net_resets += u.jump;
  }
};

struct OutputPeriod final {
  std::int64_t steps = 0;
  int128 sum_s = 0;  // register units
  double sum_input_rad_per_s = 0.0;
  std::int64_t resets = 0;
  std::int64_t wraps = 0;
  std::int64_t net_resets = 0;
  std::int64_t injected_steps = 0;  // DAC LSB

  // Adds the loop's sums (the step count is the engine's to add).
  void add(const LoopTally& t) noexcept {
    sum_s += t.sum_s;
    resets += t.resets;
    wraps += t.wraps;
    net_resets += t.net_resets;
  }
  void add(LoopUpdate u) noexcept {
    sum_s += u.s;
    resets += (u.period != 0);
    wraps += (u.jump != 0);
    net_resets += u.jump;
  }

  // Steps still to run to complete the current period of `per_output` steps (a full period when none has run).
  std::int64_t remaining(std::int64_t per_output) const { return per_output - steps % per_output; }

  // The sample of the period ending at transit time `step_now`; starts the next period.
  OutputSample take(std::int64_t step_now, const DerivedQuantities& d, double ramp_phase_rad) {
    OutputSample out;
    const double n = static_cast<double>(steps);
    out.time_s = (static_cast<double>(step_now) - 0.5 * n) * d.tau_s;
    out.rate_rad_per_s = -units_to_phase(sum_s) / (n * d.sagnac_scale_s);
    out.input_rad_per_s = sum_input_rad_per_s / n;
    out.injected_rad_per_s = static_cast<double>(injected_steps) * d.lsb_rate_rad_per_s / n;
    out.ramp_phase_rad = ramp_phase_rad;
    out.resets = resets;
    out.wraps = wraps;
    out.net_resets = net_resets;
    constexpr int128 kMax = INT64_MAX;
    out.sum_units = static_cast<std::int64_t>(sum_s > kMax ? kMax : (sum_s < -kMax ? -kMax : sum_s));
    *this = OutputPeriod{};
    return out;
  }
};

}  // namespace foglab
