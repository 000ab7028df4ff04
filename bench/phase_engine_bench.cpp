// Phase-engine throughput in transit times per second (items_per_second), against a bare hand-written loop of the
// same arithmetic. `make bench` runs it.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/rng.hpp"
#include "foglab/loop/phase_engine.hpp"

namespace {

using namespace foglab;

GyroConfig paper_gyro(double arw, bool crosstalk) {
  GyroConfig c;
  c.crosstalk.model = crosstalk ? CrosstalkModel::kLinear : CrosstalkModel::kNone;
  c.crosstalk.k = 1.6e-7;
  c.noise.arw_deg_per_sqrt_h = arw;
  return c;
}

constexpr std::int64_t kSteps = 1 << 22;

void BM_PhaseEngine(benchmark::State& state) {
  const bool noise = state.range(0) != 0;
  const bool crosstalk = state.range(1) != 0;
  PhaseEngine e(paper_gyro(noise ? 0.001 : 0.0, crosstalk),
                std::make_shared<ConstantRate>(deg_per_h_to_rad_per_s(0.2)));
  for (auto _ : state) {
    e.advance(kSteps);
    benchmark::DoNotOptimize(e.unwrapped_ramp_rad());
  }
  state.SetItemsProcessed(state.iterations() * kSteps);
  state.SetLabel(std::string(noise ? "noise" : "no noise") + (crosstalk ? ", linear crosstalk" : ", no crosstalk"));
}
BENCHMARK(BM_PhaseEngine)->Args({0, 1})->Args({1, 1})->Args({0, 0})->Unit(benchmark::kMillisecond);

// The paper's gyro with linear crosstalk at a constant rate in deg/s: at high rates the bipolar ramp resets every
// few transit times (2 pi / phi_s; 45 deg/s is phi_s = 2.8 rad), the case where its reset branch is taken often.
void BM_PhaseEngineRate(benchmark::State& state) {
  const double rate_deg_per_s = static_cast<double>(state.range(0));
  PhaseEngine e(paper_gyro(0.0, true), std::make_shared<ConstantRate>(rate_deg_per_s * kPi / 180.0));
  for (auto _ : state) {
    e.advance(kSteps);
    benchmark::DoNotOptimize(e.unwrapped_ramp_rad());
  }
  state.SetItemsProcessed(state.iterations() * kSteps);
  state.SetLabel(std::to_string(state.range(0)) + " deg/s");
}
BENCHMARK(BM_PhaseEngineRate)->Arg(1)->Arg(10)->Arg(45)->Unit(benchmark::kMillisecond);

// The paper's gyro with each [suppression] method of the phase engine (0 none, 2 phase jumps every 1 ms,
// 3 zero-mean 2 pi, 4 random dither: the SuppressionMethod order).
void BM_PhaseEngineSuppression(benchmark::State& state) {
  GyroConfig c = paper_gyro(0.0, true);
  c.suppression.method = static_cast<SuppressionMethod>(state.range(0));
  PhaseEngine e(c, std::make_shared<ConstantRate>(deg_per_h_to_rad_per_s(0.2)));
  for (auto _ : state) {
    e.advance(kSteps);
    benchmark::DoNotOptimize(e.unwrapped_ramp_rad());
  }
  state.SetItemsProcessed(state.iterations() * kSteps);
  state.SetLabel(std::string(enum_to_name(c.suppression.method)));
}
BENCHMARK(BM_PhaseEngineSuppression)->Arg(0)->Arg(2)->Arg(3)->Arg(4)->Unit(benchmark::kMillisecond);

// The same per-step arithmetic as PhaseEngine::kernel for the bipolar ramp with a crosstalk table, written as one
// bare loop over plain integers: the reference the engine must match.
void BM_BareLoop(benchmark::State& state) {
  const GyroConfig c = paper_gyro(0.0, true);
  const DerivedQuantities d = derive(c);
  const int n = c.loop.ramp_bits;
  const int shift = kPhaseBits - n;
  std::vector<std::int64_t> table(std::size_t{2} << n);
  for (std::size_t i = 0; i < table.size(); ++i) {
    const double phase = (static_cast<double>(i) - std::ldexp(1.0, n)) * d.lsb_phase_rad;
    table[i] = std::llrint(c.crosstalk.k * phase * kUnitsPerRad);
  }
  const std::int64_t* xt = table.data() + (std::int64_t{1} << n);
  std::vector<std::int64_t> drive(2048, std::llrint(deg_per_h_to_rad_per_s(0.2) * d.sagnac_scale_s * kUnitsPerRad));
  const std::int64_t half = std::int64_t{1} << (n - 1);
  const std::int64_t mask = (std::int64_t{1} << n) - 1;
  const std::int64_t lsb = std::int64_t{1} << shift;
  const std::int64_t gain_q = std::llrint(c.loop.gain * 0x1.0p32);
  std::int64_t r = 0;
  std::int64_t s = 0;
  std::int64_t prev = 0;
  std::int64_t resets = 0;
  std::int64_t sum = 0;  // per run of 2048 steps, as the engine keeps it
  for (auto _ : state) {
    for (std::int64_t block = 0; block < kSteps / 2048; ++block) {
      for (std::size_t i = 0; i < 2048; ++i) {
        const std::int64_t code = r >> shift;
        const std::int64_t delta = ((code - prev + half) & mask) - half;
        prev = code;
        const std::int64_t err = drive[i] + delta * lsb + xt[code];
        s -= static_cast<std::int64_t>((static_cast<__int128>(err) * gain_q) >> 32);
        r += s;
        if (static_cast<std::uint64_t>(r + (kTwoPiUnits - 1)) > static_cast<std::uint64_t>(2 * kTwoPiUnits - 2)) [[unlikely]] {
          r -= r > 0 ? kTwoPiUnits : -kTwoPiUnits;  // the reset as RampAccumulator<kBipolar> takes it: a branch
          ++resets;
        }
        sum += s;
      }
    }
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(sum);
    benchmark::DoNotOptimize(resets);
  }
  state.SetItemsProcessed(state.iterations() * kSteps);
}
BENCHMARK(BM_BareLoop)->Unit(benchmark::kMillisecond);

void BM_GaussianFill(benchmark::State& state) {
  GaussianStream g(1, 1);
  std::vector<double> buf(2048);
  for (auto _ : state) {
    g.fill(buf, 1.0);
    benchmark::DoNotOptimize(buf.data());
  }
  state.SetItemsProcessed(state.iterations() * 2048);
}
BENCHMARK(BM_GaussianFill);

}  // namespace
