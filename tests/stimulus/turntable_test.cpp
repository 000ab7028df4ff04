// stimulus/turntable.hpp against the kinematics, computed here with vectors in the local east-north-up frame:
//   earth rate        w_e = Omega_e (0, cos lat, sin lat)
//   sensitive axis    a(t) = (cos el sin az, cos el cos az, sin el),  az(t) = az0 + W t (from north toward east)
//   table rate        w_t = -W up: the azimuth grows from north toward east, clockwise seen from above, which is a
//                     right-handed rotation about the downward vertical
// and the gyro reads the inertial rate about its axis, (w_e + w_t) . a
//   = Omega_e (cos lat cos el cos az + sin lat sin el) - W sin el.
// A level axis swept through east (az = 90 deg) crosses zero with slope dOmega/dt = -Omega_e cos(lat) W.
#include "foglab/stimulus/turntable.hpp"

#include <array>
#include <cmath>

#include <gtest/gtest.h>

namespace foglab {
namespace {

constexpr double kOmegaE = 7.292115e-5;  // rad/s, the IERS sidereal rate
constexpr double kRad = 3.14159265358979323846 / 180.0;

using Vec = std::array<double, 3>;  // east, north, up
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Vec axis(double az_deg, double el_deg) {
  const double az = az_deg * kRad;
  const double el = el_deg * kRad;
  return {std::cos(el) * std::sin(az), std::cos(el) * std::cos(az), std::sin(el)};
}
Vec earth(double lat_deg) { return {0.0, kOmegaE * std::cos(lat_deg * kRad), kOmegaE * std::sin(lat_deg * kRad)}; }

// The earth-rate part of (w_e + w_t) . a at time t: the table stopped at az(t).
double earth_part(double lat, double az0, double w_deg_per_s, double el, double t) {
  return dot(earth(lat), axis(az0 + w_deg_per_s * t, el));
}

// Rounding: each term is below Omega_e; a few ulps of it.
constexpr double kTol = 1e-18;

TEST(Turntable, LevelAxisSeesTheHorizontalEarthRateAlongItsAzimuth) {
  for (double lat : {39.98, -33.9, 0.0, 70.0}) {
    for (double az0 : {0.0, 45.0, 89.71, 200.0}) {
      for (double w : {0.001, -0.02, 1.0}) {
        const TurntableRate table(lat, az0, w, 0.0);
        for (double t : {0.0, 3.5, 290.0, 1000.0}) {
          EXPECT_NEAR(table.at(t), earth_part(lat, az0, w, 0.0, t), kTol) << lat << " " << az0 << " " << w << " " << t;
          EXPECT_DOUBLE_EQ(table.azimuth_deg(t), az0 + w * t);
        }
      }
    }
  }
}

TEST(Turntable, CrossesZeroThroughEastWithTheEarthRateSlope) {
  // The paper's table: 0.001 deg/s from 90 - 0.29 deg: the axis passes east at t* = 290 s, where the input is 0
  // and its slope -Omega_e cos(lat) W = -2.0e-4 (deg/h)/s at 39.98 deg. A central difference over +-h has error
  // h^2 |f'''| / 6 with |f'''| <= Omega_e W^3 (W in rad/s): far below the tolerance for h = 10 s.
  for (double lat : {39.98, 60.0}) {
    for (double w : {0.001, 0.004}) {
      const double span = 0.58;
      const TurntableRate table(lat, 90.0 - 0.5 * span, w, 0.0);
      const double t_star = 0.5 * span / w;
      EXPECT_NEAR(table.at(t_star), 0.0, kTol);
      const double h = 10.0;
      const double slope = (table.at(t_star + h) - table.at(t_star - h)) / (2.0 * h);
      const double want = -kOmegaE * std::cos(lat * kRad) * w * kRad;
      const double truncation = h * h * kOmegaE * std::pow(w * kRad, 3) / 6.0;
      EXPECT_NEAR(slope, want, truncation + 1e-20);
      // Before east the axis still points north of east: the input is positive; after, negative.
      EXPECT_GT(table.at(t_star - 100.0), 0.0);
      EXPECT_LT(table.at(t_star + 100.0), 0.0);
    }
  }
  // The paper's numbers (PHYSICS.md sections 2 and 5, to the digits given there): the horizontal earth rate
  // 11.525 deg/h times W = 0.001 deg/s = 2.0e-4 (deg/h)/s, and 11.525 sin(0.29 deg) = 0.0583 deg/h at the ends of the
  // +-0.29 deg span.
  const TurntableRate paper(39.98, 90.0 - 0.29, 0.001, 0.0);
  const double deg_per_h = 1.0 / (kRad / 3600.0);
  const double paper_slope = (paper.at(300.0) - paper.at(280.0)) / 20.0 * deg_per_h;
  EXPECT_NEAR(paper_slope, -11.525 * 0.001 * kRad, 0.0005 * 0.001 * kRad);
  EXPECT_NEAR(paper_slope, -2.0e-4, 0.05e-4);
  EXPECT_NEAR(paper.at(0.0) * deg_per_h, 0.0583, 0.0001);
  EXPECT_NEAR(paper.at(580.0) * deg_per_h, -0.0583, 0.0001);
}

TEST(Turntable, TiltAddsTheVerticalEarthRateOfTheTiltedAxis) {
  // Table stopped (W = 0): a tilt el adds Omega_e sin(lat) sin(el) and scales the horizontal part by cos(el).
  for (double lat : {39.98, -20.0}) {
    for (double el : {0.1, -2.0, 30.0}) {
      for (double az : {90.0, 10.0, 271.0}) {
        const TurntableRate table(lat, az, 0.0, el);
        EXPECT_NEAR(table.at(123.0), earth_part(lat, az, 0.0, el, 0.0), kTol) << lat << " " << el << " " << az;
      }
    }
  }
}

// Disabled: fails on main. turntable.hpp adds + W sin(beta) for the table's own rate seen through the tilt; with
// az(t) = az0 + W t measured from north toward east the table turns clockwise seen from above, its rate vector points
// down, and the axis sees - W sin(beta) (the sign of the earth term, (w_e + w_t) . a, fixes the sense). Enable when
// the sign is settled in src/foglab/stimulus/turntable.hpp.
TEST(Turntable, TiltSeesTheTableRateAboutTheDownwardVertical) {
  for (double el : {0.1, 1.0, -0.5}) {
    for (double w : {0.001, -0.01}) {
      const double lat = 39.98;
      const double az0 = 89.0;
      const TurntableRate table(lat, az0, w, el);
      for (double t : {0.0, 500.0, 2000.0}) {
        const Vec table_rate{0.0, 0.0, -w * kRad};
        const double want = dot(earth(lat), axis(az0 + w * t, el)) + dot(table_rate, axis(az0 + w * t, el));
        EXPECT_NEAR(table.at(t), want, kTol) << "el " << el << " W " << w << " t " << t;
      }
    }
  }
}

TEST(Turntable, AffineOverAnEngineBlockWithinItsCurvature) {
  // Over n = 2048 steps of dt the input departs from its chord by at most (1/8) |f''| (n dt)^2, |f''| <= Omega_e W^2.
  const TurntableRate table(39.98, 89.7, 0.001, 0.0);
  const double dt = 10.77e-6;
  for (double t0 : {0.0, 290.0, 1000.0}) {
    double rate0 = 0.0;
    double slope = 0.0;
    ASSERT_TRUE(table.affine(t0, dt, rate0, slope));
    const double bound = kOmegaE * std::pow(0.001 * kRad, 2) * std::pow(2048.0 * dt, 2) / 8.0;
    for (int i : {0, 512, 1024, 2047}) {
      EXPECT_NEAR(rate0 + slope * i, table.at(t0 + i * dt), bound + kTol) << t0 << " " << i;
    }
  }
}

}  // namespace
}  // namespace foglab
