#include "foglab/report/command_reports.hpp"

#include <utility>

#include <fmt/format.h>

#include "foglab/core/enum_names.hpp"
#include "foglab/io/result_json.hpp"
#include "foglab/procedures/gyro_info.hpp"
#include "foglab/report/adaptive_search_charts.hpp"
#include "foglab/report/analysis_charts.hpp"
#include "foglab/report/sweep_charts.hpp"

namespace foglab {

nlohmann::ordered_json report_config_json(const GyroConfig& config) { return to_json(ConfigView{config}); }

std::string deadband_strategy_title(const GyroConfig& config, const std::string& strategy) {
  const char* what = strategy == "firmware" ? "self-test firmware in the loop" : "injected method, adaptive edge search";
  return "foglab deadband: " + config.name + ", " + what;
}

void write_simulate_report(const std::string& path, const GyroConfig& config, const nlohmann::ordered_json& j,
                           std::vector<Chart> charts) {
  write_command_report(path, "simulate",
                       fmt::format("foglab simulate: {}, {:.6g} deg/h applied, {} engine", config.name,
                                   j["applied_rate_deg_per_h"].get<double>(), j["engine"].get<std::string>()),
                       report_config_json(config), j, std::move(charts));
}

void write_deadband_report(const std::string& path, const GyroConfig& config, const DeadbandResult& r,
                           const nlohmann::ordered_json& j) {
  if (path.empty()) return;
  write_command_report(path, "deadband", fmt::format("foglab deadband: {}, {} method", config.name, enum_to_name(r.method)),
                       report_config_json(config), j, sweep_charts(config, r));
}

void write_adaptive_search_report(const std::string& path, const GyroConfig& config, const AdaptiveSearchResult& r,
                                  const nlohmann::ordered_json& j) {
  if (path.empty()) return;
  write_command_report(path, "deadband", deadband_strategy_title(config, "adaptive"), report_config_json(config), j,
                       adaptive_search_charts(r));
}

void write_firmware_selftest_report(const std::string& path, const GyroConfig& config,
                                    const nlohmann::ordered_json& j) {
  write_command_report(path, "deadband", deadband_strategy_title(config, "firmware"), report_config_json(config), j,
                       {});
}

void write_characterize_report(const std::string& path, const GyroConfig& config, const Characterization& c,
                               const nlohmann::ordered_json& j) {
  if (path.empty()) return;
  const std::string engine(enum_to_name(c.engine));
  write_command_report(path, "characterize",
                       fmt::format("foglab characterize: {}, open-loop e(R) on the {} engine", config.name, engine),
                       report_config_json(config), j, {error_curve_chart(c.ramp_phase_rad, c.error_rad, engine)});
}

void write_allan_report(const std::string& path, const AllanLogResult& r, double confidence,
                        const nlohmann::ordered_json& j) {
  if (path.empty()) return;
  std::vector<Chart> charts;
  for (const AllanAxisResult& a : r.axes) {
    charts.push_back(allan_chart(r.log, a.column, a.adev, a.fit ? &*a.fit : nullptr, confidence));
  }
  write_command_report(path, "allan", "foglab allan: " + r.log, nullptr, j, std::move(charts));
}

void write_analyze_report(const std::string& path, const SweepLog& log, const AnalyzeResult& result,
                          const GyroConfig* gyro, const nlohmann::ordered_json& j) {
  if (path.empty()) return;
  write_command_report(path, "analyze", "foglab analyze: " + result.log,
                       gyro ? report_config_json(*gyro) : nlohmann::ordered_json(), j,
                       log_analysis_charts(log, result));
}

}  // namespace foglab
