// Each command's --report page written from its result: the title, the configuration, the --json object and the
// charts (report_page.hpp write_command_report; nothing when path is ""). The CLI (cli/*_command.cpp) and the
// Python package (Result.report()) write the same pages through these. `result_json` is the object the command
// prints with --json (deadband's without "points" under --no-points).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "foglab/analysis/sweep_log.hpp"
#include "foglab/config/gyro_config.hpp"
#include "foglab/loop/characterize.hpp"
#include "foglab/procedures/adaptive_edge_search.hpp"
#include "foglab/procedures/allan_log.hpp"
#include "foglab/procedures/deadband_result.hpp"
#include "foglab/procedures/log_analysis.hpp"
#include "foglab/report/report_page.hpp"

namespace foglab {

// The "config" object of a page: the configuration section by section (procedures/gyro_info.hpp ConfigView).
nlohmann::ordered_json report_config_json(const GyroConfig& config);

// The title of a deadband run by another strategy than the linear sweep (adaptive, firmware): its page's and the
// text header's.
std::string deadband_strategy_title(const GyroConfig& config, const std::string& strategy);

// simulate: `charts` from a SimulateCharts fed the run's output samples (report/simulate_charts.hpp).
void write_simulate_report(const std::string& path, const GyroConfig& config, const nlohmann::ordered_json& result_json,
                           std::vector<Chart> charts);
void write_deadband_report(const std::string& path, const GyroConfig& config, const DeadbandResult& result,
                           const nlohmann::ordered_json& result_json);
void write_adaptive_search_report(const std::string& path, const GyroConfig& config,
                                  const AdaptiveSearchResult& result, const nlohmann::ordered_json& result_json);
void write_firmware_selftest_report(const std::string& path, const GyroConfig& config,
                                    const nlohmann::ordered_json& result_json);
void write_characterize_report(const std::string& path, const GyroConfig& config, const Characterization& result,
                               const nlohmann::ordered_json& result_json);
// allan: one Allan chart per column, its intervals at `confidence`.
void write_allan_report(const std::string& path, const AllanLogResult& result, double confidence,
                        const nlohmann::ordered_json& result_json);
// analyze: gyro is the configuration the analysis used (nullptr: the log alone).
void write_analyze_report(const std::string& path, const SweepLog& log, const AnalyzeResult& result,
                          const GyroConfig* gyro, const nlohmann::ordered_json& result_json);

}  // namespace foglab
