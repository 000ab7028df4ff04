#include "foglab/report/report_summary.hpp"

#include <fmt/format.h>

namespace foglab {
namespace {

// The value at a path of the --json object ("fit.half_width_sd_deg_per_h", "axes[0].readouts.x.value"); nullptr.
const nlohmann::ordered_json* at_path(const nlohmann::ordered_json& root, const std::string& path) {
  const nlohmann::ordered_json* node = &root;
  std::size_t i = 0;
  while (i < path.size() && node != nullptr) {
    if (path[i] == '[') {
      const std::size_t close = path.find(']', i);
      const std::size_t index = std::stoul(path.substr(i + 1, close - i - 1));
      node = node->is_array() && index < node->size() ? &(*node)[index] : nullptr;
      i = close + 1;
    } else {
      if (path[i] == '.') ++i;
      const std::size_t end = path.find_first_of(".[", i);
      const std::string key = path.substr(i, end - i);
      node = node->is_object() && node->contains(key) ? &(*node)[key] : nullptr;
      i = end == std::string::npos ? path.size() : end;
    }
  }
  return node;
}

class Card {
 public:
  explicit Card(const nlohmann::ordered_json& result) : result_(result) {}
  // An item when the result holds `key` (and `sd_key`, when given) as a number or a bool.
  void item(const std::string& label, const std::string& key, const std::string& unit, const std::string& sd_key = "") {
    const nlohmann::ordered_json* v = at_path(result_, key);
    if (v == nullptr || !(v->is_number() || v->is_boolean())) return;
    nlohmann::ordered_json i{{"label", label}, {"key", key}, {"unit", unit}};
    const nlohmann::ordered_json* sd = sd_key.empty() ? nullptr : at_path(result_, sd_key);
    if (sd != nullptr && sd->is_number()) i["sd_key"] = sd_key;
    items_.push_back(std::move(i));
  }
  // An item with its interval [lower, upper] (a confidence interval, an edge's bracket).
  void interval_item(const std::string& label, const std::string& key, const std::string& unit,
                     const std::string& lower_key, const std::string& upper_key) {
    item(label, key, unit);
    const nlohmann::ordered_json* lo = at_path(result_, lower_key);
    const nlohmann::ordered_json* hi = at_path(result_, upper_key);
    if (!items_.empty() && items_.back()["key"] == key && lo && hi && lo->is_number() && hi->is_number()) {
      items_.back()["lower_key"] = lower_key;
      items_.back()["upper_key"] = upper_key;
    }
  }
  void warning(const std::string& text) { warnings_.push_back(text); }
  nlohmann::ordered_json json() const { return {{"items", items_}, {"warnings", warnings_}}; }

