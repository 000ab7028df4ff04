#include "foglab/report/result_tables.hpp"

#include <string_view>
#include <type_traits>

#include <fmt/format.h>

#include "foglab/core/constants.hpp"
#include "foglab/core/enum_names.hpp"
#include "foglab/config/derived.hpp"
#include "foglab/io/result_json.hpp"
#include "foglab/procedures/gyro_info.hpp"

namespace foglab {

namespace {

// A config field as a text row: key, value, unit, doc.
// One parameter a line; "default" marks a key the file does not set (foglab's default, the paper's gyro where it
// gives a value), so a silent default such as the latitude shows.
struct ConfigTextWriter {
  std::string* out;
  const GyroConfig* config;
  std::string_view section;
  template <class T>
  void operator()(std::string_view key, T& value, const FieldInfo& info) {
    const bool from_file =
        config->source_file.empty() || config->source_lines.contains(std::string(section) + "." + std::string(key));
    std::string v;
    if constexpr (std::is_enum_v<T>) v = std::string(enum_to_name(value));
    else if constexpr (std::is_same_v<T, bool>) v = value ? "true" : "false";
    else if constexpr (std::is_same_v<T, std::string>) v = value.empty() ? "\"\"" : value;
    else v = fmt::format("{}", value);
    *out += fmt::format("  {:<30} {:>14} {:<7} {:<12} {}\n", key, v, from_file ? "" : "default", info.unit, info.doc);
  }
};

}  // namespace

std::string gyro_info_text(GyroConfig config) {
  const nlohmann::ordered_json j = to_json(gyro_info(config));
  const DerivedQuantities d = derive(config);
  std::string out = fmt::format("foglab info: {}  ({})\n\nDerived quantities\n", config.name, config.source_file);
  auto row = [&](std::string_view name, std::string value, std::string_view unit) {
    out += fmt::format("  {:<34} {:>16} {}\n", name, value, unit);
  };
  row("transit time tau", fmt::format("{:.6g}", d.tau_s * 1e6), "us");
  row("eigen frequency f_p", fmt::format("{:.6g}", d.eigen_frequency_hz * 1e-3), "kHz");
  row("Sagnac scale K_s", fmt::format("{:.6g}", d.sagnac_scale_s), "s (phi_s = K_s Omega)");
  row("DAC LSB phase 2 pi / 2^N", fmt::format("{:.6g}", d.lsb_phase_rad), "rad");
  row("LSB rate Omega_LSB", fmt::format("{:.6g}", d.lsb_rate_deg_per_h), "deg/h (one LSB per tau)");
  row("1 deg/h in LSB per tau", fmt::format("{:.6g}", d.lsb_per_tau_per_deg_per_h), "LSB");
  row("reset frequency per deg/h", fmt::format("{:.6g}", d.reset_frequency_hz_per_deg_per_h), "Hz");
  row("earth rate, horizontal", fmt::format("{:.6g}", d.earth_rate_horizontal_deg_per_h), "deg/h");
  row("earth rate about the axis", fmt::format("{:.6g}", d.earth_rate_input_deg_per_h), "deg/h");
  row("unambiguous range (|phi_s| < pi)", fmt::format("{:.6g}", d.max_rate_deg_per_s), "deg/s");
  row("transit times per output sample", fmt::format("{}", d.steps_per_output), "");
  const auto& band = j["dead_band_theory_deg_per_h"];
  if (band.is_null()) {
    row("dead band (closed form)", "none", "");
  } else {
    row("dead band (closed form), input", fmt::format("[{:.6g}, {:.6g}]", band[0].get<double>(), band[1].get<double>()),
        "deg/h");
    const auto& applied = j["dead_band_theory_applied_deg_per_h"];
    row("  as applied rate (less earth)",
        fmt::format("[{:.6g}, {:.6g}]", applied[0].get<double>(), applied[1].get<double>()), "deg/h");
    row("  half width", fmt::format("{:.6g}", 0.5 * (band[1].get<double>() - band[0].get<double>())), "deg/h");
  }
  if (const auto& note = j["dead_band_theory_note"]; !note.get<std::string>().empty()) {
    out += fmt::format("  ({})\n", note.get<std::string>());
  }
  out += config.source_file.empty()
             ? "\nParameters\n"
             : "\nParameters (\"default\": not in the file, foglab's default)\n";
  const GyroConfig& given = config;
  config.for_each_section([&](auto& section) {
    const std::string_view name = std::remove_reference_t<decltype(section)>::kSection;
    out += fmt::format(" [{}]\n", name);
    ConfigTextWriter w{&out, &given, name};
    section.visit(w);
  });
  return out;
}

std::string characterization_table(const Characterization& c) {
  std::string out = fmt::format("  {:>16} {:>16}", "ramp_phase_rad", "error_rad");
  for (std::size_t i = 0; i < c.error_rad.size(); ++i) {
    out += fmt::format("\n  {:>16.6g} {:>16.6g}", c.ramp_phase_rad[i], c.error_rad[i]);
  }
  return out;
}

std::string plan_text(const DeadbandPlan& p) {
  const double dph = kDegPerHPerRadPerS;
  const BandModel& b = p.band;
  std::string out = fmt::format("foglab plan: {} (precision {:g} % of the half width)\n", p.gyro, 100.0 * p.precision);
  out += fmt::format("  band (closed form)  [{:+.6g}, {:+.6g}] deg/h, half width {:.6g} deg/h\n",
                     dph * (b.center_rad_per_s - b.half_width_rad_per_s),
                     dph * (b.center_rad_per_s + b.half_width_rad_per_s), dph * b.half_width_rad_per_s);
  out += fmt::format("  tau/k               {:.4g} s: a sweep at S (deg/h)/s reads the exit edge {:.4g} S deg/h late\n",
                     b.time_constant_s, b.time_constant_s);
  out += fmt::format("  noise               ARW {:.3g} deg/sqrt(h): locked ramp spread sigma_R {:.3g} rad, edge scatter "
                     "{:.3g} deg/h per crossing\n",
                     p.arw_rad_per_sqrt_s * dph / 60.0, b.sigma_r_rad, dph * b.edge_scatter_rad_per_s);
  out += fmt::format("  {:<10} {:>16} {:>12} {:>9} {:>11} {:>8} {:>12}\n", "method", "sweep (deg/h)/s", "table deg/s",
                     "span deg", "lag deg/h", "repeats", "gyro time s");
  auto cell = [](bool shown, double v) { return shown ? fmt::format("{:.4g}", v) : std::string("-"); };
  for (const MethodPlan& m : p.methods) {
    if (!m.possible) {
      out += fmt::format("  {:<10} not possible: {}\n", enum_to_name(m.method), m.reason);
      continue;
    }
    const bool sweep = m.method != PlanMethod::kAdaptive;
    const bool table = m.method == PlanMethod::kTurntable;
    out += fmt::format("  {:<10} {:>16} {:>12} {:>9} {:>11} {:>8} {:>12.4g}\n", enum_to_name(m.method),
                       cell(sweep, dph * m.sweep_rate_rad_per_s2), cell(table, m.table_rate_deg_per_s),
                       cell(table, m.span_deg), cell(sweep, dph * m.lag_rad_per_s), m.repeats, m.gyro_time_s);
  }
  return out;
}

std::string allan_axis_text(const AllanAxisResult& a) {
  std::string out = fmt::format("  column '{}', {} samples, tau0 {:.6g} s, mean {:.6g} deg/h\n", a.column, a.samples,
                                a.tau0_s, a.mean_rate_deg_per_h);
  out += fmt::format("  {:>12} {:>14} {:>14} {:>14} {:>9}  {}\n", "tau_s", "adev_deg/h", "lower", "upper", "edf",
                     "noise");
  for (const AllanPoint& p : a.adev) {
    out += fmt::format("  {:>12.6g} {:>14.6g} {:>14.6g} {:>14.6g} {:>9.4g}  {}\n", p.tau_s, p.deviation, p.lower,
                       p.upper, p.edf, noise_type_name(p.noise));
  }
  for (const NoiseTermKey& t : kNoiseTermKeys) {
    const auto i = static_cast<std::size_t>(t.term);
    const auto& r = a.readouts[t.term];
    const std::string read = r ? fmt::format("{:.4g} [{:.4g}, {:.4g}] at tau {:.4g} s", r->value * t.scale,
                                             r->lower * t.scale, r->upper * t.scale, r->tau_s)
                               : "not on the curve";
    const std::string fitted = a.fit ? fmt::format("fit {:.4g} +- {:.2g}{}", a.fit->value[i] * t.scale,
                                                   a.fit->sigma[i] * t.scale, a.fit->active[i] ? "" : " (bound)")
                                     : "";
    out += fmt::format("  {:<40} {:<44} {}\n", t.key, read, fitted);
  }
  return out;
}

std::string suppression_text(const SuppressionComparison& r) {
  const double dph = kDegPerHPerRadPerS;
  std::string out = fmt::format(
      "foglab suppression: {} ({} engine), former band centre {:+.5f} deg/h, half width {:.5f} deg/h, tau/k {:.4g} s\n",
      r.gyro, enum_to_name(r.engine), dph * r.design.centre_rad_per_s, dph * r.design.half_width_rad_per_s,
      r.design.time_constant_s);
  out += fmt::format("  {:<22} {:>14} {:>8} {:>12} {:>12} {:>12} {:>11}\n", "method", "residual deg/h", "ratio",
                     "ARW dg/rt-h", "SF max ppm", "settle s", "gyro s");
  for (const MethodComparison& m : r.methods) {
    if (!m.measured) {
      out += fmt::format("  {:<22} not measured: {}\n", m.method, m.reason);
      continue;
    }
    out += fmt::format("  {:<22} {:>14.6f} {:>8} {:>12.3g} {:>12.4g} {:>12.4g} {:>11.5g}\n", m.method,
                       dph * m.cost.residual_half_width_rad_per_s,
                       m.band_ratio ? fmt::format("{:.3g}", *m.band_ratio) : std::string("inf"),
                       m.cost.arw_rad_per_sqrt_s * suppression_detail::kDegPerSqrtHPerRadPerSqrtS,
                       m.scale_factor_error_max_ppm, m.cost.settling_time_s, m.cost.gyro_time_s);
  }
  return out;
}

std::string board_text(const BoardConfig& board, const std::string& path, const BoardRunResult& r) {
  std::string out = fmt::format("foglab board: {} ({}), crosstalk from the {}\n", board.name, path,
                                enum_to_name(r.crosstalk_source));
  for (const BoardAxisSummary& x : r.axes) {
    out += fmt::format("  axis {} {:<12} tau {:.4f} us  self term {}\n", x.axis, x.name, x.tau_s * 1e6,
                       enum_to_name(x.self_crosstalk_model));
  }
  auto matrix = [&](const char* title, const Matrix3& m) {
    out += fmt::format("  {}\n", title);
    for (const auto& row : m) out += fmt::format("    {:>12.5g} {:>12.5g} {:>12.5g}\n", row[0], row[1], row[2]);
  };
  matrix("k configured (row i: axis i's error, column j: axis j's DAC)", r.k_matrix_configured);
  if (r.open_loop) {
    matrix("k estimated, open loop", r.open_loop->k_estimate);
    out += fmt::format("  open loop: {} levels x {:.4g} s per DAC, {:.4g} s of gyro time\n", r.open_loop->levels,
                       r.open_loop->level_time_s, r.open_loop->gyro_time_s);
  }
  for (const InterAxisSummary& x : r.inter_axis) {
    const DeadbandResult& db = x.run.deadband;
    out += fmt::format(
        "  axis {} by axis {}'s DAC: band [{:.6g}, {:.6g}] deg/h ({}), k_estimate {:.4g} (self {:.4g}, cross {:.4g}), "
        "{:.0f} s\n",
        x.run.target, x.run.injector, rad_per_s_to_deg_per_h(db.lower_rad_per_s),
        rad_per_s_to_deg_per_h(db.upper_rad_per_s), enum_to_name(db.source), db.k_estimate, x.k_self_configured,
        x.k_cross_configured, db.gyro_time_s);
  }
  return out + fmt::format("  gyro time {:.4g} s\n", r.gyro_time_s);
}

}  // namespace foglab
