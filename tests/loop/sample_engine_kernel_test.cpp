// The sample engine as a kernel: no heap allocation per step (its buffers are sized at construction).
#include <memory>

#include <gtest/gtest.h>

#include "alloc_counter.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/loop/sample_engine.hpp"

namespace foglab {
namespace {

TEST(SampleEngineKernel, NoHeapAllocationPerStep) {
  for (Modulation m : {Modulation::kSquare, Modulation::kFourState, Modulation::kRandomWalk}) {
    GyroConfig c;
    c.crosstalk.model = CrosstalkModel::kCircuit;
    c.crosstalk.beta_per_v = -1e-6;
    c.noise.arw_deg_per_sqrt_h = 0.001;
    c.sample.modulation = m;
    c.sample.dac_settling_time_constant_s = 1e-7;
    SampleEngine e(c, std::make_shared<ConstantRate>(deg_per_h_to_rad_per_s(100.0)));
    e.advance(1000);
    const long before = test::allocations();
    e.advance(50000);
    e.next_output();
    EXPECT_EQ(test::allocations(), before) << static_cast<int>(m);
  }
}

}  // namespace
}  // namespace foglab
