// The self-test firmware alone (built with the host's sanitizers): its command protocol, and its edge readings on an
// exact plant. The plant is the slow-time linear loop of PHYSICS.md section 5 in rate-word units: held at W, the level
// whose fixed point the ramp sits at relaxes as x(t) = W + (x0 - W) exp(-t / T) and the output is y = W - x; a reset
// comes in the period in which x crosses an edge, and puts x at the centre (bipolar) or at the other edge (wrap).
// Each period reports its exact mean of y as the output sum (M = 1, sum_shift 0: S = -mean y). The firmware assumes
// the reset in the middle of its period, so each edge it reads is off by at most half a period's move of x there,
// |W - edge| / (2 T) (periods), plus its integer rounding.
#include "fog_selftest.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

namespace {

std::vector<std::uint8_t> call(fst_state& s, std::vector<std::uint8_t> request, std::size_t cap = 64) {
  std::vector<std::uint8_t> out(cap);
  out.resize(fst_command(&s, request.data(), request.size(), out.data(), out.size()));
  return out;
}

std::vector<std::uint8_t> start_request(std::int64_t lo, std::int64_t hi) {
  std::vector<std::uint8_t> r{FST_CMD_START};
  for (std::int64_t v : {lo, hi}) {
    for (int i = 0; i < 8; ++i) r.push_back(static_cast<std::uint8_t>(static_cast<std::uint64_t>(v) >> (8 * i)));
  }
  return r;
}

std::int64_t get64(const std::vector<std::uint8_t>& b, std::size_t at) {
  std::uint64_t u = 0;
  for (int i = 0; i < 8; ++i) u |= static_cast<std::uint64_t>(b[at + i]) << (8 * i);
  return static_cast<std::int64_t>(u);
}

fst_state fresh(std::uint32_t max_periods = 100000) {
  fst_state s;
  const fst_config c{1, 0, max_periods, 12};
  fst_init(&s, &c);
  return s;
}

TEST(FogSelftest, StateHasItsDocumentedSize) { EXPECT_EQ(sizeof(fst_state), static_cast<std::size_t>(FST_STATE_SIZE)); }

TEST(FogSelftest, CommandProtocol) {
  fst_state s = fresh();
  EXPECT_EQ(call(s, {0x7f}), (std::vector<std::uint8_t>{0xff, FST_NAK_UNKNOWN, 0}));
  EXPECT_EQ(call(s, {FST_CMD_START, 1, 2}), (std::vector<std::uint8_t>{0x81, FST_NAK_LENGTH, 0}));
  EXPECT_EQ(call(s, start_request(5, 5)), (std::vector<std::uint8_t>{0x81, FST_NAK_RANGE, 0}));
  EXPECT_EQ(call(s, {FST_CMD_RESULT}), (std::vector<std::uint8_t>{0x83, FST_NAK_NO_RESULT, 0}));
  EXPECT_EQ(call(s, {FST_CMD_STATUS}, 5), (std::vector<std::uint8_t>{0x82, FST_NAK_SPACE, 0}));
  std::vector<std::uint8_t> st = call(s, {FST_CMD_STATUS});
  ASSERT_EQ(st.size(), 3u + FST_STATUS_SIZE);
  EXPECT_EQ(st[3], FST_IDLE);
  EXPECT_EQ(fst_output_period(&s, 123, 0), 0);  // idle: no injected rate
  EXPECT_EQ(call(s, start_request(-1000, 1000)), (std::vector<std::uint8_t>{0x81, FST_ACK, 0}));
  EXPECT_EQ(call(s, start_request(-1000, 1000)), (std::vector<std::uint8_t>{0x81, FST_NAK_BUSY, 0}));
  EXPECT_EQ(fst_output_period(&s, 0, 0), 1000);  // the upper end first
  st = call(s, {FST_CMD_STATUS});
  EXPECT_EQ(st[3], FST_RUNNING);
  EXPECT_EQ(st[7], 1);  // one period
  EXPECT_EQ(call(s, {FST_CMD_ABORT}), (std::vector<std::uint8_t>{0x84, FST_ACK, 0}));
  EXPECT_EQ(call(s, {FST_CMD_STATUS})[3], FST_ABORTED);
  EXPECT_EQ(fst_output_period(&s, 0, 0), 0);
  EXPECT_EQ(call(s, {FST_CMD_RESULT})[1], FST_NAK_NO_RESULT);
}

TEST(FogSelftest, TimesOutWhenTheBandReachesPastTheRange) {
  fst_state s = fresh(500);
  call(s, start_request(-1000, 1000));
  for (int i = 0; i < 600; ++i) fst_output_period(&s, 0, 0);  // locked: no reset ever
  const std::vector<std::uint8_t> r = call(s, {FST_CMD_RESULT});
  ASSERT_EQ(r.size(), 3u + FST_RESULT_SIZE);
  EXPECT_EQ(r[3 + 51], FST_FAILED);
  EXPECT_EQ(r[3 + 48] & FST_Q_TIMEOUT, FST_Q_TIMEOUT);
}

struct Plant {
  double h;            // edges at -h and +h (bipolar) or -2h and 0 (wrap)
  double t_periods;    // T
  bool wrap;
  double x = 0.0;      // level of the ramp's fixed point (rate-word units)
  double lower() const { return wrap ? -2.0 * h : -h; }
  double upper() const { return wrap ? 0.0 : h; }
  // One period at W: the exact mean of y, and whether x crossed an edge.
  std::pair<double, bool> period(double w) {
    const double a = std::exp(-1.0 / t_periods);
    const double mean_y = (w - x) * t_periods * (1.0 - a);
    x = w + (x - w) * a;
    if (x >= upper() || x <= lower()) {
      const bool up = x >= upper();
      x = wrap ? (up ? lower() + (x - upper()) : upper() - (lower() - x)) : 0.0;
      return {mean_y, true};
    }
    return {mean_y, false};
  }
};

void expect_reads(Plant p) {
  fst_state s = fresh();
  const double range = 2.5 * p.h;
  const double centre = 0.5 * (p.lower() + p.upper());
  const auto lo = static_cast<std::int64_t>(centre - range);
  const auto hi = static_cast<std::int64_t>(centre + range);
  call(s, start_request(lo, hi));
  std::int64_t w = 0;
  for (int i = 0; i < 200000 && call(s, {FST_CMD_STATUS})[3] == FST_RUNNING; ++i) {
    const auto [y, reset] = p.period(static_cast<double>(w));
    w = fst_output_period(&s, -std::llround(y), reset ? 1u : 0u);
  }
  const std::vector<std::uint8_t> r = call(s, {FST_CMD_RESULT});
  ASSERT_EQ(r.size(), 3u + FST_RESULT_SIZE);
  EXPECT_EQ(r[3 + 51], FST_DONE);
  EXPECT_EQ(r[3 + 48], 0);
  const double lower = static_cast<double>(get64(r, 3));
  const double upper = static_cast<double>(get64(r, 11));
  const double move_lo = std::abs(static_cast<double>(lo) - p.lower()) / (2.0 * p.t_periods);
  const double move_hi = std::abs(static_cast<double>(hi) - p.upper()) / (2.0 * p.t_periods);
  EXPECT_NEAR(lower, p.lower(), move_lo + 4.0);
  EXPECT_NEAR(upper, p.upper(), move_hi + 4.0);
  EXPECT_NEAR(std::ldexp(static_cast<double>(get64(r, 3 + 40)), -8), p.t_periods, 0.005 * p.t_periods);
  // Its uncertainty covers the half-period timing.
  EXPECT_GE(static_cast<double>(get64(r, 3 + 32)), 0.5 * move_hi);
}

TEST(FogSelftest, ReadsTheEdgesOfAnExactBipolarPlant) { expect_reads({1e9, 400.0, false}); }
TEST(FogSelftest, ReadsTheEdgesOfAnExactWrapPlant) { expect_reads({1e9, 150.0, true}); }
TEST(FogSelftest, ReadsASlowPlant) { expect_reads({3e7, 6735.0, false}); }  // the paper's gyro at 100 Hz

}  // namespace
