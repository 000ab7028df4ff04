// `info`: a gyro's derived quantities (config/derived.hpp, PHYSICS.md section 2), the dead band the closed forms of
// loop/lock_theory.hpp predict (as input rate, as applied rate less the earth rate, and in LSB per tau), and its
// configuration. ConfigView turns the config sections' field visitors (config/field.hpp) into a result, so the
// result writers print a configuration too (the "config" object of info and of every report).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "foglab/config/derived.hpp"
#include "foglab/config/gyro_config.hpp"
#include "foglab/core/result_field.hpp"

namespace foglab {

namespace gyro_info_detail {

template <class V>
struct FieldAdapter {
  V& v;
  template <class T>
  void operator()(std::string_view key, T& value, const FieldInfo& f) {
    v(key, std::as_const(value), ResultField{.doc = f.doc, .unit = f.unit});
  }
};

template <class S>
struct SectionView {
  S* section;
  template <class V>
  void visit(V& v) const {
    FieldAdapter<V> a{v};
    section->visit(a);
  }
};

}  // namespace gyro_info_detail

struct ConfigView {
  mutable GyroConfig config;  // a copy: the section visitors take their fields by reference (nothing is written)
  template <class V>
  void visit(V& v) const {
    v("name", config.name, {});
    config.for_each_section([&](auto& section) {
      using S = std::remove_reference_t<decltype(section)>;
      v(S::kSection, gyro_info_detail::SectionView<S>{&section}, {});
    });
  }
};

struct GyroInfo {
  DerivedQuantities derived;
  std::optional<std::array<double, 2>> dead_band_theory_rad_per_s;  // input rate; none when the loop never locks
  std::optional<std::array<double, 2>> dead_band_theory_lsb_per_tau;
  // Circuit crosstalk: the linear k its beta V^2 term is equivalent to (plant/circuit_equivalent.hpp), the constant
  // error b of its gamma V term as the bias b / K_s it adds to the reading, and what both give; none for the other
  // models.
  std::optional<double> circuit_equivalent_k;
  std::optional<double> circuit_bias_rad_per_s;
  std::string dead_band_theory_note;  // why there is no band, or where it comes from ("" for the plain closed form)
  ConfigView config;

  template <class V>
  void visit(V& v) const {
    const DerivedQuantities& d = derived;
    v("name", config.config.name, {});
    v("tau_s", d.tau_s, {});
    v("eigen_frequency_hz", d.eigen_frequency_hz, {});
    v("sagnac_scale_s", d.sagnac_scale_s, {});
    v("lsb_phase_rad", d.lsb_phase_rad, {});
    v("lsb_rate_deg_per_h", d.lsb_rate_deg_per_h, {});
    v("lsb_per_tau_per_deg_per_h", d.lsb_per_tau_per_deg_per_h, {});
    v("reset_frequency_hz_per_deg_per_h", d.reset_frequency_hz_per_deg_per_h, {});
    v("earth_rate_horizontal_deg_per_h", d.earth_rate_horizontal_deg_per_h, {});
    v("earth_rate_input_deg_per_h", d.earth_rate_input_deg_per_h, {});
    v("max_rate_deg_per_s", d.max_rate_deg_per_s, {});
    v("steps_per_output", d.steps_per_output, {});
    v("dead_band_theory_deg_per_h", dead_band_theory_rad_per_s, {.scale = kDegPerHPerRadPerS});
    std::optional<std::array<double, 2>> applied;
    if (const auto& b = dead_band_theory_rad_per_s) {
      applied = {(*b)[0] - d.earth_rate_input_rad_per_s, (*b)[1] - d.earth_rate_input_rad_per_s};
    }
    v("dead_band_theory_applied_deg_per_h", applied, {.scale = kDegPerHPerRadPerS});
    v("dead_band_theory_lsb_per_tau", dead_band_theory_lsb_per_tau, {});
    v("dead_band_theory_note", dead_band_theory_note, {});
    v("circuit_equivalent_k", circuit_equivalent_k, {});
    v("circuit_bias_deg_per_h", circuit_bias_rad_per_s, {.scale = kDegPerHPerRadPerS});
    v("config", config, {});
  }
};

GyroInfo gyro_info(const GyroConfig& config);

}  // namespace foglab
