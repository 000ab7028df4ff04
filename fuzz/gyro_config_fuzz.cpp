// Fuzz target: a gyro configuration (TOML) through parse_gyro_config, as `foglab GYRO.toml` loads it. Relative table
// paths resolve against fuzz/files (FOGLAB_FUZZ_FILES). An accepted config must give finite derived quantities
// (config/derived.hpp) and at least one transit time per output sample.
#include "foglab/config/derived.hpp"
#include "foglab/config/load_config.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace foglab;
  fuzz::accepting_input_errors([&] {
    const GyroConfig config = parse_gyro_config(fuzz::as_text(data, size), "fuzz.toml", FOGLAB_FUZZ_FILES);
    const DerivedQuantities d = derive(config);
    for (const double x : {d.tau_s, d.eigen_frequency_hz, d.sagnac_scale_s, d.lsb_phase_rad, d.lsb_rate_rad_per_s,
                           d.lsb_rate_deg_per_h, d.lsb_per_tau_per_deg_per_h, d.reset_frequency_hz_per_deg_per_h,
                           d.earth_rate_horizontal_deg_per_h, d.earth_rate_input_deg_per_h, d.max_rate_deg_per_s,
                           d.output_period_s}) {
      fuzz::expect_finite(x, "a derived quantity");
    }
    if (d.steps_per_output < 1) fuzz::fuzz_fail("steps_per_output < 1");
  });
  return 0;
}
