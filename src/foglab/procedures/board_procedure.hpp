// The procedures of a three-axis board (issue 6), on the board engine (loop/board_engine.hpp).
//
// Open-loop characterisation (characterize_board): every loop open; one DAC at a time, axis j's, is frozen at L
// levels R_j,l spread over its architecture's range (the others hold code 0), and every axis i averages its
// demodulated error e_i over T per level. e_i = c_i + k_ij R_j (c_i: its input rate, earth included, and the
// terms of the DACs at 0), so the least-squares slope of e_i against R_j is k_ij, for all nine (i, j):
//   k_ij = sum_l (R_l - mean R)(e_il - mean e_i) / S_xx,   S_xx = sum_l (R_l - mean R)^2,
//   sd(k_ij) = s_i / sqrt(S_xx),  s_i^2 = sum_l residual_l^2 / (L - 2)
// For a nonlinear self term (sine, table) k_ii is the best straight line through e_ii(R), and its sd shows the
// misfit. White noise of ARW N (rad/sqrt(s)) leaves on each level's mean N K_s / sqrt(T), so
//   sd(k_ij) = N K_s / sqrt(T S_xx) ~ N K_s sqrt(12) / (range sqrt(L T))   (range: 4 pi bipolar, 2 pi otherwise);
// the default level time aims at sd(k) = 1% of the smallest configured nonzero |k_ij| (from 1 ms to 60 s a level).
//
// The seed paper's inter-axis procedure (run_inter_axis, its section 3 and Fig. 5): axis `injector`'s DAC and
// driver produce the simulated-rate staircase J for axis `target` (sweeping the injected rate through zero as the
// single-axis self-test does, procedures/deadband_procedure.hpp, whose analysis it reuses); the third axis keeps
// its loop closed. In the slow-time limit the target obeys
//   tau dR/dt = -(phi_s + phi_inj + e_tt(R) + k_tj J(t) + k_tl R_l(t)),   J(t) = phi_inj t / tau  (mod 2 pi)
// so it locks on its OWN term e_tt: the zero-output band has the self term's width (k_tt: self-crosstalk), while
// the injector's term k_tj J is a bias the staircase's own ramp sweeps over [0, 2 pi k_tj): it shifts the band by
// -k_tj J_exit / K_s (between 0 and -2 pi k_tj / K_s; -pi k_tj / K_s on average) and, inside the band, moves the
// locked ramp at (k_tj / k_tt) phi_inj per tau, an output of (k_tj / k_tt) Omega_inj. A board with k_tt = 0 shows
// no band at all, whatever k_tj. docs/board.md says more.
#pragma once

#include <vector>

#include "foglab/config/board_config.hpp"
#include "foglab/loop/board_engine.hpp"
#include "foglab/loop/lock_theory.hpp"
#include "foglab/procedures/deadband_procedure.hpp"

namespace foglab {

// One axis of a running board as an engine of its own, for the sweep recorder (record_sweep); it keeps the mean
// DAC phase of a watched axis over the outputs it took.
class BoardAxisView {
 public:
  BoardAxisView(BoardEngine& engine, int axis, int watched) : engine_(engine), axis_(axis), watched_(watched) {}
  const DerivedQuantities& derived() const { return engine_.derived(axis_); }
  OutputSample next_output() {
    const OutputSample s = engine_.next_output(axis_);
    watched_sum_rad_ += engine_.dac_phase_rad(watched_);
    ++outputs_;
    return s;
  }
  double watched_mean_dac_rad() const { return outputs_ > 0 ? watched_sum_rad_ / static_cast<double>(outputs_) : 0.0; }

 private:
  BoardEngine& engine_;
  int axis_;
  int watched_;
  double watched_sum_rad_ = 0.0;
  std::int64_t outputs_ = 0;
};

struct BoardCharacterizeOptions {
  int levels = 9;
  double level_time_s = 0.0;  // 0: from the noise (see above)
};

struct BoardCharacterization {
  Matrix3 k_estimate{};
  Matrix3 k_sd{};
  int levels = 0;
  double level_time_s = 0.0;
  double gyro_time_s = 0.0;
  // Per frozen axis j: the levels R_j,l (rad) and, per axis i, the mean errors e_il (rad).
  std::array<std::vector<double>, kBoardAxes> level_rad;
  std::array<std::array<std::vector<double>, kBoardAxes>, kBoardAxes> error_rad;  // [j][i][l]
};

BoardCharacterization characterize_board(const BoardConfig& board, const BoardCharacterizeOptions& options);

struct InterAxisResult {
  int target = 0;
  int injector = 1;
  DeadbandResult deadband;       // the target's band as the single-axis analysis reads it (input: true + injected)
  PhaseInterval self_band_rad_per_s;  // closed form of the target's self term alone
  bool self_band_exists = false;
  double shift_lo_rad_per_s = 0.0;    // the range of the band's shift by k_tj J, J in [0, 2 pi)
  double shift_hi_rad_per_s = 0.0;
  double third_axis_shift_rad_per_s = 0.0;  // -k_tl <R_l> / K_s, <R_l> the third DAC's mean over the sweep
};

// options: the injected sweep as for `deadband --method injected` (zeros: the defaults for the target's config).
InterAxisResult run_inter_axis(const BoardConfig& board, int target, int injector, const DeadbandOptions& options);

}  // namespace foglab
