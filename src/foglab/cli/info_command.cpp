// `foglab info GYRO.toml`: the derived quantities of PHYSICS.md section 2, the dead band the closed forms predict,
// and every parameter of the configuration.
#include <iostream>
#include <memory>
#include <sstream>
#include <type_traits>

#include <fmt/format.h>

#include "foglab/cli/command.hpp"
#include "foglab/cli/common.hpp"
#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/io/result_json.hpp"
#include "foglab/procedures/gyro_info.hpp"

namespace foglab::cli {
namespace {

struct TextWriter {
  std::string* out;
  template <class T>
  void operator()(std::string_view key, T& value, const FieldInfo& info) {
    std::string v;
    if constexpr (std::is_enum_v<T>) v = std::string(enum_to_name(value));
    else if constexpr (std::is_same_v<T, bool>) v = value ? "true" : "false";
    else if constexpr (std::is_same_v<T, std::string>) v = value.empty() ? "\"\"" : value;
    else v = fmt::format("{}", value);
    *out += fmt::format("  {:<22} {:>14} {:<12} {}\n", key, v, info.unit, info.doc);
  }
};

std::string info_text(GyroConfig config) {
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
  out += "\nParameters\n";
  config.for_each_section([&](auto& section) {
    out += fmt::format(" [{}]\n", std::remove_reference_t<decltype(section)>::kSection);
    TextWriter w{&out};
    section.visit(w);
  });
  return out;
}

}  // namespace

Command register_info(CLI::App& root) {
  auto options = std::make_shared<CommonOptions>();
  CLI::App* app = root.add_subcommand("info", "derived quantities of a gyro configuration");
  add_gyro_options(*app, *options);
  return {app, [options] {
            const GyroConfig config = load_gyro(*options);
            if (options->json) print_json(to_json(gyro_info(config)));
            else std::cout << info_text(config);
            return 0;
          }};
}

}  // namespace foglab::cli