 private:
  const nlohmann::ordered_json& result_;
  nlohmann::ordered_json items_ = nlohmann::ordered_json::array();
  nlohmann::ordered_json warnings_ = nlohmann::ordered_json::array();
};

void deadband_card(Card& c, const nlohmann::ordered_json& r) {
  const bool adaptive = r.value("strategy", "") == "adaptive";
  if (adaptive) {
    c.interval_item("lower edge", "lower_deg_per_h", "deg/h", "lower_bracket_deg_per_h[0]", "lower_bracket_deg_per_h[1]");
    c.interval_item("upper edge", "upper_deg_per_h", "deg/h", "upper_bracket_deg_per_h[0]", "upper_bracket_deg_per_h[1]");
  } else {
    c.item("lower edge", "lower_deg_per_h", "deg/h", "lower_sd_deg_per_h");
    c.item("upper edge", "upper_deg_per_h", "deg/h", "upper_sd_deg_per_h");
  }
  c.item("half width", "half_width_deg_per_h", "deg/h", "half_width_sd_deg_per_h");
  c.item("centre", "center_deg_per_h", "deg/h", "center_sd_deg_per_h");
  c.item("crosstalk k", "k_estimate", "", "k_sd");
  c.item("loop time constant", "time_constant_s", "s", "time_constant_sd_s");
  c.item("closed form, half width", "theory_half_width_deg_per_h", "deg/h");
  c.item("gyro time", "gyro_time_s", "s");
  if (adaptive) c.item("a linear sweep would take", "linear_sweep_gyro_time_s", "s");
  if (const nlohmann::ordered_json* ok = at_path(r, "fit.ok"); ok && ok->is_boolean() && !ok->get<bool>()) {
    c.warning("the swept-loop fit failed: the half width is the zero-output reading");
  }
}

void allan_card(Card& c, const nlohmann::ordered_json& r) {
  // One rate column: its fields at the top level; several: under axes[i].
  const nlohmann::ordered_json* axes = at_path(r, "axes");
  const bool several = axes && axes->is_array();
  const std::size_t n = several ? axes->size() : 1;
  static constexpr std::array<std::array<const char*, 3>, 3> kTerms{{
      {"ARW", "arw_deg_per_sqrt_h", "deg/sqrt(h)"},
      {"bias instability", "bias_instability_deg_per_h", "deg/h"},
      {"rate random walk", "rate_random_walk_deg_per_h_per_sqrt_h", "deg/h/sqrt(h)"},
  }};
  for (std::size_t a = 0; a < n; ++a) {
    const std::string axis = several ? fmt::format("axes[{}].", a) : "";
    const std::string column = several ? (*axes)[a].value("column", std::to_string(a)) : "";
    for (const auto& [label, key, unit] : kTerms) {
      const std::string readout = fmt::format("{}readouts.{}", axis, key);
      const std::string name = n > 1 ? fmt::format("{}, {}", label, column) : std::string(label);
      if (at_path(r, readout + ".value")) {
        c.interval_item(name, readout + ".value", unit, readout + ".lower", readout + ".upper");
      } else {
        c.item(name, axis + key, unit);
      }
    }
  }
}

}  // namespace

nlohmann::ordered_json report_summary(const std::string& command, const nlohmann::ordered_json& result) {
  Card c(result);
  if (command == "deadband") {
    deadband_card(c, result);
  } else if (command == "allan") {
    allan_card(c, result);
  } else if (command == "analyze") {
    c.item("lower edge", "lower_deg_per_h", "deg/h", "lower_sigma_deg_per_h");
    c.item("upper edge", "upper_deg_per_h", "deg/h", "upper_sigma_deg_per_h");
    c.item("half width", "half_width_deg_per_h", "deg/h", "half_width_sigma_deg_per_h");
    c.item("bias", "bias_deg_per_h", "deg/h", "bias_sigma_deg_per_h");
    c.item("scale factor error", "scale_factor_error_ppm", "ppm", "scale_factor_error_sigma_ppm");
    c.item("crosstalk k", "k_estimate", "");
    c.item("loop time constant", "time_constant_s", "s", "time_constant_sigma_s");
  } else if (command == "simulate") {
    c.item("mean output", "mean_rate_deg_per_h", "deg/h");
    c.item("input (applied + earth)", "input_rate_deg_per_h", "deg/h");
    c.item("closed form", "theory_rate_deg_per_h", "deg/h");
    c.item("locked", "locked", "");
    c.item("resets", "resets", "");
    c.item("duration", "duration_s", "s");
  } else if (command == "characterize") {
    c.item("predicted lower edge", "predicted_lower_deg_per_h", "deg/h");
    c.item("predicted upper edge", "predicted_upper_deg_per_h", "deg/h");
    c.item("e(R) peak to peak", "peak_to_peak_error_rad", "rad");
  }
  if (const nlohmann::ordered_json* w = at_path(result, "warnings"); w && w->is_array()) {
    for (const auto& text : *w) {
      if (text.is_string()) c.warning(text.get<std::string>());
    }
  }
  return c.json();
}

}  // namespace foglab
