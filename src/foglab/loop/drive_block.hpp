// The input side of a phase-domain loop for one block of transit times, shared by the phase engine and the board
// engine: the drive each step adds to the demodulated error,
//   drive_i = round((Omega(t0 + i tau) + Omega_earth) K_s 2^48 / 2 pi) + round(w_i),   w_i ~ N(0, sigma^2)
// (register units; sigma = N K_s / sqrt(tau) in register units for an ARW N), and the input rates themselves
// (rate_i = Omega(t0 + i tau) + Omega_earth, rad/s). The noise stream advances by one draw per step.
#pragma once

#include <cmath>
#include <cstdint>
#include <span>
#include <string>

#include "foglab/config/derived.hpp"
#include "foglab/config/gyro_config.hpp"
#include "foglab/core/phase_units.hpp"
#include "foglab/core/rng.hpp"
#include "foglab/stimulus/rate_source.hpp"

namespace foglab {

// The input range of a phase-domain loop. The loop settles where its feedback step cancels the input,
// s = -(phi_s + e(R)), and the rate register holds s in [-pi, pi) (a step and the same step less 2 pi look alike to
// the interferometer). With the white phase noise sigma_w per transit time on top, the loop stays unambiguous while
//   |phi_s| <= pi - max|e| - 8 sigma_w
// (a fringe slip then has P < 1.2e-15 per transit time). phi_s is the whole Sagnac phase of the input: applied
// rate, earth rate and injected rate together.
double max_input_phase_rad(double max_abs_crosstalk_rad, double noise_sigma_rad);
// The same for a gyro: max|e| over its ramp range (the phase-domain crosstalk model), sigma_w of its [noise].
double max_input_phase_rad(const GyroConfig& config);

// Throws InputError("<what> puts the input rate outside the closed loop's unambiguous range ...") when the input
// rate (rad/s: true, earth and injected rate together) is beyond max_input_phase_rad(config) / K_s. `what` names
// the option or the value the rate came from.
void check_input_rate(double input_rad_per_s, const GyroConfig& config, const std::string& what);

// Throws InputError when |phi_s| is beyond max_phi_s_rad; the message gives both as rates (K_s: the Sagnac scale).
void check_sagnac_phase(double phi_s_rad, double max_phi_s_rad, double sagnac_scale_s);

struct DriveInput {
  double tau_s = 0.0;
  double sagnac_scale_s = 0.0;
  double earth_rate_rad_per_s = 0.0;
  double noise_sigma_units = 0.0;
  double max_phase_rad = 0.0;  // max_input_phase_rad of the gyro
};

// The gyro's drive parameters: its tau and K_s, the earth-rate component of [site]/[mount] (when included) and the
// white-noise sigma of [noise] in register units per transit time.
DriveInput drive_input(const GyroConfig& config, const DerivedQuantities& derived, bool include_earth_rate);

// The drive of a block of n steps whose input is a straight line in time and noiseless (RateSource::affine):
//   drive_i = base + floor(i slope_q / 2^32),  base = round(phi_s(t0) 2^48 / 2 pi),
//             slope_q = round(2^32 (phi_s(t0 + tau) - phi_s(t0)) 2^48 / 2 pi)  (register units, 32 fractional bits)
// Both ends of the block are checked to lie in |phi_s| < pi, so the drive moves by less than 2 pi = 2^48 units
// over it: n |slope_q| < 2^81 and i slope_q fits in 128 bits. The kernel computes it per step in a 64-bit
// accumulator (AffineDrive) when n |slope_q| < 2^63, which a drive growing by less than 2^31 / n units per step
// (2.3e-8 rad per transit time for n = 2048) meets; a steeper line fills the block's drive buffer (fill()).
struct AffineLine final {
  AffineLine(double base_units, double slope_units)
      : base(std::llrint(base_units)), slope_q(static_cast<int128>(std::nearbyint(slope_units * 0x1.0p32))) {}

  bool fits_accumulator(std::int64_t steps) const {
    const int128 reach = (slope_q < 0 ? -slope_q : slope_q) * steps;
    return reach < (int128{1} << 63);
  }
  void fill(std::span<std::int64_t> drive) const {
    for (std::size_t i = 0; i < drive.size(); ++i) {
      drive[i] = base + static_cast<std::int64_t>((static_cast<int128>(i) * slope_q) >> 32);
    }
  }

  std::int64_t base;
  int128 slope_q;
};

// AffineLine's drive per step, for a block with fits_accumulator().
struct AffineDrive final {
  explicit AffineDrive(const AffineLine& line) noexcept
      : base(line.base), slope_q(static_cast<std::int64_t>(line.slope_q)) {}
  // drive_i for i = 0, 1, ... in turn (the index is the buffered drive's; here implied by the count of calls).
  std::int64_t next(std::int64_t) noexcept {
    const std::int64_t d = base + (accumulator >> 32);
    accumulator += slope_q;
    return d;
  }

  std::int64_t base;
  std::int64_t slope_q;
  std::int64_t accumulator = 0;  // i slope_q
};

// The drive of a block from the buffer fill_drive_block() filled.
struct BufferedDrive final {
  std::int64_t next(std::int64_t i) const noexcept { return units[i]; }
  const std::int64_t* units;
};

// Fills rate[i] and drive[i] for the block starting at t0 (both spans of the block's length; noise_scratch too);
// returns the sum of the input rates over the block.
double fill_drive_block(const RateSource& source, const DriveInput& in, double t0_s, GaussianStream& noise,
                        std::span<double> rate, std::span<double> noise_scratch, std::span<std::int64_t> drive);

}  // namespace foglab
