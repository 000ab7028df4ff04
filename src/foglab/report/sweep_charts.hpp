// The charts of a dead-band sweep, as in the paper's Fig. 6: the output and the applied (input) rate against time,
// the zero-output interval shaded, and the output against the applied rate with the dead band shaded and the line
// output = input; the fitted model (the swept-loop model over its fit window) overlaid on both.
//  - sweep_charts(): from a dead-band procedure's record of block means (deadband, analyze);
//  - log_sweep_charts(): from a log's samples (decimated with min/max envelopes) and block averages (analyze);
//  - log_analysis_charts(): analyze's charts from its result: log_sweep_charts() with the reported band, then
//    sweep_charts() on the log's record (the stand-in gyro's fit: procedures/log_analysis.hpp).
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "foglab/analysis/block_average.hpp"
#include "foglab/config/gyro_config.hpp"
#include "foglab/procedures/deadband_procedure.hpp"
#include "foglab/procedures/log_analysis.hpp"
#include "foglab/report/report_page.hpp"

namespace foglab {

std::vector<Chart> sweep_charts(const GyroConfig& config, const DeadbandResult& result);

struct LogSweep {
  std::span<const double> time_s, applied_deg_per_h, output_deg_per_h;  // the log's samples
  std::span<const Block> blocks;                                       // block averages (deg/h)
  std::optional<std::pair<double, double>> band_deg_per_h;             // the reported band (applied rate)
  std::optional<std::pair<double, double>> zero_output_time_s;         // the flat run's time span
  std::vector<double> model_deg_per_h;  // the fitted model per sample, NaN outside its window (empty: none)
};

std::vector<Chart> log_sweep_charts(const LogSweep& sweep);

// gyro: the configuration the result was computed with (nullptr: none).
std::vector<Chart> log_analysis_charts(const SweepLog& log, const AnalyzeResult& result);

}  // namespace foglab
