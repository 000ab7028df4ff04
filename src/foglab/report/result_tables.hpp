// The text output of the results that print as tables rather than as summary lines (io/result_text.hpp): allan's
// curve and noise terms per column, info's derived quantities and parameters, characterize's e(R), plan's methods, board's k matrices and per-pair bands, suppression's row per method.
#pragma once

#include <string>

#include "foglab/analysis/allan_analysis.hpp"
#include "foglab/config/board_config.hpp"
#include "foglab/config/gyro_config.hpp"
#include "foglab/loop/characterize.hpp"
#include "foglab/procedures/board_run.hpp"
#include "foglab/procedures/deadband_plan.hpp"
#include "foglab/procedures/suppression_comparison.hpp"

namespace foglab {

// `info`: the derived quantities of PHYSICS.md section 2, the closed-form band and every parameter of the config.
std::string gyro_info_text(GyroConfig config);

// characterize's e(R): a row of ramp phase and error per level (no final newline).
std::string characterization_table(const Characterization& c);

// plan: the band and tau/k, then one row per method (sweep rate, table rate, span, lag, repeats, gyro time).
std::string plan_text(const DeadbandPlan& plan);

// One column: the curve (tau, adev, its interval, edf, noise type), then each noise term's readout and fit.
std::string allan_axis_text(const AllanAxisResult& axis);

// The axes, the configured and estimated k matrices, each pair's band; `path`: the board file.
std::string board_text(const BoardConfig& board, const std::string& path, const BoardRunResult& result);

// The unsuppressed band, then one row per method (residual band, ratio, ARW, scale-factor error, settling, gyro time).
std::string suppression_text(const SuppressionComparison& comparison);

}  // namespace foglab
