// The simulated-rate injector of the seed paper's generator board (PHYSICS.md section 8), firmware grade:
// header-only, integer-only, no heap, no exceptions, constexpr, so it compiles into a gyro's processor as it is.
//
// A first-order sigma-delta (Bresenham) fractional accumulator clocked once per transit time tau:
//   W     = rate word, a signed fixed-point number of DAC LSB per tau with F fractional bits (F = 32 here)
//   q     = floor(W / 2^F)                             the whole LSB part
//   a_n   = fractional accumulator, 0 <= a_n < 2^F,     a_0 = 0
//   sum   = a_n + (W mod 2^F);  carry_n = sum >= 2^F;  a_{n+1} = sum mod 2^F
//   step_n = q + carry_n                               (0 or 1 LSB for 0 <= W < 2^F; q or q+1 in general)
// Over any n consecutive taus, sum of steps = floor((a_0 + n W) / 2^F) - ..., so it differs from n W / 2^F by less
// than one LSB, and the gaps between (q+1)-steps differ by at most one tau: the m one-LSB steps of every n spread
// evenly. The equivalent rate is Omega = (W / 2^F) Omega_LSB with resolution Omega_LSB / 2^F (2.6e-9 deg/h for the
// paper's gyro); +-0.058 deg/h is 0.0053 LSB per tau.
//
// InjectorDac is the injector's own N-bit DAC register: code_{n+1} = (code_n + step_n) mod 2^N. Its output phase is
// code LSB (1 + gain_error), so its wrap is exactly 2 pi only when its gain tracks Vpi.
//
// injector_reference_code is the V_pi tracking trim of the RTL (hw/rtl/sigma_delta_injector.v): the reference code of
// the injector DAC, whose full scale is (1 + t 2^-f) times nominal for the gain loop's signed trim t with f fraction
// bits, the nominal being mid-scale 2^(R-1) of an R-bit reference DAC:
//   ref = clamp(2^(R-1) + floor(t / 2^(f-R+1)), 0, 2^R - 1) when tracking, else 2^(R-1)      (f >= R - 1)
#pragma once

#include <cstdint>

namespace foglab {

class SigmaDeltaInjector {
 public:
  static constexpr int kFractionBits = 32;
  static constexpr std::int64_t kOne = std::int64_t{1} << kFractionBits;

  constexpr SigmaDeltaInjector() noexcept = default;
  constexpr explicit SigmaDeltaInjector(std::int64_t rate_word) noexcept { set_rate_word(rate_word); }

  // Takes effect from the next step; the fractional accumulator carries over, so a profile that changes W every
  // tau still places its steps evenly.
  constexpr void set_rate_word(std::int64_t rate_word) noexcept {
    rate_word_ = rate_word;
    whole_ = rate_word >> kFractionBits;  // arithmetic shift: floor
    fraction_ = static_cast<std::uint64_t>(rate_word) & (kOne - 1);
  }
  constexpr void reset() noexcept { accumulator_ = 0; }
  // Starts the fractional accumulator at a_0 (mod 2^F) instead of 0. a_0 = 2^(F-1) (half scale) places the first
  // carry of +W and of -W equally far from tau 0, so a short pattern is symmetric in the sign of the rate; the RTL
  // (hw/rtl) resets to 0, which stays the default.
  constexpr void preload(std::uint64_t a0) noexcept { accumulator_ = a0 & static_cast<std::uint64_t>(kOne - 1); }

  // The step of this tau, in DAC LSB.
  constexpr std::int64_t step() noexcept {
    const std::uint64_t sum = accumulator_ + fraction_;
    const auto carry = static_cast<std::int64_t>(sum >> kFractionBits);
    accumulator_ = sum & static_cast<std::uint64_t>(kOne - 1);
    return whole_ + carry;
  }

  constexpr std::int64_t rate_word() const noexcept { return rate_word_; }
  constexpr std::uint64_t accumulator() const noexcept { return accumulator_; }

 private:
  std::int64_t rate_word_ = 0;
  std::int64_t whole_ = 0;
  std::uint64_t fraction_ = 0;
  std::uint64_t accumulator_ = 0;
};

// The rate word nearest to `lsb_per_tau` DAC LSB per tau (round half away from zero), saturated to +-2^30 LSB.
constexpr std::int64_t injector_rate_word(double lsb_per_tau) noexcept {
  constexpr double kLimit = 1073741824.0;  // 2^30 LSB per tau: far beyond any DAC
  if (!(lsb_per_tau == lsb_per_tau)) return 0;  // NaN
  const double x = lsb_per_tau > kLimit ? kLimit : (lsb_per_tau < -kLimit ? -kLimit : lsb_per_tau);
  const double scaled = x * static_cast<double>(SigmaDeltaInjector::kOne);
  return static_cast<std::int64_t>(scaled < 0.0 ? scaled - 0.5 : scaled + 0.5);
}

class InjectorDac {
 public:
  constexpr explicit InjectorDac(int bits) noexcept : mask_((std::uint64_t{1} << bits) - 1) {}
  constexpr void reset() noexcept { code_ = 0; }
  // Adds the step and returns the new code in [0, 2^N).
  constexpr std::uint64_t step(std::int64_t step_lsb) noexcept {
    code_ = (code_ + static_cast<std::uint64_t>(step_lsb)) & mask_;
    return code_;
  }
  constexpr std::uint64_t code() const noexcept { return code_; }

 private:
  std::uint64_t mask_;
  std::uint64_t code_ = 0;
};

constexpr std::uint64_t injector_reference_code(std::int64_t trim, bool track_vpi, int ref_bits,
                                               int trim_fraction_bits) noexcept {
  const std::int64_t nominal = std::int64_t{1} << (ref_bits - 1);
  if (!track_vpi) return static_cast<std::uint64_t>(nominal);
  const std::int64_t r = nominal + (trim >> (trim_fraction_bits - ref_bits + 1));  // arithmetic shift: floor
  const std::int64_t top = (std::int64_t{1} << ref_bits) - 1;
  return static_cast<std::uint64_t>(r < 0 ? 0 : (r > top ? top : r));
}

}  // namespace foglab
