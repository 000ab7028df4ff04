// The summary card at the top of a report: the results a person runs the command for, each named by its path in
// the --json object (so the page shows exactly those numbers, rounded to their uncertainty by report_page.js), with
// the path of its standard deviation or of its interval's ends, and the run's warnings.
//   {"items": [{"label", "key", "unit", "sd_key" | "lower_key" + "upper_key"}], "warnings": ["..."]}
// An item whose key the result does not hold is left out (a turntable run has no sweep fit, a log no gyro).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace foglab {

nlohmann::ordered_json report_summary(const std::string& command, const nlohmann::ordered_json& result);

}  // namespace foglab
