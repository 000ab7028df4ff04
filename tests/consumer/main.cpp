// A program outside foglab, built against the installed package: it loads a gyro config with the linear bipolar
// crosstalk model (examples/chen2020.toml, the paper's gyro) and checks the library's physics against formulas
// evaluated here from the config's fields:
//   Omega_LSB = lambda c / (L D 2^N)         (derived.hpp; the paper's eq. 7: 11.08 deg/h for the paper's gyro)
//   K_s = 2 pi L D / (lambda c)              Sagnac scale
//   lock for |phi_s| < 2 pi k                (PHYSICS.md section 5, linear bipolar), so for |Omega| < 2 pi k / K_s
//   outside, x = 2 pi k / |phi_s|: measured = sgn(phi_s) (-2 pi k) / ln(1 - x)
// Exit status 0 when all hold, 1 when one does not, 2 on bad usage or a config it cannot check.
#include <cmath>
#include <cstdio>
#include <exception>
#include <numbers>
#include <optional>

#include "foglab/config/derived.hpp"
#include "foglab/config/load_config.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/io/result_json.hpp"
#include "foglab/loop/lock_theory.hpp"
#include "foglab/procedures/deadband_procedure.hpp"

namespace {

int failures = 0;

// `value` (foglab's, unless said otherwise) against `expected`; foglab's and the formulas here agree to rounding.
void expect_close(const char* what, double value, double expected, double relative_tolerance = 1e-12) {
  const bool ok = std::abs(value - expected) <= relative_tolerance * std::abs(expected);
  std::printf("%s %s: %.10g, expected %.10g\n", ok ? "ok  " : "FAIL", what, value, expected);
  if (!ok) ++failures;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: foglab_consumer GYRO_CONFIG.toml\n");
    return 2;
  }
  try {
    const foglab::GyroConfig config = foglab::load_gyro_config(argv[1]);
    if (config.crosstalk.model != foglab::CrosstalkModel::kLinear ||
        config.loop.ramp_reset != foglab::RampReset::kBipolar) {
      std::fprintf(stderr, "foglab_consumer: %s: the checks need the linear crosstalk model and the bipolar ramp\n",
                   argv[1]);
      return 2;
    }
    const foglab::DerivedQuantities derived = foglab::derive(config);

    constexpr double kPi = std::numbers::pi;
    constexpr double kSpeedOfLight_m_per_s = 299'792'458.0;
    constexpr double kDegPerHPerRadPerS = 180.0 / kPi * 3600.0;
    const double lambda_m = config.optics.wavelength_nm * 1e-9;
    const double length_m = config.optics.coil_length_m;
    const double diameter_m = config.optics.coil_diameter_m;
    const double codes = std::ldexp(1.0, config.loop.ramp_bits);

    const double lsb_rate_deg_per_h =
        lambda_m * kSpeedOfLight_m_per_s / (length_m * diameter_m * codes) * kDegPerHPerRadPerS;
    expect_close("Omega_LSB (deg/h)", derived.lsb_rate_deg_per_h, lsb_rate_deg_per_h);
    const bool papers_gyro = config.name == "chen2020";
    if (papers_gyro) expect_close("Omega_LSB by hand, the paper's 11.08 (deg/h)", lsb_rate_deg_per_h, 11.08, 5e-4);

    const double sagnac_scale_s = 2.0 * kPi * length_m * diameter_m / (lambda_m * kSpeedOfLight_m_per_s);
    expect_close("K_s (s)", derived.sagnac_scale_s, sagnac_scale_s);

    const double edge_rad = 2.0 * kPi * config.crosstalk.k;
    const std::optional<foglab::PhaseInterval> phase = foglab::lock_interval_phase(config);
    const std::optional<foglab::PhaseInterval> rate = foglab::lock_interval_rate_rad_per_s(config);
    if (!phase || !rate) {
      std::printf("FAIL lock_interval_phase / lock_interval_rate_rad_per_s: no dead band\n");
      return 1;
    }
    expect_close("dead band lower edge (rad)", phase->lower_rad, -edge_rad);
    expect_close("dead band upper edge (rad)", phase->upper_rad, edge_rad);
    expect_close("dead band lower edge (deg/h)", rate->lower_rad * kDegPerHPerRadPerS,
                 -edge_rad / sagnac_scale_s * kDegPerHPerRadPerS);
    expect_close("dead band upper edge (deg/h)", rate->upper_rad * kDegPerHPerRadPerS,
                 edge_rad / sagnac_scale_s * kDegPerHPerRadPerS);
    // The paper's turntable band, +-0.058 deg/h, is what its k = 1.6e-7 was chosen for (PHYSICS.md section 5).
    if (papers_gyro) expect_close("dead band half-width, the paper's 0.058 (deg/h)",
                                  rate->upper_rad * kDegPerHPerRadPerS, 0.058, 0.01);

    // Inside the band the loop measures nothing; at twice the edge (x = 1/2) it measures 2 pi k / ln 2.
    expect_close("measured phase at half the edge (rad)", foglab::measured_phase_rad(config, 0.5 * edge_rad), 0.0,
                 0.0);
    expect_close("measured phase at twice the edge (rad)", foglab::measured_phase_rad(config, 2.0 * edge_rad),
                 edge_rad / std::log(2.0), 1e-9);

    // The library API of README "The library API": the injected self-test on this gyro with k = 1e-4 (tau/k =
    // 0.11 s, a band of +-36 deg/h on the paper's gyro), swept over +-2.5 half widths at 10 (deg/h)/s: the fitted
    // half width is the closed form's 2 pi k / K_s (the swept-loop fit removes the sweep's lag), and the JSON
    // writer gives the command's half_width_deg_per_h.
    foglab::GyroConfig fast = config;
    fast.crosstalk.k = 1e-4;
    fast.loop.output_rate_hz = 4000.0;
    const double half_rad_per_s = 2.0 * kPi * fast.crosstalk.k / sagnac_scale_s;
    foglab::DeadbandOptions options;
    options.method = foglab::DeadbandMethod::kInjected;
    options.from_rad_per_s = -2.5 * half_rad_per_s;
    options.to_rad_per_s = 2.5 * half_rad_per_s;
    options.sweep_rate_rad_per_s2 = foglab::deg_per_h_to_rad_per_s(10.0);
    const foglab::DeadbandResult r = foglab::run_deadband(fast, options);
    expect_close("run_deadband half width (deg/h)", foglab::rad_per_s_to_deg_per_h(r.half_width_rad_per_s()),
                 half_rad_per_s * kDegPerHPerRadPerS, 0.01);
    expect_close("to_json(result) half_width_deg_per_h", foglab::to_json(r)["half_width_deg_per_h"].get<double>(),
                 foglab::rad_per_s_to_deg_per_h(r.half_width_rad_per_s()), 1e-15);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "foglab_consumer: %s\n", e.what());
    return 2;
  }
  return failures == 0 ? 0 : 1;
}
