#include "foglab/loop/gain_loop.hpp"
#include "foglab/loop/first_loop.hpp"

#include <gtest/gtest.h>

namespace foglab {
namespace {

TEST(GainLoop, RejectsBadGains) {
  EXPECT_THROW(GainLoop({0.0, 1e-3}), InputError);
  EXPECT_THROW(GainLoop({0.5, 2.0}), InputError);
}

TEST(GainLoop, ResetSlotsTrimTheTwoPiError) {
  // A reset slot with eps shows 2 pi eps J over d_n + d_{n+1}: register units eps 2^48 J in all. With K_r = 0.5
  // and an error that follows the trim, eps_n = eps_0 + t_n, the error halves per reset.
  GainLoop g({0.5, 1e-3});
  const double eps0 = 0.02;
  for (int reset = 0; reset < 30; ++reset) {
    const double eps = eps0 + g.trim();
    const auto half = static_cast<std::int64_t>(eps * 0x1.0p48 / 2);
    g.step_reset_slot(-half, -1);  // J_n = -1 (ramp dropped): d_n = -half, w = J_n
    g.step_reset_slot(-half, -1);  // d_{n+1}, w = J_{n-1}
  }
  EXPECT_NEAR(g.trim(), -eps0, 1e-8);
}

TEST(GainLoop, ContinuousTrimFromTheFourStateSignal) {
  // G = -pi eps (rad) = -eps 2^47 register units; t += 2 K_c G.
  GainLoop g({0.5, 0.25});
  const double eps0 = -0.01;
  for (int n = 0; n < 200; ++n) {
    const double eps = eps0 + g.trim();
    g.step_continuous(static_cast<std::int64_t>(-eps * 0x1.0p47));
  }
  EXPECT_NEAR(g.trim(), -eps0, 1e-9);
  GainLoop copy = g;
  copy.step_continuous(12345);
  g.step_continuous(12345);
  EXPECT_EQ(copy.trim_units, g.trim_units);
}

TEST(FirstLoop, IntegratorPlusOptionalProportionalPath) {
  EXPECT_THROW(FirstLoop({0.25, -0.1}), InputError);
  FirstLoop i({0.25, 0.0});
  FirstLoop pi({0.25, 0.5});
  EXPECT_EQ(i.step(1000), -250);
  EXPECT_EQ(pi.step(1000), -250 - 500);
  EXPECT_EQ(pi.integrator.rate, -250);  // the proportional part stays out of the rate register
  EXPECT_EQ(pi.step(0), -250);
}

}  // namespace
}  // namespace foglab
