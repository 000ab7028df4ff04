// The board engine (loop/board_engine.hpp): uncoupled axes are the phase engine bit for bit; equal taus are the
// synchronous map whatever the order of the axes; a locked coupled board sits at the stationary point of the
// slow-time system tau_i dR_i/dt = -(phi_i + sum_j k_ij R_j), R* = -K^-1 phi, whatever the taus.
#include "foglab/loop/board_engine.hpp"

#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/loop/phase_engine.hpp"
#include "foglab/plant/crosstalk.hpp"
#include "foglab/stimulus/rate_profile.hpp"
#include "../support/test_gyro.hpp"

namespace foglab {
namespace {

// Three axes with different coils (so different taus), linear self terms from the diagonal of k.
BoardConfig make_board(const Matrix3& k, std::array<double, 3> coil_m, int bits = 18) {
  BoardConfig b;
  for (std::size_t i = 0; i < 3; ++i) {
    GyroConfig c = test::linear_gyro(k[i][i], RampReset::kBipolar, bits);
    c.optics.coil_length_m = coil_m[i];
    c.noise.seed = static_cast<std::int64_t>(7 + i);
    b.axes[i] = c;
  }
  b.matrix_k = k;
  return b;
}

std::array<RateSourcePtr, 3> constant_rates(std::array<double, 3> rad_per_s) {
  return {std::make_shared<ConstantRate>(rad_per_s[0]), std::make_shared<ConstantRate>(rad_per_s[1]),
          std::make_shared<ConstantRate>(rad_per_s[2])};
}

TEST(BoardEngine, UncoupledAxesAreThePhaseEngineBitForBit) {
  const Matrix3 k{{{1e-4, 0.0, 0.0}, {0.0, 2e-4, 0.0}, {0.0, 0.0, 5e-5}}};
  BoardConfig b = make_board(k, {2200.0, 1000.0, 1500.0});
  b.axes[2].noise.arw_deg_per_sqrt_h = 0.01;  // the noise stream too
  b.axes[1].loop.ramp_reset = RampReset::kCentered;
  // Axis 0 inside its band (|phi| < 2 pi k), axis 1 outside, axis 2 noisy near its edge.
  std::array<double, 3> rates{};
  for (std::size_t i = 0; i < 3; ++i) rates[i] = (i == 1 ? 3.0 : 0.5 + 0.4 * static_cast<double>(i)) * kTwoPi * k[i][i] / derive(b.axes[i]).sagnac_scale_s;
  for (int axis = 0; axis < 3; ++axis) {
    BoardEngine board(b, constant_rates(rates));
    PhaseEngine single(b.axes[static_cast<std::size_t>(axis)],
                       std::make_shared<ConstantRate>(rates[static_cast<std::size_t>(axis)]));
    for (int n = 0; n < 30; ++n) {
      const OutputSample x = board.next_output(axis);
      const OutputSample y = single.next_output();
      ASSERT_EQ(x.rate_rad_per_s, y.rate_rad_per_s) << "axis " << axis << " sample " << n;
      ASSERT_EQ(x.resets, y.resets);
      ASSERT_EQ(x.ramp_phase_rad, y.ramp_phase_rad);
    }
    EXPECT_EQ(board.unwrapped_ramp_rad(axis), single.unwrapped_ramp_rad());
    EXPECT_EQ(board.rate_register_rad(axis), single.rate_register_rad());
    EXPECT_EQ(board.steps(axis), single.steps());
  }
}

// The paper's procedure with the injecting DAC's terms at 0 is the single-axis self-test: the target is the phase
// engine with its injector (PHYSICS.md section 8) bit for bit, with crosstalk from the feedback DAC and from the
// summed drive (the self term at c + J), whatever the other axes do.
TEST(BoardEngine, InjectionWithoutCrossTermsIsThePhaseEngineWithItsInjector) {
  Matrix3 k{{{1e-4, 0.0, 0.0}, {3e-5, 2e-4, 1e-5}, {2e-5, -1e-5, 5e-5}}};
  for (const CrosstalkSource source : {CrosstalkSource::kFeedback, CrosstalkSource::kDrive}) {
    BoardConfig b = make_board(k, {2200.0, 1000.0, 1500.0});
    b.source = source;
    for (auto& a : b.axes) a.crosstalk.source = source;
    b.axes[0].injector.gain_error = 0.01;  // the adder's gain g through the target's [injector]
    const double half = kTwoPi * 1e-4 / derive(b.axes[0]).sagnac_scale_s;
    const auto sweep = std::make_shared<SweepRate>(-2.0 * half, 2.0 * half, 4.0 * half / 3.0);
    BoardEngine board(b, constant_rates({0.0, 1e-6, -1e-6}),
                      {.include_earth_rate = false, .injection = BoardInjection{0, 1, sweep}});
    PhaseEngine single(b.axes[0], std::make_shared<ConstantRate>(0.0),
                       {.include_earth_rate = false, .injected_rate = sweep});
    // Whole blocks of 2048 transit times: the phase engine sets the injector's rate word once per block it runs.
    for (int n = 0; n < 150; ++n) {
      board.advance(0, 2048);
      single.advance(2048);
      ASSERT_EQ(board.unwrapped_ramp_rad(0), single.unwrapped_ramp_rad()) << n;
      ASSERT_EQ(board.rate_register_rad(0), single.rate_register_rad()) << n;
      ASSERT_EQ(board.total_resets(0), single.total_resets()) << n;
    }
    EXPECT_GT(board.total_resets(0), 0);  // the sweep left the band: the comparison covered lock and resets
  }
}

TEST(BoardEngine, EqualTausAreSynchronousWhateverTheOrderOfTheAxes) {
  const Matrix3 k{{{2e-4, 6e-5, -3e-5}, {-4e-5, 1.5e-4, 5e-5}, {7e-5, 2e-5, 2.5e-4}}};
  const std::array<double, 3> rates{1e-6, -2e-6, 3e-6};
  BoardConfig b = make_board(k, {1000.0, 1000.0, 1000.0});
  // The same board with axes 0 and 2 swapped: k'_ij = k_p(i)p(j).
  const std::array<std::size_t, 3> p{2, 1, 0};
  BoardConfig q = b;
  for (std::size_t i = 0; i < 3; ++i) {
    q.axes[i] = b.axes[p[i]];
    for (std::size_t j = 0; j < 3; ++j) q.matrix_k[i][j] = k[p[i]][p[j]];
  }
  BoardEngine e(b, constant_rates(rates));
  BoardEngine f(q, constant_rates({rates[2], rates[1], rates[0]}));
  e.advance(0, 60000);
  f.advance(0, 60000);
  for (int i = 0; i < 3; ++i) {
    const int j = static_cast<int>(p[static_cast<std::size_t>(i)]);
    EXPECT_EQ(e.steps(j), f.steps(i));
    EXPECT_EQ(e.unwrapped_ramp_rad(j), f.unwrapped_ramp_rad(i)) << i;
    EXPECT_EQ(e.rate_register_rad(j), f.rate_register_rad(i)) << i;
  }
}

// Locked, the three ramps solve phi + K R = 0 (the slow-time stationary point, independent of the taus and of the
// loop gain). The DAC shows floor(R / LSB), so e = K c LSB lags k R by less than one LSB per term, and the loop
// dithers c by about one code around the balance: |R_i - R*_i| stays within a few LSB; 4 LSB bounds it with margin
// for the cross terms (row sums of |k| below the diagonal, so the error maps through K^-1 with gain below 2).
void expect_stationary_point(const std::array<double, 3>& coils) {
  const Matrix3 k{{{2e-4, 6e-5, -3e-5}, {-4e-5, 1.5e-4, 5e-5}, {7e-5, 2e-5, 2.5e-4}}};
  const std::array<double, 3> r_star{1.0, -2.0, 0.5};
  const BoardConfig b = make_board(k, coils);
  std::array<double, 3> rates{};
  for (std::size_t i = 0; i < 3; ++i) {
    double phi = 0.0;
    for (std::size_t j = 0; j < 3; ++j) phi -= k[i][j] * r_star[j];
    rates[i] = phi / derive(b.axes[i]).sagnac_scale_s;
  }
  BoardEngine e(b, constant_rates(rates));
  // 40 time constants of the slowest mode (eigenvalues of K above 1e-4): 4e5 taus.
  e.advance(0, 400000);
  const double lsb = kTwoPi / std::ldexp(1.0, 18);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(e.ramp_phase_rad(i), r_star[static_cast<std::size_t>(i)], 4.0 * lsb) << "axis " << i;
    EXPECT_EQ(e.total_resets(i), 0);
  }
}

TEST(BoardEngine, LockedCoupledBoardSitsAtTheStationaryPointWithEqualTaus) {
  expect_stationary_point({1000.0, 1000.0, 1000.0});
}

TEST(BoardEngine, LockedCoupledBoardSitsAtTheStationaryPointWithAsynchronousClocks) {
  expect_stationary_point({2200.0, 1000.0, 1700.0});
}

TEST(BoardEngine, OpenLoopErrorIsTheHeldDacThroughTheMatrix) {
  const Matrix3 k{{{2e-4, 6e-5, -3e-5}, {-4e-5, 1.5e-4, 5e-5}, {7e-5, 2e-5, 2.5e-4}}};
  const BoardConfig b = make_board(k, {2200.0, 1000.0, 1700.0});
  BoardEngine e(b, constant_rates({0.0, 0.0, 0.0}),
                {.include_earth_rate = false, .injection = std::nullopt, .open_loop = true});
  const std::array<std::int64_t, 3> codes{1000, -70000, 25000};
  for (int i = 0; i < 3; ++i) e.hold_code(i, codes[static_cast<std::size_t>(i)]);
  e.clear_error_sums();
  e.advance(0, 5000);
  const double lsb = kTwoPi / std::ldexp(1.0, 18);
  for (std::size_t i = 0; i < 3; ++i) {
    double expected = 0.0;
    double tolerance = 3.0 * kTwoPi / std::ldexp(1.0, 48);  // each term rounded or floored to a register unit
    for (std::size_t j = 0; j < 3; ++j) {
      const double r = static_cast<double>(codes[j]) * lsb;
      expected += k[i][j] * r;
      // A cross term's k is held as round(k 2^48): off by at most 2^-49, times |R_j|.
      if (j != i) tolerance += std::abs(r) * 0x1.0p-49;
    }
    EXPECT_NEAR(e.mean_error_rad(static_cast<int>(i)), expected, tolerance) << i;
    EXPECT_GT(e.error_samples(static_cast<int>(i)), 0);
  }
}

TEST(BoardEngine, APairTableAddsItsCurveOfTheOtherDacsPhase) {
  // e_01(R_1) = A sin(R_1) + B as a 64-row table (interpolated linearly, periodic); k_01 = 0 in the matrix.
  Matrix3 k{{{2e-4, 0.0, 0.0}, {0.0, 1.5e-4, 0.0}, {0.0, 0.0, 2.5e-4}}};
  BoardConfig b = make_board(k, {2200.0, 1000.0, 1700.0});
  CrosstalkTableData t;
  for (int l = 0; l < 64; ++l) {
    t.ramp_phase_rad.push_back(kTwoPi * l / 64.0);
    t.error_rad.push_back(3e-5 * std::sin(kTwoPi * l / 64.0) + 1e-5);
  }
  b.pair_table[0][1] = t;
  CrosstalkParams table_model;
  table_model.model = CrosstalkModel::kTable;
  const double lsb = kTwoPi / std::ldexp(1.0, 18);
  BoardEngine e(b, constant_rates({0.0, 0.0, 0.0}),
                {.include_earth_rate = false, .injection = std::nullopt, .open_loop = true});
  for (const std::int64_t code : {-200000, -1000, 0, 777, 131071, 250000}) {
    e.hold_code(1, code);
    e.clear_error_sums();
    e.advance(0, 300);
    // Axis 0 (its own DAC at 0, so no self term) sees the table at axis 1's code; axis 2 sees nothing of it.
    const double expected = crosstalk_error_rad(table_model, t, static_cast<double>(code) * lsb);
    EXPECT_NEAR(e.mean_error_rad(0), expected, kTwoPi / std::ldexp(1.0, 48)) << code;
    EXPECT_NEAR(e.mean_error_rad(2), 0.0, 1e-15) << code;
  }
}

}  // namespace
}  // namespace foglab
