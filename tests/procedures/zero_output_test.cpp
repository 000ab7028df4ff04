// procedures/zero_output.hpp, the model-free reading of the locked interval, on synthetic records whose true interval
// is known. PHYSICS.md section 5: under an input swept at dOmega/dt the locked output is the plateau
// P = (tau / k) dOmega/dt; outside lock the output follows the input. Block i (centre t_i, width b) is inside when
// its input lies in the true interval [Omega_lo, Omega_hi]; each block's output gets white noise of sd sigma.
//
// Tolerances. The record resolves the edges to one block: the first inside block has t_a in [t_lo, t_lo + b), so
// the reading's start t_a - b/2 lies within b/2 of t_lo and its input Omega(t_a) within |dOmega/dt| b of Omega_lo
// (the same at the other end). That holds when no block at the ends is misread; the reading calls a block quiet when
// |output| <= |P| + max(4 sigma, 0.1 |P|): an inside block is misread with probability P(|z| > 4) = 6e-5, and the
// records put the outside blocks next to the edges at least 6 sigma beyond that limit (probability 1e-9).
// The plateau is the median of the run's central half, m blocks: its standard error is 1.2533 sigma / sqrt(m).
#include "foglab/procedures/zero_output.hpp"

#include <cmath>
#include <cstdint>

#include <gtest/gtest.h>

#include "foglab/core/rng.hpp"

namespace foglab {
namespace {

// 1 deg/h in rad/s.
constexpr double kDegPerH = 3.14159265358979323846 / 180.0 / 3600.0;

struct Synthetic {
  double block_s;
  std::size_t blocks;
  double start_rad_per_s;    // input at t = 0
  double sweep_rad_per_s2;   // dOmega/dt
  double lo_rad_per_s, hi_rad_per_s;  // the true locked interval
  double tau_over_k_s;       // P = (tau / k) dOmega/dt
  double sigma_rad_per_s;    // output noise per block
  bool with_resets;          // count resets outside lock
  std::uint64_t seed;

