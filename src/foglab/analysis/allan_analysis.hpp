// `allan`: the overlapping (and optionally modified) Allan deviation of one rate series and the IEEE 952 noise terms
// read off it (noise_terms.hpp), in the log's rate unit deg/h. The readout of a term is its asymptote's value where
// the curve has that slope; the fit is the five-term model. The SPEC fields (arw_deg_per_sqrt_h, ...) are the
// readout, else the fitted term when the fit found it, else null. Conversions to the units of the names:
//   quantization deg = deg/h s / 3600; ARW deg/sqrt(h) = deg/h sqrt(s) / 60; RRW deg/h/sqrt(h) = deg/h/sqrt(s) 60;
//   rate ramp deg/h/h = deg/h/s 3600.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "foglab/analysis/allan_deviation.hpp"
#include "foglab/analysis/integrated_angle.hpp"
#include "foglab/analysis/noise_terms.hpp"
#include "foglab/core/result_field.hpp"

namespace foglab {

struct AllanOptions {
  std::optional<TauGrid> grid = TauGrid::kOctave;  // else the taus of taus_s
  std::vector<double> taus_s;
  bool modified = false;
  double confidence = 0.683;
};

// A term's JSON key, the scale from its deg/h-based value to the key's unit, and its name and unit in text.
struct NoiseTermKey {
  NoiseTerm term;
  std::string_view key;
  double scale;
  std::string_view doc;
  std::string_view unit;
};
inline constexpr std::array<NoiseTermKey, kNoiseTerms> kNoiseTermKeys{{
    {NoiseTerm::kQuantization, "quantization_deg", 1.0 / 3600.0, "quantization noise", "deg"},
    {NoiseTerm::kAngleRandomWalk, "arw_deg_per_sqrt_h", 1.0 / 60.0, "angle random walk", "deg/sqrt(h)"},
    {NoiseTerm::kBiasInstability, "bias_instability_deg_per_h", 1.0, "bias instability", "deg/h"},
    {NoiseTerm::kRateRandomWalk, "rate_random_walk_deg_per_h_per_sqrt_h", 60.0, "rate random walk", "deg/h/sqrt(h)"},
    {NoiseTerm::kRateRamp, "rate_ramp_deg_per_h_per_h", 3600.0, "rate ramp", "deg/h/h"},
}};

struct AllanAxisResult {
  std::string column;
  std::int64_t samples = 0;
  double tau0_s = 0.0;
  double mean_rate_deg_per_h = 0.0;
  double confidence = 0.0;
  std::vector<AllanPoint> adev;
  std::vector<AllanPoint> mdev;  // with AllanOptions::modified
  bool modified = false;
  NoiseReadouts readouts;
  std::optional<NoiseFit> fit;  // needs two points of the curve

  // A term's best value in its key's unit: the readout, else the fit's when active, else none.
  std::optional<double> term_value(const NoiseTermKey& t) const;

  template <class V>
  void visit(V& v) const;
};

// InputError ("<source>: column '<column>': ...", or naming --taus) for fewer than 4 samples, or --taus all beyond
// 200000 samples.
AllanAxisResult analyze_allan_axis(const std::string& source, const std::string& column, const IntegratedAngle& angle, double tau0_s,
                                   const AllanOptions& options);

namespace allan_detail {

// The arrays of a curve: tau, deviation, its interval and edf (and for adev the cluster sizes and noise types).
template <class V>
void visit_curve(V& v, const std::vector<AllanPoint>& c, bool adev) {
  std::vector<double> tau, dev, lo, hi, edf;
  std::vector<std::int64_t> m;
  std::vector<std::string_view> noise;
  for (const AllanPoint& p : c) {
    tau.push_back(p.tau_s);
    dev.push_back(p.deviation);
    lo.push_back(p.lower);
    hi.push_back(p.upper);
    edf.push_back(p.edf);
    m.push_back(p.m);
    noise.push_back(noise_type_name(p.noise));
  }
  const std::string_view prefix = adev ? "adev" : "mdev";
  const auto key = [&](std::string_view suffix) { return std::string(prefix) + std::string(suffix); };
  v(adev ? std::string("tau_s") : key("_tau_s"), tau, {});
  v(key("_deg_per_h"), dev, {});
  v(key("_lower_deg_per_h"), lo, {});
  v(key("_upper_deg_per_h"), hi, {});
  v(key("_edf"), edf, {});
  if (adev) {
    v("cluster_size", m, {});
    v("noise_type", noise, {});
  }
}

struct ReadoutView {
  NoiseReadout r;
  double scale;
  template <class V>
  void visit(V& v) const {
    v("value", r.value * scale, {});
    v("lower", r.lower * scale, {});
    v("upper", r.upper * scale, {});
    v("tau_s", r.tau_s, {});
  }
};

struct ReadoutsView {
  const NoiseReadouts& readouts;
  template <class V>
  void visit(V& v) const {
    for (const NoiseTermKey& t : kNoiseTermKeys) {
      std::optional<ReadoutView> r;
      if (const auto& x = readouts[t.term]) r = ReadoutView{*x, t.scale};
      v(t.key, r, {});
    }
  }
};

struct FitTermView {
  double value, sigma;
  bool active;
  template <class V>
  void visit(V& v) const {
    v("value", value, {});
    v("sigma", sigma, {});
    v("active", active, {});
  }
};

struct FitView {
  const std::optional<NoiseFit>& fit;
  template <class V>
  void visit(V& v) const {
    if (!fit) return;
    for (const NoiseTermKey& t : kNoiseTermKeys) {
      const auto i = static_cast<std::size_t>(t.term);
      v(t.key, FitTermView{fit->value[i] * t.scale, fit->sigma[i] * t.scale, fit->active[i]}, {});
    }
    v("chi2_per_dof", fit->chi2_per_dof, {});
  }
};

}  // namespace allan_detail

template <class V>
void AllanAxisResult::visit(V& v) const {
  v("column", column, {.doc = "column", .summary = true});
  v("samples", samples, {.doc = "samples", .summary = true});
  v("tau0_s", tau0_s, {.doc = "tau0", .unit = "s", .summary = true});
  v("mean_rate_deg_per_h", mean_rate_deg_per_h, {.doc = "mean rate", .unit = "deg/h", .summary = true});
  v("confidence", confidence, {});
  allan_detail::visit_curve(v, adev, true);
  for (const NoiseTermKey& t : kNoiseTermKeys) {
    v(t.key, term_value(t), {.doc = t.doc, .unit = t.unit, .summary = true, .digits = 4});
  }
  v("readouts", allan_detail::ReadoutsView{readouts}, {});
  v("fit", allan_detail::FitView{fit}, {});
  if (modified) allan_detail::visit_curve(v, mdev, false);
}

}  // namespace foglab
