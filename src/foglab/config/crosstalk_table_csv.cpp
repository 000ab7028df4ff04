#include "foglab/config/crosstalk_table_csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <numeric>

#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/core/input_file.hpp"
#include "foglab/core/safe_text.hpp"

namespace foglab {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

}  // namespace

CrosstalkTableData read_crosstalk_table_csv(const std::string& path) {
  std::istringstream in(read_bounded_file(path, "crosstalk table", kMaxCrosstalkTableBytes));
  CrosstalkTableData data;
  std::string line;
  long lineno = 0;
  bool header_seen = false;
  while (std::getline(in, line)) {
    ++lineno;
    std::string_view s = trim(line);
    if (s.empty() || s.front() == '#') continue;
    const auto comma = s.find(',');
    if (comma == std::string_view::npos) {
      throw InputError(located_message(path, lineno, "", "expected two comma-separated columns"));
    }
    const std::string_view a = trim(s.substr(0, comma));
    const std::string_view b = trim(s.substr(comma + 1));
    if (!header_seen) {
      if (a != "ramp_phase_rad" || b != "error_rad") {
        throw InputError(located_message(path, lineno, "", "expected the header ramp_phase_rad,error_rad"));
      }
      header_seen = true;
      continue;
    }
    double x = 0.0;
    double y = 0.0;
    auto parse = [&](std::string_view t, double& out, const char* col) {
      auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
      if (ec != std::errc() || p != t.data() + t.size() || !std::isfinite(out)) {
        throw InputError(located_message(path, lineno, col, quote_input(t) + " is not a finite number"));
      }
    };
    parse(a, x, "ramp_phase_rad");
    parse(b, y, "error_rad");
    if (x < 0.0 || x >= kTwoPi) {
      throw InputError(located_message(path, lineno, "ramp_phase_rad", "must lie in [0, 2 pi)"));
    }
    data.ramp_phase_rad.push_back(x);
    // The same bound as the sine model's amplitude: an error beyond it is no crosstalk a loop survives, and the
    // registers' per-code table must not overflow.
    if (std::abs(y) > 0.5) {
      throw InputError(located_message(path, lineno, "error_rad", "must lie in [-0.5, 0.5] rad"));
    }
    data.error_rad.push_back(y);
  }
  if (!header_seen) throw InputError(path + ": empty crosstalk table");
  if (data.error_rad.size() < 2) throw InputError(path + ": a crosstalk table needs at least two rows");
  std::vector<std::size_t> order(data.error_rad.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](auto i, auto j) { return data.ramp_phase_rad[i] < data.ramp_phase_rad[j]; });
  CrosstalkTableData sorted;
  for (auto i : order) {
    if (!sorted.ramp_phase_rad.empty() && sorted.ramp_phase_rad.back() == data.ramp_phase_rad[i]) {
      throw InputError(path + ": two rows have the same ramp_phase_rad");
    }
    sorted.ramp_phase_rad.push_back(data.ramp_phase_rad[i]);
    sorted.error_rad.push_back(data.error_rad[i]);
  }
  return sorted;
}

}  // namespace foglab
