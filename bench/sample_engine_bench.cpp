// Sample-engine throughput in ADC samples per second (items_per_second) at 16 samples per transit time, the paper's
// gyro with the SPEC [sample] defaults: the ideal-DAC chain, with detector noise, with a settling DAC plus coupling
// filter (every sample a new cosine), and with four-state modulation. `make bench` runs it.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <memory>

#include "foglab/core/constants.hpp"
#include "foglab/loop/sample_engine.hpp"

namespace {

using namespace foglab;

GyroConfig bench_gyro(int variant) {
  GyroConfig c;
  c.crosstalk.model = CrosstalkModel::kCircuit;
  c.crosstalk.beta_per_v = -2e-7;
  c.sample.samples_per_tau = 16;
  if (variant == 1 || variant == 2) c.noise.arw_deg_per_sqrt_h = 0.001;
  if (variant == 2) {
    c.sample.dac_settling_time_constant_s = 300e-9;  // against a 673 ns sample period
    c.crosstalk.coupling_time_constant_s = 500e-9;
    c.sample.front_end_lowpass_hz = 1e6;
  }
  if (variant == 3) c.sample.modulation = Modulation::kFourState;
  return c;
}

constexpr std::int64_t kTaus = 1 << 16;

void BM_SampleEngine(benchmark::State& state) {
  const auto variant = static_cast<int>(state.range(0));
  const GyroConfig c = bench_gyro(variant);
  SampleEngine e(c, std::make_shared<ConstantRate>(deg_per_h_to_rad_per_s(0.2)));
  for (auto _ : state) {
    e.advance(kTaus);
    benchmark::DoNotOptimize(e.unwrapped_ramp_rad());
  }
  state.SetItemsProcessed(state.iterations() * kTaus * c.sample.samples_per_tau);
  static const char* const kLabels[] = {"ideal DAC, no noise", "ideal DAC, noise", "settling DAC, filters, noise",
                                        "four-state, no noise"};
  state.SetLabel(kLabels[variant]);
}
BENCHMARK(BM_SampleEngine)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);

}  // namespace
