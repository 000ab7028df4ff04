// What a dead-band measurement of this gyro needs, from the closed forms before anything runs (`foglab plan`, and
// the defaults of `deadband`). With the band [c - h, c + h] (input rate, PHYSICS.md section 5), the loop's locked
// time constant T = tau / k_eff (k_eff = the band's phase width over the ramp range: tau/k for the linear model) and
// the white-noise ARW N (rad/sqrt(s)):
//   lag          a sweep of the input at S (rad/s^2) reads the edge where the loop leaves lock late by S T (the
//                plateau (tau/k) S of PHYSICS.md section 5: the locked ramp trails its fixed point by one time
//                constant of input travel); per unit sweep rate the lag is T seconds. (The entry edge is not late:
//                outside lock the output nears zero logarithmically, and the zero-output reading starts early);
//   sigma_R      the locked ramp's spread sigma_phi / sqrt(2 k_eff), sigma_phi = K_s N / sqrt(tau) per transit time;
//   edge scatter an exit from lock comes when the ramp's fluctuation reaches the reset boundary: per crossing the
//                edge scatters by about k_eff sigma_R / K_s in input rate, whatever the sweep rate;
//   resolution   the output's noise over the time the sweep spends across a rate interval d is N sqrt(S / d), equal
//                to d at d = (N^2 S)^(1/3).
// For a precision p (a fraction of h) the recommended sweep rate is the larger-lag bound S = p h / T, lowered to
// (p h)^3 / N^2 where the resolution needs it; one sweep over c +- 2.5 h then reads each edge to within p h of lag and
// resolution, and n = ceil((edge scatter / (p h))^2) sweeps (or dwells) average the scatter down.
// The turntable turning about the vertical sweeps the input Omega_h sin(alpha) past east at S = Omega_h omega: the
// table rate is S / Omega_h, the span +-asin((|c| + 3 h) / Omega_h), and it cannot reach a band whose far edge
// |c| + h is beyond Omega_h (the horizontal earth rate): refused.
// The adaptive search dwells at levels bracketing each edge to 4 % of h (procedures/adaptive_edge_search.hpp); its
// gyro time is estimated as 16 T plus, under noise, the n dwells per edge that average the exit scatter, each as long
// as a sweep across 2 p h.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "foglab/config/gyro_config.hpp"
#include "foglab/core/enum_names.hpp"
#include "foglab/core/result_field.hpp"
#include "foglab/loop/lock_theory.hpp"

namespace foglab {

// The band and the loop's speed a plan works from.
struct BandModel {
  double center_rad_per_s = 0.0;
  double half_width_rad_per_s = 0.0;
  double time_constant_s = 0.0;      // T = tau / k_eff
  double k_effective = 0.0;
  double sigma_phi_rad = 0.0;        // white Sagnac-phase noise per transit time
  double sigma_r_rad = 0.0;          // locked ramp spread
  double edge_scatter_rad_per_s = 0.0;
};

// nullopt when the gyro has no closed-form band (no crosstalk, or circuit crosstalk: see `characterize`).
std::optional<BandModel> band_model(const GyroConfig& config);
// The same from a Sagnac-phase lock interval found otherwise (a characterisation of the sample engine).
BandModel band_model_from_phase(const GyroConfig& config, const PhaseInterval& phase);

enum class PlanMethod { kInjected, kAdaptive, kTurntable };
inline constexpr std::array kPlanMethodNames{std::pair{std::string_view("injected"), PlanMethod::kInjected},
                                             std::pair{std::string_view("adaptive"), PlanMethod::kAdaptive},
                                             std::pair{std::string_view("turntable"), PlanMethod::kTurntable}};
constexpr EnumNames<PlanMethod> enum_names(PlanMethod) { return kPlanMethodNames; }

struct MethodPlan {
  PlanMethod method = PlanMethod::kInjected;
  bool possible = true;
  std::string reason;                  // why not, when not possible
  double sweep_rate_rad_per_s2 = 0.0;  // of the input (at east for the turntable)
  double table_rate_deg_per_s = 0.0;   // turntable
  double span_deg = 0.0;               // turntable
  double lag_rad_per_s = 0.0;          // S T
  double resolution_rad_per_s = 0.0;   // (N^2 S)^(1/3)
  int repeats = 1;                     // sweeps (dwells) that average the edge scatter to p h
  double gyro_time_s = 0.0;

