// The board procedures (procedures/board_procedure.hpp): the open-loop characterisation recovers the 3x3 matrix
// within its statistical uncertainty; the seed paper's inter-axis procedure reads the target's SELF term, with the
// injector's inter-axis term only shifting the band by -k_tj J / K_s, J in [0, 2 pi).
#include "foglab/procedures/board_procedure.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "../support/test_gyro.hpp"

namespace foglab {
namespace {

// Three axes of the paper's kind with different coils; k scaled up (tau / k of about a second) for short runs.
BoardConfig make_board(const Matrix3& k, double arw_deg_per_sqrt_h) {
  BoardConfig b;
  const std::array<double, 3> coil_m{2200.0, 1800.0, 1400.0};
  for (std::size_t i = 0; i < 3; ++i) {
    GyroConfig c = test::linear_gyro(k[i][i], RampReset::kBipolar, 15);
    if (k[i][i] == 0.0) c.crosstalk.model = CrosstalkModel::kNone;
    c.optics.coil_length_m = coil_m[i];
    c.noise.arw_deg_per_sqrt_h = arw_deg_per_sqrt_h;
    c.noise.seed = static_cast<std::int64_t>(11 + i);
    c.mount.axis_azimuth_deg = 90.0;  // level, east: no earth rate
    b.axes[i] = c;
  }
  b.matrix_k = k;
  return b;
}

const Matrix3 kBoardK{{{1.6e-5, 5.0e-6, -3.0e-6}, {4.0e-6, 2.0e-5, 2.0e-6}, {6.0e-6, -4.0e-6, 1.2e-5}}};

// The criterion (each term within 10%, or 5% of the largest), and the fit's own sd: the estimate must lie
// within 4 sd of the truth (a 4-sigma band: the fit is linear in Gaussian level means, so its error is Gaussian).
void expect_recovered(const BoardCharacterization& c, const Matrix3& k, bool check_sd) {
  double largest = 0.0;
  for (const auto& row : k)
    for (double x : row) largest = std::max(largest, std::abs(x));
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      const double err = std::abs(c.k_estimate[i][j] - k[i][j]);
      EXPECT_TRUE(err <= 0.1 * std::abs(k[i][j]) || err <= 0.05 * largest)
          << "k[" << i << "][" << j << "] = " << c.k_estimate[i][j] << " for " << k[i][j];
      if (check_sd) {
        EXPECT_LE(err, 4.0 * c.k_sd[i][j]) << i << j;
      }
    }
  }
}

TEST(BoardProcedure, OpenLoopRecoversTheMatrixWithoutNoiseToTheDacQuantisation) {
  const BoardCharacterization c = characterize_board(make_board(kBoardK, 0.0), {.levels = 9, .level_time_s = 1e-3});
  // Noise-free, the level means are exact but for register rounding (1e-14 rad): the slopes agree to 1e-6.
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) EXPECT_NEAR(c.k_estimate[i][j], kBoardK[i][j], 1e-6 * std::abs(kBoardK[i][j]));
  EXPECT_NEAR(c.gyro_time_s, 27e-3, 1e-4);  // 3 DACs x 9 levels x 1 ms
}

TEST(BoardProcedure, OpenLoopRecoversTheMatrixUnderNoiseWithinItsStatistics) {
  // ARW 0.0005 deg/sqrt(h), 1 s per level: sd(k) about 4e-8 (2% of the smallest term), far inside the criterion.
  const BoardCharacterization c = characterize_board(make_board(kBoardK, 0.0005), {.levels = 9, .level_time_s = 1.0});
  expect_recovered(c, kBoardK, true);
  // The sd the header's formula predicts, N K_s / sqrt(T S_xx), for axis 0 (K_s of 2200 m).
  const double ks = derive(make_board(kBoardK, 0.0).axes[0]).sagnac_scale_s;
  double sxx = 0.0;
  for (double r : c.level_rad[0]) sxx += r * r;  // the levels are symmetric about 0 (to one LSB)
  const double predicted = deg_per_sqrt_h_to_rad_per_sqrt_s(0.0005) * ks / std::sqrt(c.level_time_s * sxx);
  // The residual-based sd is a chi estimate with 7 degrees of freedom: within a factor 2 at 99.9%.
  EXPECT_GT(c.k_sd[0][0], 0.5 * predicted);
  EXPECT_LT(c.k_sd[0][0], 2.0 * predicted);
}

