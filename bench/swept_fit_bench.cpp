// The analysis after a sweep (analyze_sweep: the zero-output reading, the swept-model fit from its starts, the
// uncertainties), timed on a recorded sweep of deadband's defaults: the paper's gyro noiseless (the deterministic
// fit), the same at ARW 0.0003 deg/sqrt(h) (sigma_R 0.02 rad: the noise-aware fit), and a 13-bit wrap gyro whose
// fit needs its fine starts (fit_starts.hpp). The sweep itself is recorded once, outside the timing.
#include <benchmark/benchmark.h>

#include "foglab/procedures/deadband_procedure.hpp"

namespace {

using namespace foglab;

GyroConfig bench_gyro(int which) {
  GyroConfig c;  // the paper's gyro (examples/chen2020.toml)
  c.optics.coil_length_m = 2200.0;
  c.optics.coil_diameter_m = 0.12;
  c.optics.wavelength_nm = 1550.0;
  c.crosstalk.model = CrosstalkModel::kLinear;
  c.crosstalk.k = 1.6e-7;
  if (which == 1) c.noise.arw_deg_per_sqrt_h = 0.0003;
  if (which == 2) {
    c.optics.coil_length_m = 700.0;
    c.optics.coil_diameter_m = 0.06;
    c.optics.wavelength_nm = 1310.0;
    c.loop.ramp_bits = 13;
    c.loop.ramp_reset = RampReset::kWrap;
    c.loop.output_rate_hz = 1000.0;
    c.crosstalk.k = 5e-5;
  }
  return c;
}

void BM_AnalyzeSweep(benchmark::State& state) {
  const GyroConfig c = bench_gyro(static_cast<int>(state.range(0)));
  const SweepRecord record = run_deadband(c, DeadbandOptions{}).record;
  const bool noise_free = simulation_is_noise_free(c);
  for (auto _ : state) {
    const DeadbandResult r = analyze_sweep(c, record, DeadbandMethod::kInjected, noise_free);
    benchmark::DoNotOptimize(r.half_width_rad_per_s());
  }
  state.SetLabel(state.range(0) == 0 ? "paper's, noiseless" : state.range(0) == 1 ? "paper's, ARW 0.0003" : "13-bit wrap");
}
BENCHMARK(BM_AnalyzeSweep)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace
