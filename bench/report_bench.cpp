// The report's costs against the run they describe: streaming min/max-envelope decimation (samples/s; simulate
// feeds it once per output sample, 100 per gyro second on the paper's gyro, against ~1e8 engine steps per second),
// and rendering the page of a 3000-block sweep (the deadband report).
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "foglab/analysis/envelope_decimator.hpp"
#include "foglab/report/report_page.hpp"

namespace {

void BM_EnvelopeDecimator1e6(benchmark::State& state) {
  const std::size_t n = 1'000'000;
  std::vector<double> y(n);
  std::mt19937_64 rng(1);
  std::normal_distribution<double> g(0.0, 1.0);
  for (double& v : y) v = g(rng);
  for (auto _ : state) {
    foglab::EnvelopeDecimator d(n, foglab::kReportMaxPoints);
    for (std::size_t i = 0; i < n; ++i) d.add(0.01 * static_cast<double>(i), y[i]);
    auto out = d.finish();
    benchmark::DoNotOptimize(out.y.data());
  }
  state.counters["samples/s"] =
      benchmark::Counter(static_cast<double>(n) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EnvelopeDecimator1e6)->Unit(benchmark::kMillisecond);

void BM_RenderSweepPage3000(benchmark::State& state) {
  foglab::ReportPage page;
  page.command = "deadband";
  page.title = "bench";
  foglab::Chart c = foglab::make_chart("sweep", "sweep", "t", "y");
  std::vector<double> a(3000), b(3000);
  for (std::size_t i = 0; i < a.size(); ++i) {
    c.x.push_back(0.8 * static_cast<double>(i));
    a[i] = std::sin(0.01 * static_cast<double>(i));
    b[i] = std::cos(0.01 * static_cast<double>(i));
  }
  c.add("in", a);
  c.add("out", b);
  page.charts = {c, c};
  page.result = {{"points", a}};
  for (auto _ : state) {
    std::string html = foglab::render_report_html(page);
    benchmark::DoNotOptimize(html.data());
  }
}
BENCHMARK(BM_RenderSweepPage3000)->Unit(benchmark::kMillisecond);

}  // namespace