// The paper's procedure on axis 0 with axis `injector`'s DAC: a sweep over +-2.5 self half-widths in 200 s,
// slow against tau / k (plateau (tau / k) dOmega/dt = 1.7% of the half-width).
InterAxisResult paper_run(const BoardConfig& b, int injector) {
  const DerivedQuantities d = derive(b.axes[0]);
  const double half = kTwoPi * 1.6e-5 / d.sagnac_scale_s;
  DeadbandOptions o;
  o.from_rad_per_s = -2.5 * half;
  o.to_rad_per_s = 2.5 * half;
  o.sweep_rate_rad_per_s2 = 5.0 * half / 200.0;
  return run_inter_axis(b, 0, injector, o);
}

TEST(BoardProcedure, PapersProcedureWithoutInterAxisTermsReadsTheSelfBand) {
  Matrix3 k{};
  for (std::size_t i = 0; i < 3; ++i) k[i][i] = kBoardK[i][i];
  const InterAxisResult r = paper_run(make_board(k, 0.0), 1);
  ASSERT_TRUE(r.self_band_exists);
  // The single-axis procedure's fit finds static edges to well under 1% noise-free (tests/cli/deadband_test.cpp).
  const double half = 0.5 * (r.self_band_rad_per_s.upper_rad - r.self_band_rad_per_s.lower_rad);
  EXPECT_EQ(r.deadband.source, BandSource::kFit);
  EXPECT_NEAR(r.deadband.lower_rad_per_s, r.self_band_rad_per_s.lower_rad, 0.01 * half);
  EXPECT_NEAR(r.deadband.upper_rad_per_s, r.self_band_rad_per_s.upper_rad, 0.01 * half);
}

// A negative self term (every beta > 0 board's) on a wrap axis: the board's procedure reads the k < 0 closed form
// [0, 2 pi m / K_s] (loop/lock_theory.hpp), to the single-axis k < 0 fit's tolerances
// (tests/procedures/negative_k_deadband_test.cpp): the exit edge (the upper one of this rising sweep) to 2 m / K of the
// half width plus a block's sweep, the entry edge to four times that.
TEST(BoardProcedure, PapersProcedureReadsANegativeSelfTermsBand) {
  Matrix3 k{};
  for (std::size_t i = 0; i < 3; ++i) k[i][i] = kBoardK[i][i];
  k[0][0] = -kBoardK[0][0];
  BoardConfig b = make_board(k, 0.0);
  b.axes[0].loop.ramp_reset = RampReset::kWrap;
  const InterAxisResult r = paper_run(b, 1);
  ASSERT_TRUE(r.self_band_exists);
  const double m = kBoardK[0][0];
  const double ks = derive(b.axes[0]).sagnac_scale_s;
  EXPECT_NEAR(r.self_band_rad_per_s.lower_rad, 0.0, 1e-15);
  EXPECT_NEAR(r.self_band_rad_per_s.upper_rad, kTwoPi * m / ks, 1e-9 * kTwoPi * m / ks);
  ASSERT_EQ(r.deadband.source, BandSource::kFit) << r.deadband.fit_failure;
  const double half = 0.5 * (r.self_band_rad_per_s.upper_rad - r.self_band_rad_per_s.lower_rad);
  const double exit_tol =
      2.0 * m / b.axes[0].loop.gain * half + r.deadband.options.sweep_rate_rad_per_s2 * r.deadband.record.block_s;
  EXPECT_NEAR(r.deadband.lower_rad_per_s, r.self_band_rad_per_s.lower_rad, 4.0 * exit_tol);
  EXPECT_NEAR(r.deadband.upper_rad_per_s, r.self_band_rad_per_s.upper_rad, exit_tol);
  EXPECT_LT(r.deadband.k_estimate, 0.0);
}

