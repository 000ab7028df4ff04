// The engines' step loops make no heap allocation (STYLE.md point 10): every buffer is sized at construction. Each
// engine is constructed and warmed up, then many next_output() calls run with the global operator new / delete
// counted (alloc_counter.hpp, the one file of foglab_loop_tests that replaces them), and both counts must be zero.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "alloc_counter.hpp"
#include "foglab/config/board_config.hpp"
#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/loop/board_engine.hpp"
#include "foglab/loop/phase_engine.hpp"
#include "foglab/loop/sample_engine.hpp"
#include "foglab/stimulus/rate_profile.hpp"
#include "test_gyro.hpp"

namespace foglab {
namespace {

using test::AllocationCount;

struct Counts {
  long news = 0;
  long deletes = 0;
};

// Runs f with the counter on; the counts it saw.
template <class F>
Counts count_allocations(F&& f) {
  AllocationCount scope;
  f();
  return {scope.news(), scope.deletes()};
}

void* volatile g_sink = nullptr;  // keeps an allocation observable, so it cannot be elided

TEST(StepAllocation, TheCounterCountsInsideItsScopeOnly) {
  // The test below can fail: an allocation made in the scope is counted, in each form.
  const Counts one = count_allocations([] {
    void* p = ::operator new(24);
    g_sink = p;
    ::operator delete(p);
  });
  EXPECT_EQ(one.news, 1);
  EXPECT_EQ(one.deletes, 1);
  const Counts container = count_allocations([] {
    std::vector<double> v(1000, 1.0);
    g_sink = v.data();
    std::string s(200, 'x');
    g_sink = s.data();
  });
  EXPECT_EQ(container.news, 2);
  EXPECT_EQ(container.deletes, 2);
  const Counts array = count_allocations([] {
    auto* p = new std::int64_t[16];
    g_sink = p;
    delete[] p;
  });
  EXPECT_EQ(array.news, 1);
  EXPECT_EQ(array.deletes, 1);
  // Outside a scope nothing is counted.
  std::vector<int> outside(100);
  g_sink = outside.data();
  const Counts none = count_allocations([] {});
  EXPECT_EQ(none.news, 0);
}

// 60 output periods of 0.01 s (929 transit times each on the paper's coil) after one of warm-up: 56000 transit
// times, so every run crosses engine blocks (2048 transit times), output periods and, outside lock, resets.
constexpr int kWarmUpOutputs = 1;
constexpr int kCountedOutputs = 60;

template <class Engine>
Counts count_outputs(Engine& e) {
  for (int i = 0; i < kWarmUpOutputs; ++i) e.next_output();
  return count_allocations([&] {
    for (int i = 0; i < kCountedOutputs; ++i) e.next_output();
  });
}

struct PhaseCase {
  std::string name;
  GyroConfig config;
  RateSourcePtr applied;
  PhaseEngineOptions options;
};

std::vector<PhaseCase> phase_cases() {
  const double band = kTwoPi * 1e-4 / derive(test::paper_gyro()).sagnac_scale_s;  // bipolar edge at k = 1e-4
  const RateSourcePtr outside = std::make_shared<ConstantRate>(3.0 * band);
  // A sweep through the band, over 0.5 s: affine blocks inside the ramp, one sampled block across its corner. (Its
  // 1.8e-4 rad/s^2 stays below the 6e-4 rad/s^2 where the engine's affine drive overflows: phase_engine_test.cpp,
  // AffineAndSampledSourcesAgree.)
  const RateSourcePtr sweep = std::make_shared<SweepRate>(-0.25 * band, 0.25 * band, band);
  // Not affine: the engine samples it into its per-step buffer.
  const RateSourcePtr buffered =
      std::make_shared<FunctionRate>([band](double t) { return band * (1.5 + std::sin(50.0 * t)); });
  std::vector<PhaseCase> cases;
  for (RampReset a : {RampReset::kWrap, RampReset::kCentered, RampReset::kBipolar}) {
    GyroConfig c = test::linear_gyro(1e-4, a, 15);
    c.loop.output_rate_hz = 100.0;
    cases.push_back({"linear " + std::to_string(static_cast<int>(a)), c, outside, {}});
  }
  GyroConfig c = test::linear_gyro(1e-4, RampReset::kBipolar, 15);
  c.loop.output_rate_hz = 100.0;
  cases.push_back({"no crosstalk", test::paper_gyro(), outside, {}});
  cases.push_back({"sweep", c, sweep, {}});
  cases.push_back({"sampled source", c, buffered, {}});
  GyroConfig noisy = c;
  noisy.noise.arw_deg_per_sqrt_h = 0.01;
  cases.push_back({"noise", noisy, sweep, {}});
  cases.push_back({"injector", c, std::make_shared<ConstantRate>(0.0), {.injected_rate = sweep}});
  GyroConfig drive = c;
  drive.crosstalk.source = CrosstalkSource::kDrive;
  drive.injector.crosstalk_k = 1e-5;
  cases.push_back({"injector, drive crosstalk", drive, std::make_shared<ConstantRate>(0.0),
                   {.injected_rate = sweep}});
  GyroConfig sine = test::sine_gyro(3e-4, 0.4, RampReset::kCentered, 15);
  sine.loop.output_rate_hz = 100.0;
  cases.push_back({"sine", sine, outside, {}});
  for (SuppressionMethod m :
       {SuppressionMethod::kPhaseJumps, SuppressionMethod::kZeroMean2Pi, SuppressionMethod::kRandomDither}) {
    GyroConfig s = noisy;
    s.suppression.method = m;
    cases.push_back({"suppression " + std::to_string(static_cast<int>(m)), s, sweep, {}});
  }
  return cases;
}

TEST(StepAllocation, PhaseEngineStepLoopAllocatesNothing) {
  for (const PhaseCase& p : phase_cases()) {
    PhaseEngine e(p.config, p.applied, p.options);
    const Counts n = count_outputs(e);
    EXPECT_EQ(n.news, 0) << p.name;
    EXPECT_EQ(n.deletes, 0) << p.name;
    // advance() is the same loop without the output taking.
    const Counts m = count_allocations([&] { e.advance(100000); });
    EXPECT_EQ(m.news, 0) << p.name;
  }
}

// Three axes with different coils (three clocks) and cross terms, noise on one.
BoardConfig coupled_board() {
  const Matrix3 k{{{1e-4, 2e-5, -1e-5}, {3e-5, 2e-4, 1e-5}, {2e-5, -1e-5, 5e-5}}};
  const std::array<double, 3> coil_m{2200.0, 1000.0, 1500.0};
  BoardConfig b;
  for (std::size_t i = 0; i < 3; ++i) {
    GyroConfig c = test::linear_gyro(k[i][i], RampReset::kBipolar, 15);
    c.optics.coil_length_m = coil_m[i];
    c.loop.output_rate_hz = 100.0;
    c.noise.seed = static_cast<std::int64_t>(3 + i);
    b.axes[i] = c;
  }
  b.axes[2].noise.arw_deg_per_sqrt_h = 0.01;
  b.matrix_k = k;
  return b;
}

TEST(StepAllocation, BoardEngineStepLoopAllocatesNothing) {
  const BoardConfig b = coupled_board();
  const double band = kTwoPi * 1e-4 / derive(b.axes[0]).sagnac_scale_s;
  std::array<RateSourcePtr, 3> rates{std::make_shared<ConstantRate>(3.0 * band),
                                     std::make_shared<ConstantRate>(-0.5 * band),
                                     std::make_shared<LinearRate>(-2.0 * band, 10.0 * band)};
  {
    BoardEngine e(b, rates);
    for (int axis = 0; axis < 3; ++axis) e.next_output(axis);
    const Counts n = count_allocations([&] {
      for (int i = 0; i < kCountedOutputs; ++i) {
        for (int axis = 0; axis < 3; ++axis) e.next_output(axis);
      }
    });
    EXPECT_EQ(n.news, 0) << "closed loop";
    EXPECT_EQ(n.deletes, 0) << "closed loop";
  }
  for (CrosstalkSource source : {CrosstalkSource::kFeedback, CrosstalkSource::kDrive}) {
    BoardConfig d = b;
    d.source = source;
    for (auto& a : d.axes) a.crosstalk.source = source;
    const auto sweep = std::make_shared<SweepRate>(-0.25 * band, 0.25 * band, band);
    BoardEngine e(d, rates, {.include_earth_rate = false, .injection = BoardInjection{0, 1, sweep}});
    e.next_output(0);
    const Counts n = count_allocations([&] {
      for (int i = 0; i < kCountedOutputs; ++i) {
        e.next_output(0);
        e.next_output(2);
      }
    });
    EXPECT_EQ(n.news, 0) << "injection " << static_cast<int>(source);
    EXPECT_EQ(n.deletes, 0) << "injection " << static_cast<int>(source);
  }
}

TEST(StepAllocation, SampleEngineStepLoopAllocatesNothing) {
  for (Modulation m : {Modulation::kSquare, Modulation::kFourState, Modulation::kRandomWalk}) {
    GyroConfig c;
    c.crosstalk.model = CrosstalkModel::kCircuit;
    c.crosstalk.beta_per_v = -1e-6;
    c.noise.arw_deg_per_sqrt_h = 0.001;
    c.sample.modulation = m;
    c.sample.dac_settling_time_constant_s = 1e-7;
    c.loop.output_rate_hz = 1000.0;  // 93 transit times of 16 samples per output
    SampleEngine e(c, std::make_shared<ConstantRate>(deg_per_h_to_rad_per_s(100.0)));
    e.advance(1000);
    const Counts n = count_outputs(e);
    EXPECT_EQ(n.news, 0) << static_cast<int>(m);
    EXPECT_EQ(n.deletes, 0) << static_cast<int>(m);
    const Counts a = count_allocations([&] { e.advance(50000); });
    EXPECT_EQ(a.news, 0) << static_cast<int>(m);
  }
}

}  // namespace
}  // namespace foglab