  double plateau() const { return tau_over_k_s * sweep_rad_per_s2; }
  // The time the input crosses `rate`.
  double time_of(double rate) const { return (rate - start_rad_per_s) / sweep_rad_per_s2; }
};

SweepRecord make_record(const Synthetic& s) {
  SweepRecord r;
  r.block_s = s.block_s;
  GaussianStream noise(s.seed, 0);
  for (std::size_t i = 0; i < s.blocks; ++i) {
    const double t = (static_cast<double>(i) + 0.5) * s.block_s;
    const double in = s.start_rad_per_s + s.sweep_rad_per_s2 * t;
    const bool inside = in >= s.lo_rad_per_s && in <= s.hi_rad_per_s;
    r.time_s.push_back(t);
    r.input_rad_per_s.push_back(in);
    r.output_rad_per_s.push_back((inside ? s.plateau() : in) + s.sigma_rad_per_s * noise());
    if (s.with_resets) r.resets.push_back(inside ? 0 : 2);
  }
  return r;
}

void expect_reading(const Synthetic& s, const ZeroOutputReading& z) {
  ASSERT_TRUE(z.found);
  const double slope = std::abs(s.sweep_rad_per_s2);
  EXPECT_NEAR(z.lower_rad_per_s, s.lo_rad_per_s, slope * s.block_s);
  EXPECT_NEAR(z.upper_rad_per_s, s.hi_rad_per_s, slope * s.block_s);
  const double t_lo = s.time_of(s.sweep_rad_per_s2 > 0 ? s.lo_rad_per_s : s.hi_rad_per_s);
  const double t_hi = s.time_of(s.sweep_rad_per_s2 > 0 ? s.hi_rad_per_s : s.lo_rad_per_s);
  EXPECT_NEAR(z.start_s, t_lo, 0.5 * s.block_s);
  EXPECT_NEAR(z.end_s, t_hi, 0.5 * s.block_s);
  // dOmega/dt is the least-squares slope of the input: exact for a linear input, to rounding.
  EXPECT_NEAR(z.sweep_rate_rad_per_s2 / s.sweep_rad_per_s2, 1.0, 1e-9);
  // Plateau and k: 5 standard errors of the median of the central half of the run.
  const double m = std::floor(0.5 * (t_hi - t_lo) / s.block_s);
  const double se = 1.2533 * s.sigma_rad_per_s / std::sqrt(m);
  EXPECT_NEAR(z.plateau_rad_per_s, s.plateau(), 5.0 * se);
  // k = tau (dOmega/dt) / P for any tau: a relative error delta of P makes 1 / (1 + delta) - 1 of k, at most
  // 1.1 delta for |delta| below 9% (5 se / |P| is at most 8.2% here).
  const double tau = 1e-5;
  const double k = tau / s.tau_over_k_s;
  ASSERT_LT(5.0 * se / std::abs(s.plateau()), 0.09);
  EXPECT_NEAR(k_from_plateau(z, tau) / k, 1.0, 1.1 * 5.0 * se / std::abs(s.plateau()));
  // sigma from the median |difference| of n - 1 neighbours: the MAD's relative standard error is 1.17 / sqrt(n) for
  // independent samples; neighbouring differences share a sample, so count half of them as independent. The
  // input's own step |dOmega/dt| b per block (at most sigma / 8 here) biases it by under 1%.
  const double n = static_cast<double>(s.blocks);
  EXPECT_NEAR(z.noise_rad_per_s / s.sigma_rad_per_s, 1.0, 5.0 * 1.17 * std::sqrt(2.0 / n) + 0.01);
}

// The paper's turntable (PHYSICS.md section 5): 2.0e-4 (deg/h)/s, tau / k = 67 s (plateau 0.0135 deg/h), a band
// made asymmetric, [-0.07, +0.045] deg/h, noise 0.003 deg/h per 1 s block, 2000 s of record from -0.2 deg/h.
Synthetic paper_turntable() {
  return {.block_s = 1.0, .blocks = 2000, .start_rad_per_s = -0.2 * kDegPerH, .sweep_rad_per_s2 = 2.0e-4 * kDegPerH,
          .lo_rad_per_s = -0.07 * kDegPerH, .hi_rad_per_s = 0.045 * kDegPerH, .tau_over_k_s = 67.3,
          .sigma_rad_per_s = 0.003 * kDegPerH, .with_resets = false, .seed = 1};
}

TEST(ZeroOutput, UpwardSweepReadsTheTrueIntervalAndPlateau) {
  const Synthetic s = paper_turntable();
  // Outside blocks next to the edges: |Omega| >= 0.045 deg/h; the quiet limit 0.0135 + 0.012 deg/h; 6.5 sigma apart.
  const ZeroOutputReading z = read_zero_output(make_record(s));
  expect_reading(s, z);
  EXPECT_FALSE(z.from_resets);
}

TEST(ZeroOutput, DownwardSweepWithAnotherGyroAndNoise) {
  // Sweeping down at 5e-4 (deg/h)/s from +0.3 to -0.3 deg/h in 0.5 s blocks through [-0.065, +0.08] deg/h,
  // tau / k = 20 s (plateau -0.01 deg/h), sigma = 0.002 deg/h. The quiet limit is 0.01 + 0.008 deg/h; the outside
  // blocks next to the edges read at least 0.0645 deg/h, 23 sigma beyond it. The input steps 0.125 sigma per block.
  const Synthetic s{.block_s = 0.5, .blocks = 2400, .start_rad_per_s = 0.3 * kDegPerH,
                    .sweep_rad_per_s2 = -5e-4 * kDegPerH, .lo_rad_per_s = -0.065 * kDegPerH,
                    .hi_rad_per_s = 0.08 * kDegPerH, .tau_over_k_s = 20.0, .sigma_rad_per_s = 0.002 * kDegPerH,
                    .with_resets = false, .seed = 7};
  expect_reading(s, read_zero_output(make_record(s)));
}

TEST(ZeroOutput, ResetCountsBoundTheLockedCore) {
  // With resets recorded (every outside block resets), the core is the run of blocks without one.
  Synthetic s = paper_turntable();
  s.with_resets = true;
  s.seed = 3;
  const ZeroOutputReading z = read_zero_output(make_record(s));
  expect_reading(s, z);
  EXPECT_TRUE(z.from_resets);
}

TEST(ZeroOutput, NoLockNoReading) {
  // Output = input + noise everywhere: every window's slope is the sweep's (the threshold, half of it, is 5 standard
  // errors away by the choice of the window), so no locked run is found.
  Synthetic s = paper_turntable();
  s.lo_rad_per_s = 1.0;  // an interval the input never reaches
  s.hi_rad_per_s = 2.0;
  const ZeroOutputReading z = read_zero_output(make_record(s));
  EXPECT_FALSE(z.found);
  EXPECT_EQ(k_from_plateau(z, 1e-5), 0.0);
}

}  // namespace
}  // namespace foglab