TEST(BoardProcedure, PapersProcedureMeasuresTheSelfTermShiftedByTheInjectorsTerm) {
  for (int injector : {1, 2}) {
    const BoardConfig b = make_board(kBoardK, 0.0);
    const InterAxisResult r = paper_run(b, injector);
    const double ks = derive(b.axes[0]).sagnac_scale_s;
    const double k_tj = kBoardK[0][static_cast<std::size_t>(injector)];
    const double self_half = 0.5 * (r.self_band_rad_per_s.upper_rad - r.self_band_rad_per_s.lower_rad);
    const double half = 0.5 * (r.deadband.upper_rad_per_s - r.deadband.lower_rad_per_s);
    const double centre = 0.5 * (r.deadband.upper_rad_per_s + r.deadband.lower_rad_per_s);
    // Each edge moves by -k_tj J / K_s with J in [0, 2 pi) at that edge, plus the third DAC's mean term: the
    // half-width differs from the self term's by at most pi |k_tj| / K_s, the centre lies in the shift range
    // around the third axis's shift. 1% of the half-width on top: the fit's accuracy, as above.
    const double fit = 0.01 * self_half;
    EXPECT_NEAR(half, self_half, kPi * std::abs(k_tj) / ks + fit) << injector;
    EXPECT_GE(centre, r.shift_lo_rad_per_s + r.third_axis_shift_rad_per_s - fit) << injector;
    EXPECT_LE(centre, r.shift_hi_rad_per_s + r.third_axis_shift_rad_per_s + fit) << injector;
    // Each edge on its own: the self band's edge moved by -k_tj J_edge / K_s and the third axis's term.
    const double third = r.third_axis_shift_rad_per_s;
    EXPECT_GE(r.deadband.lower_rad_per_s, r.self_band_rad_per_s.lower_rad + r.shift_lo_rad_per_s + third - fit);
    EXPECT_LE(r.deadband.lower_rad_per_s, r.self_band_rad_per_s.lower_rad + r.shift_hi_rad_per_s + third + fit);
    EXPECT_GE(r.deadband.upper_rad_per_s, r.self_band_rad_per_s.upper_rad + r.shift_lo_rad_per_s + third - fit);
    EXPECT_LE(r.deadband.upper_rad_per_s, r.self_band_rad_per_s.upper_rad + r.shift_hi_rad_per_s + third + fit);
    // So the band says k_tt, not k_tj: the inter-axis term (30% of k_tt here) would be a band 70% narrower.
    EXPECT_GT(half, 0.5 * self_half) << injector;
  }
}

TEST(BoardProcedure, PapersProcedureWithoutSelfTermShowsOnlyTheInjectorsBias) {
  // No self term on axis 0, a large term from axis 1's DAC: the staircase J is not in axis 0's loop, so it cannot
  // lock it. The ramp travels phi + k_01 J per tau, so the output is the input plus the bias k_01 J / K_s, whose
  // mean over whole wraps of J is pi k_01 / K_s: no band of the term's size 2 pi k_01 / K_s appears.
  Matrix3 k = kBoardK;
  k[0][0] = 0.0;
  k[0][1] = 2.0e-5;
  k[0][2] = 0.0;
  const BoardConfig b = make_board(k, 0.0);
  const InterAxisResult r = paper_run(b, 1);
  EXPECT_FALSE(r.self_band_exists);
  const DerivedQuantities d = derive(b.axes[0]);
  const SweepRecord& rec = r.deadband.record;
  double bias = 0.0;
  for (std::size_t i = 0; i < rec.size(); ++i) {
    bias += (rec.output_rad_per_s[i] - rec.input_rad_per_s[i]) / static_cast<double>(rec.size());
  }
  const double amplitude = kTwoPi * k[0][1] / d.sagnac_scale_s;
  // J is uniform over each whole wrap; the partial wraps (at both ends and the slow one around zero injection, each
  // at most t_w = sqrt(4 pi tau / (K_s a)) long for the sweep rate a) move the mean by at most amplitude 3 t_w / T.
  const double duration = static_cast<double>(rec.size()) * rec.block_s;
  const double a = 5.0 * (kTwoPi * 1.6e-5 / d.sagnac_scale_s) / 200.0;
  const double t_wrap = std::sqrt(4.0 * kPi * d.tau_s / (d.sagnac_scale_s * a));
  EXPECT_NEAR(bias, 0.5 * amplitude, amplitude * 3.0 * t_wrap / duration);
  // No lock: the record never holds the output still across the term's band.
  const double width = r.deadband.upper_rad_per_s - r.deadband.lower_rad_per_s;
  EXPECT_LT(width, 0.5 * amplitude) << enum_to_name(r.deadband.source);
}

}  // namespace
}  // namespace foglab
