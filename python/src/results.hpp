// The Python face of the library's typed results: each result is held, with what its report needs (the gyro, the
// run's output samples), by a C++ object the module exposes. to_dict() is foglab::to_json (io/result_json.hpp): the
// very JSON the CLI's --json prints; summary() is its text summary; report(path) writes the page the CLI's
// --report writes (report/command_reports.hpp); `trace` gives the run's arrays as numpy views of the C++ vectors
// (no copy; read-only; they keep the result alive). Attribute access by JSON key is added in foglab/_attrs.py.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

#include "foglab/analysis/sweep_log.hpp"
#include "foglab/config/gyro_config.hpp"
#include "foglab/loop/characterize.hpp"
#include "foglab/loop/output_period.hpp"
#include "foglab/procedures/adaptive_edge_search.hpp"
#include "foglab/procedures/allan_log.hpp"
#include "foglab/procedures/board_run.hpp"
#include "foglab/procedures/constant_rate_run.hpp"
#include "foglab/procedures/deadband_plan.hpp"
#include "foglab/procedures/deadband_procedure.hpp"
#include "foglab/procedures/firmware_selftest.hpp"
#include "foglab/procedures/gyro_info.hpp"
#include "foglab/procedures/injector_sequence.hpp"
#include "foglab/procedures/log_analysis.hpp"
#include "foglab/procedures/suppression_comparison.hpp"

namespace foglab::python {

namespace py = pybind11;

// The output samples of a constant-rate run, column by column (loop/output_period.hpp OutputSample).
struct SimulateTrace {
  std::vector<double> time_s, rate_rad_per_s, input_rad_per_s, injected_rad_per_s, ramp_phase_rad;
  std::vector<std::int64_t> resets, net_resets, wraps;
  void reserve(std::size_t n);
  void add(const OutputSample& s);
  OutputSample at(std::size_t i) const;
  std::size_t size() const { return time_s.size(); }
};

struct SimulateOutcome {
  GyroConfig config;
  SimulateResult result;
  std::optional<SimulateTrace> trace;
};
struct DeadbandOutcome {
  GyroConfig config;
  DeadbandResult result;
  bool points = true;  // deadband --no-points leaves "points" out of the JSON
};
struct AdaptiveOutcome {
  GyroConfig config;
  AdaptiveSearchResult result;
};
struct FirmwareOutcome {
  GyroConfig config;
  FirmwareSelftestResult result;
};
struct CharacterizeOutcome {
  GyroConfig config;
  Characterization result;
};
struct InjectOutcome {
  InjectResult result;
  std::string text;  // the sequence, when no file was written (what the CLI prints on stdout)
};
struct AllanOutcome {
  AllanLogResult result;
  double confidence = 0.683;
};
struct AnalyzeOutcome {
  SweepLog log;
  AnalyzeResult result;
  std::optional<GyroConfig> gyro;
};
struct BoardOutcome {
  BoardRunResult result;
};
struct SuppressionOutcome {
  SuppressionComparison result;
};
struct PlanOutcome {
  DeadbandPlan result;
};
struct InfoOutcome {
  GyroInfo result;
};

// The JSON object as Python objects (json.loads of its text: the numbers parse as the CLI's --json output does).
// InternalError for a NaN or an infinity, as the CLI.
py::object json_to_py(const nlohmann::ordered_json& j);

void bind_results(py::module_& m);

}  // namespace foglab::python