  template <class V>
  void visit(V& v) const {
    v("method", method, {.doc = "method", .summary = true});
    v("possible", possible, {.doc = "possible", .summary = true});
    if (!possible) v("reason", reason, {.doc = "why not", .summary = true});
    v("sweep_rate_deg_per_h_per_s", sweep_rate_rad_per_s2,
      {.doc = "sweep rate", .scale = kDegPerHPerRadPerS, .unit = "(deg/h)/s", .summary = possible, .digits = 4});
    if (method == PlanMethod::kTurntable) {
      v("table_rate_deg_per_s", table_rate_deg_per_s,
        {.doc = "table rate", .unit = "deg/s", .summary = possible, .digits = 4});
      v("span_deg", span_deg, {.doc = "span", .unit = "deg", .summary = possible, .digits = 4});
    }
    v("lag_deg_per_h", lag_rad_per_s, deg_per_h("lag", possible, 3));
    v("resolution_deg_per_h", resolution_rad_per_s, deg_per_h("resolution", false, 3));
    v("repeats", repeats, {.doc = "repeats", .summary = possible});
    v("gyro_time_s", gyro_time_s, {.doc = "gyro time", .unit = "s", .summary = possible, .digits = 4});
  }
};

struct DeadbandPlan {
  std::string gyro;
  double precision = 0.02;  // of the half width
  BandModel band;
  double arw_rad_per_sqrt_s = 0.0;
  double horizontal_earth_rate_rad_per_s = 0.0;
  std::array<MethodPlan, 3> methods;

  template <class V>
  void visit(V& v) const {
    v("gyro", gyro, {.doc = "gyro", .summary = true});
    v("precision", precision, {.doc = "precision (of the half width)", .summary = true});
    v("center_deg_per_h", band.center_rad_per_s, deg_per_h("band centre (closed form)", true, 6));
    v("half_width_deg_per_h", band.half_width_rad_per_s, deg_per_h("half width (closed form)", true, 6));
    v("time_constant_s", band.time_constant_s, {.doc = "tau/k", .unit = "s", .summary = true, .digits = 4});
    v("lag_per_sweep_rate_s", band.time_constant_s,
      {.doc = "lag per unit sweep rate", .unit = "(deg/h) per (deg/h)/s", .summary = true, .digits = 4});
    v("k_effective", band.k_effective, {.doc = "k (effective)", .digits = 4});
    v("sigma_r_rad", band.sigma_r_rad, {.doc = "locked ramp spread sigma_R", .unit = "rad", .summary = true,
                                        .digits = 3});
    v("edge_scatter_deg_per_h", band.edge_scatter_rad_per_s, deg_per_h("edge scatter per crossing", true, 3));
    v("arw_deg_per_sqrt_h", arw_rad_per_sqrt_s, {.doc = "ARW", .scale = kDegPerHPerRadPerS / 60.0,
                                                 .unit = "deg/sqrt(h)"});
    v("methods", methods, {.doc = "methods", .summary = true});
  }
};

// The precision requested as text: "2%" or "0.02" (a fraction of the half width); InputError naming --precision.
double parse_precision(const std::string& text);

// InputError naming --precision outside (0, 0.5], or a gyro without a closed-form band.
DeadbandPlan plan_deadband(const GyroConfig& config, double precision);

// The precision `foglab plan` and the Python package's plan() take by default (2 % of the half width).
inline constexpr double kDefaultPlanPrecision = 0.02;
// `deadband`'s default sweep and table rates make the lag S T this fraction of the half width (with_defaults in
// deadband_procedure.hpp); the noise is left to the reported uncertainty, which says when the band is not resolved.
inline constexpr double kDefaultLagFraction = 0.02;

}  // namespace foglab
