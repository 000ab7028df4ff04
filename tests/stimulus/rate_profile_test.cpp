// stimulus/rate_profile.hpp: each profile's value at chosen times against its definition, and
// read_rate_profile_csv: interpolation between the file's knots (deg/h to rad/s at the edge), and every bad file one
// InputError naming the file and line; on hostile input a device or an oversized file is refused before reading,
// and a bad cell is quoted escaped.
#include "foglab/stimulus/rate_profile.hpp"

#include <unistd.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "foglab/core/error.hpp"
#include "support/temp_log.hpp"

namespace foglab {
namespace {

// 1 deg/h = (pi / 180) / 3600 rad/s.
constexpr double kRadPerSPerDegPerH = 3.14159265358979323846 / 180.0 / 3600.0;

// The message of the InputError read_rate_profile_csv throws; "" when it reads the file.
std::string error_of(const std::string& path) {
  try {
    read_rate_profile_csv(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SweepRate, RampsFromFromToToAtTheSweepRateThenHolds) {
  // Omega(t) = from + sgn(to - from) S t for 0 <= t < |to - from| / S, `from` before 0, `to` after.
  struct Case {
    double from, to, s;
  };
  for (const Case c : {Case{-2e-6, 3e-6, 1e-8}, Case{4e-5, -1e-5, 2.5e-7}}) {
    const SweepRate r(c.from, c.to, c.s);
    const double duration = std::abs(c.to - c.from) / c.s;
    EXPECT_DOUBLE_EQ(r.duration_s(), duration);
    const double sgn = c.to > c.from ? 1.0 : -1.0;
    for (double f : {0.0, 0.1, 0.5, 0.77, 0.999}) {
      const double t = f * duration;
      EXPECT_NEAR(r.at(t), c.from + sgn * c.s * t, 1e-15 * std::abs(c.to - c.from)) << t;
    }
    EXPECT_EQ(r.at(-10.0), c.from);
    EXPECT_EQ(r.at(duration), c.to);
    EXPECT_EQ(r.at(10.0 * duration), c.to);
    // sample(t0, dt, out): out[i] = Omega(t0 + i dt), across the corner into the hold.
    std::array<double, 7> out{};
    const double t0 = 0.8 * duration;
    const double dt = 0.05 * duration;
    r.sample(t0, dt, out);
    for (std::size_t i = 0; i < out.size(); ++i) EXPECT_EQ(out[i], r.at(t0 + static_cast<double>(i) * dt)) << i;
    // affine(t0, dt): Omega(t0 + i dt) = rate0 + slope i over an engine block (2048 steps) inside the ramp.
    double rate0 = 0.0;
    double slope = 0.0;
    const double step = duration / 1e5;
    ASSERT_TRUE(r.affine(0.25 * duration, step, rate0, slope));
    for (int i : {0, 1000, 2047}) {
      EXPECT_NEAR(rate0 + slope * i, r.at(0.25 * duration + i * step), 1e-14 * std::abs(c.to - c.from)) << i;
    }
    ASSERT_TRUE(r.affine(2.0 * duration, step, rate0, slope));
    EXPECT_EQ(rate0, c.to);
    EXPECT_EQ(slope, 0.0);
    // A block across the corner is not affine.
    EXPECT_FALSE(r.affine(duration - 1000.0 * step, step, rate0, slope));
  }
  EXPECT_THROW(SweepRate(0.0, 1.0, 0.0), InputError);
  EXPECT_THROW(SweepRate(0.0, 1.0, -1.0), InputError);
  EXPECT_THROW(SweepRate(0.0, 1.0, std::nan("")), InputError);
}

TEST(StepsRate, EachLevelHoldsForItsDurationAndTheLastForever) {
  // Levels (2 s, a), (0.5 s, b), (3 s, c): a on [0, 2), b on [2, 2.5), c from 2.5 on.
  const StepsRate r({{2.0, 1e-6}, {0.5, -3e-6}, {3.0, 7e-6}});
  EXPECT_DOUBLE_EQ(r.duration_s(), 5.5);
  EXPECT_EQ(r.at(0.0), 1e-6);
  EXPECT_EQ(r.at(1.999), 1e-6);
  EXPECT_EQ(r.at(2.0), -3e-6);
  EXPECT_EQ(r.at(2.25), -3e-6);
  EXPECT_EQ(r.at(2.5), 7e-6);
  EXPECT_EQ(r.at(5.4), 7e-6);
  EXPECT_EQ(r.at(100.0), 7e-6);
  std::array<double, 4> out{};
  r.sample(1.5, 0.5, out);  // t = 1.5, 2.0, 2.5, 3.0
  EXPECT_EQ(out, (std::array<double, 4>{1e-6, -3e-6, 7e-6, 7e-6}));
  EXPECT_THROW(StepsRate({}), InputError);
  EXPECT_THROW(StepsRate({{1.0, 0.0}, {0.0, 1.0}}), InputError);
  EXPECT_THROW(StepsRate({{-1.0, 0.0}}), InputError);
  EXPECT_THROW(StepsRate({{1.0, std::nan("")}}), InputError);
}

TEST(PiecewiseLinearRate, InterpolatesLinearlyAndHoldsOutsideTheKnots) {
  // Omega(t) = r_i + (t - t_i) (r_{i+1} - r_i) / (t_{i+1} - t_i) on [t_i, t_{i+1}], r_0 before t_0, r_last after.
  const std::vector<double> t{-1.0, 0.5, 4.0, 10.0};
  const std::vector<double> r{2.0, -1.0, -1.0, 5.0};
  const PiecewiseLinearRate p(t, r);
  EXPECT_EQ(p.duration_s(), 10.0);
  EXPECT_EQ(p.at(-5.0), 2.0);
  EXPECT_EQ(p.at(-1.0), 2.0);
  EXPECT_NEAR(p.at(-0.25), 2.0 - 3.0 * 0.75 / 1.5, 1e-15);
  EXPECT_NEAR(p.at(0.5), -1.0, 1e-15);
  EXPECT_NEAR(p.at(2.0), -1.0, 1e-15);  // a flat segment
  EXPECT_NEAR(p.at(5.5), -1.0 + 6.0 * 1.5 / 6.0, 1e-15);
  EXPECT_NEAR(p.at(9.99), -1.0 + 6.0 * 5.99 / 6.0, 1e-14);
  EXPECT_EQ(p.at(10.0), 5.0);
  EXPECT_EQ(p.at(1e9), 5.0);
  const PiecewiseLinearRate one({3.0}, {4e-6});  // a single knot: constant
  EXPECT_EQ(one.at(0.0), 4e-6);
  EXPECT_EQ(one.at(7.0), 4e-6);
}

TEST(RateProfileCsv, InterpolatesTheFileInRadPerSecond) {
  testing::TempDir d;
  // A comment, a blank line and CRLF line ends are allowed.
  const auto path = d.write("p.csv", "# table sweep\ntime_s,rate_deg_per_h\r\n0,-0.2\r\n\n100,0.2\n150,0.2\n");
  const PiecewiseLinearRate p = read_rate_profile_csv(path);
  EXPECT_EQ(p.duration_s(), 150.0);
  for (double t : {0.0, 12.5, 50.0, 99.0, 100.0, 120.0, 150.0, 400.0}) {
    const double deg_per_h = t >= 100.0 ? 0.2 : -0.2 + 0.4 * t / 100.0;
    EXPECT_NEAR(p.at(t), deg_per_h * kRadPerSPerDegPerH, 1e-15 * 0.2 * kRadPerSPerDegPerH) << t;
  }
  EXPECT_EQ(p.at(-1.0), -0.2 * kRadPerSPerDegPerH);
}

TEST(RateProfileCsv, EveryBadFileNamesItsFileAndLine) {
  testing::TempDir d;
  struct Bad {
    const char* text;
    const char* message;  // after "<path>:"
  };
  for (const Bad& b : {Bad{"time,rate\n0,1\n", "1: expected the header time_s,rate_deg_per_h"},
                       Bad{"# c\ntime_s,rate_deg_per_h\n0,1\n5\n", "4: expected two comma-separated numbers"},
                       Bad{"time_s,rate_deg_per_h\n0,1,2\n", "2: expected two comma-separated numbers"},
                       Bad{"time_s,rate_deg_per_h\n0,1\nx,2\n", "3: time_s: 'x' is not a finite number"},
                       Bad{"time_s,rate_deg_per_h\n0,inf\n", "2: rate_deg_per_h: 'inf' is not a finite number"},
                       Bad{"time_s,rate_deg_per_h\n0,1\n2,1\n2,3\n", "4: time_s: time must increase strictly"},
                       Bad{"time_s,rate_deg_per_h\n5,1\n1,1\n", "3: time_s: time must increase strictly"}}) {
    const auto path = d.write("bad.csv", b.text);
    EXPECT_EQ(error_of(path), path + ":" + b.message) << b.text;
  }
  const auto empty = d.write("empty.csv", "time_s,rate_deg_per_h\n");
  EXPECT_EQ(error_of(empty), empty + ": the rate profile has no rows");
  EXPECT_NE(error_of(d.path("missing.csv")).find(d.path("missing.csv")), std::string::npos);
}

TEST(RateProfileCsv, ReadsAProfile) {
  testing::TempDir d;
  const auto p = d.write("p.csv", "time_s,rate_deg_per_h\n0,1\n10,2\n");
  EXPECT_EQ(error_of(p), "");
}

TEST(RateProfileCsv, HostileFilesAreOneInputError) {
  testing::TempDir d;
  EXPECT_NE(error_of("/dev/zero").find("/dev/zero: is a character device, not a rate profile"), std::string::npos);
  const auto big = d.write("big.csv", "");
  ASSERT_EQ(::truncate(big.c_str(), static_cast<off_t>(kMaxRateProfileBytes) + 1), 0);
  EXPECT_NE(error_of(big).find("the rate profile is larger than 64 MiB"), std::string::npos);
  const auto esc = d.write("esc.csv", "time_s,rate_deg_per_h\n0,\x1b[2J\n");
  EXPECT_NE(error_of(esc).find(esc + ":2: rate_deg_per_h: '\\x1b[2J' is not a finite number"), std::string::npos)
      << error_of(esc);
}

}  // namespace
}  // namespace foglab
