// Board-engine throughput: transit times per second summed over the three loops (items_per_second), for the
// example board's three coils (asynchronous clocks) and for three equal coils (every instant shared).
#include <benchmark/benchmark.h>

#include <memory>

#include "foglab/core/constants.hpp"
#include "foglab/loop/board_engine.hpp"

namespace {

using namespace foglab;

BoardConfig bench_board(bool equal_taus) {
  BoardConfig b;
  const double coils[] = {2200.0, equal_taus ? 2200.0 : 1800.0, equal_taus ? 2200.0 : 1400.0};
  const double k[] = {1.6e-7, 2.0e-7, 1.2e-7};
  for (std::size_t i = 0; i < 3; ++i) {
    b.axes[i].optics.coil_length_m = coils[i];
    b.axes[i].crosstalk.model = CrosstalkModel::kLinear;
    b.axes[i].crosstalk.k = k[i];
  }
  b.matrix_k = {{{1.6e-7, 5e-8, -3e-8}, {4e-8, 2e-7, 2e-8}, {6e-8, -4e-8, 1.2e-7}}};
  return b;
}

void BM_BoardEngine(benchmark::State& state) {
  const bool equal = state.range(0) != 0;
  const auto rate = std::make_shared<ConstantRate>(deg_per_h_to_rad_per_s(0.2));
  BoardEngine e(bench_board(equal), {rate, rate, rate});
  constexpr std::int64_t kSteps = 1 << 20;  // of axis 0
  std::int64_t total_steps = 0;
  for (auto _ : state) {
    e.advance(0, kSteps);
    benchmark::DoNotOptimize(e.unwrapped_ramp_rad(0));
  }
  for (int i = 0; i < 3; ++i) total_steps += e.steps(i);
  state.SetItemsProcessed(total_steps);
  state.SetLabel(equal ? "equal taus" : "three taus");
}
BENCHMARK(BM_BoardEngine)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
