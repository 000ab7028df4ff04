// Allan deviation and log parsing throughput: overlapping ADEV at octave taus of 1e7 samples (the `foglab allan`
// target; Arg: threads, 0 = all cores), and the readers' MB/s on a CSV trace and a JSON Lines log written to a temporary file.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <random>
#include <string>

#include <fmt/format.h>

#include "foglab/analysis/allan_deviation.hpp"
#include "foglab/analysis/integrated_angle.hpp"
#include "foglab/io/log_reader.hpp"

namespace {

const foglab::IntegratedAngle& white_angle(std::size_t n) {
  static foglab::IntegratedAngle a = [n] {
    foglab::IntegratedAngle x;
    x.reserve(n);
    std::mt19937_64 rng(1);
    std::normal_distribution<double> g(0.0, 1.0);
    for (std::size_t i = 0; i < n; ++i) x.add(g(rng));
    return x;
  }();
  return a;
}

void BM_OverlappingAdevOctave1e7(benchmark::State& state) {
  const std::size_t n = 10'000'000;
  const auto& a = white_angle(n);
  const auto ms = foglab::cluster_sizes(foglab::TauGrid::kOctave, static_cast<std::int64_t>(n),
                                        foglab::AllanKind::kOverlapping);
  for (auto _ : state) {
    auto c = foglab::allan_deviation(a.angle(), 0.01, ms, foglab::AllanKind::kOverlapping, 0.683,
                                     static_cast<unsigned>(state.range(0)));
    benchmark::DoNotOptimize(c.data());
  }
  state.counters["taus"] = static_cast<double>(ms.size());
  state.counters["samples/s"] =
      benchmark::Counter(static_cast<double>(n) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OverlappingAdevOctave1e7)->Arg(1)->Arg(0)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_IntegrateAngle(benchmark::State& state) {
  std::vector<double> y(1 << 20);
  std::mt19937_64 rng(2);
  std::normal_distribution<double> g(0.0, 1.0);
  for (double& v : y) v = g(rng);
  for (auto _ : state) {
    foglab::IntegratedAngle a;
    a.reserve(y.size());
    a.add_strided(y.data(), y.size(), 1);
    benchmark::DoNotOptimize(a.angle().data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * y.size() * sizeof(double)));
}
BENCHMARK(BM_IntegrateAngle);

// A log file in the temp folder, written once per process.
std::string temp_log(const std::string& name, bool json) {
  const std::string path = (std::filesystem::temp_directory_path() / ("foglab_bench_" + name)).string();
  if (std::filesystem::exists(path)) return path;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  if (!json) std::fputs("time_s,rate_deg_per_h,applied_deg_per_h,ramp_phase_rad,resets\n", f);
  for (int i = 0; i < 1'000'000; ++i) {
    const double t = i * 0.01;
    if (json) {
      std::fputs(fmt::format("{{\"msg\":\"imu_raw\",\"stamp\":{:.17g},\"seq\":{},\"wx\":{:.6f},\"wy\":{:.6f}}}\n", t, i,
                             g(rng), g(rng))
                     .c_str(),
                 f);
    } else {
      std::fputs(fmt::format("{:.17g},{:.17g},{:.17g},{:.17g},{}\n", t, g(rng), 0.1 * t, g(rng), i % 3).c_str(), f);
    }
  }
  std::fclose(f);
  return path;
}

void read_log(benchmark::State& state, const std::string& path, const std::vector<std::string>& columns) {
  const auto bytes = static_cast<std::int64_t>(std::filesystem::file_size(path));
  std::vector<double> block(columns.size() * 16384);
  for (auto _ : state) {
    auto r = foglab::open_log(path);
    std::vector<std::size_t> idx;
    for (const auto& c : columns) idx.push_back(r->column_index(c, "bench"));
    r->select(idx);
    double sum = 0.0;
    while (const std::size_t rows = r->read(block)) sum += block[rows - 1];
    benchmark::DoNotOptimize(sum);
  }
  state.SetBytesProcessed(state.iterations() * bytes);
}

void BM_ParseCsvTrace(benchmark::State& state) {
  read_log(state, temp_log("trace.csv", false), {"time_s", "rate_deg_per_h"});
}
BENCHMARK(BM_ParseCsvTrace)->Unit(benchmark::kMillisecond);

void BM_ParseCsvAllColumns(benchmark::State& state) {
  read_log(state, temp_log("trace.csv", false),
           {"time_s", "rate_deg_per_h", "applied_deg_per_h", "ramp_phase_rad", "resets"});
}
BENCHMARK(BM_ParseCsvAllColumns)->Unit(benchmark::kMillisecond);

void BM_ParseJsonLines(benchmark::State& state) {
  read_log(state, temp_log("imu.jsonl", true), {"stamp", "wx"});
}
BENCHMARK(BM_ParseJsonLines)->Unit(benchmark::kMillisecond);

}  // namespace
