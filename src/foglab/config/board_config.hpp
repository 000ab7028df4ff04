// A three-axis board (issue 6): three gyro loops on one detection board, whose DACs couple into every axis's
// detection chain. The board file (TOML):
//   name = "imu"                                     optional
//   axes = ["x.toml", "y.toml", "z.toml"]            gyro configs, paths relative to the board file
//   [crosstalk]
//   matrix_k = [[k00, k01, k02], [k10, ...], [...]]  rad/rad: e_i = sum_j k_ij R_j (R_j axis j's DAC ramp phase)
//   source = "feedback"                              optional; "feedback" | "drive", as for one axis
//   [[crosstalk.pair]]                               optional, any number: a nonlinear inter-axis term
//   axis = 0                                         the axis whose error it adds to (i)
//   dac = 1                                          the axis whose DAC ramp phase it depends on (j != i)
//   table = "x_from_y.csv"                           e_ij(R_j): CSV ramp_phase_rad,error_rad over one ramp period
//                                                    [0, 2 pi), interpolated and periodic, as a single-axis table
// A pair with a table has k_ij = 0 in matrix_k (one description of the term, not two).
// The self term k_ii is axis i's own [crosstalk] (PHYSICS.md section 4); the diagonal must agree with it:
//   axis model "none"    -> the diagonal k_ii (either sign) becomes the axis's linear self term (0: none);
//   axis model "linear"  -> k_ii must equal the axis's k (to 1e-9 relative): one number, stated twice, must agree;
//   axis model "sine" / "table" -> k_ii must be 0 (the self term is the axis file's model);
//   axis model "circuit" -> rejected (the board runs on the phase engine).
// Every term, the diagonal too, lies in [-0.05, 0.05] (a self term k_ii < 0 locks across a wrap, never on a bipolar
// ramp: loop/lock_theory.hpp). All axes share ramp_bits (one DAC type on the board) and the
// crosstalk source; an axis's [injector] crosstalk_k must be 0 (on the board the injecting DAC's crosstalk is k_ij).
// Every error is an InputError "file:line: key: message".
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "foglab/config/gyro_config.hpp"

namespace foglab {

inline constexpr int kBoardAxes = 3;

using Matrix3 = std::array<std::array<double, kBoardAxes>, kBoardAxes>;

struct BoardConfig {
  std::string name = "board";
  std::string source_file;
  std::array<std::string, kBoardAxes> axis_paths;  // resolved against the board file's folder
  std::array<GyroConfig, kBoardAxes> axes;         // each with its self term reconciled with matrix_k's diagonal
  Matrix3 matrix_k{};                              // as configured (diagonal: the linear self term, else 0)
  CrosstalkSource source = CrosstalkSource::kFeedback;
  // Per-pair tables: pair_table[i][j] non-empty (error_rad) when e_ij(R_j) is a table; its file in pair_table_file.
  std::array<std::array<CrosstalkTableData, kBoardAxes>, kBoardAxes> pair_table;
  std::array<std::array<std::string, kBoardAxes>, kBoardAxes> pair_table_file;

  bool has_pair_table(std::size_t i, std::size_t j) const { return !pair_table[i][j].error_rad.empty(); }
};

BoardConfig load_board_config(const std::string& path);
// The same from text; axis paths resolve against base_dir.
BoardConfig parse_board_config(std::string_view toml_text, const std::string& source_name,
                               const std::string& base_dir = ".");

}  // namespace foglab
